// Problems found while reading, kept as positions plus text so that the two
// halves of a file parsed on two threads can be reported in file order.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rotavg::io::detail {

struct Diag {
  long line = 0;    // 1-based, 0 = unknown
  long column = 0;  // 1-based byte column, 0 = unknown
  std::string message;
};

// Keeps the first few warnings and counts the rest, so a file with a million
// slightly non-unit quaternions says so in a few lines, not a million.
class Warnings {
 public:
  static constexpr std::size_t kKeep = 5;

  // False once enough text is kept: callers then only count().
  bool wants_text() const { return kept_.size() < kKeep; }
  void add(long line, long column, std::string message);
  void count() { ++dropped_; }
  // Adds `offset` to the known line numbers (for a part numbered from 1).
  void shift_lines(long offset);
  // Appends the warnings of a later part of the file.
  void append(const Warnings& later);
  // "FILE:LINE:COLUMN: message" lines, then "FILE: ... and N more warnings".
  std::vector<std::string> format(const std::string& file) const;

 private:
  std::vector<Diag> kept_;
  std::size_t dropped_ = 0;
};

}  // namespace rotavg::io::detail
