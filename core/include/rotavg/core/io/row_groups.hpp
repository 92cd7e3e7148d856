// A table of many sets: the rows a text table's reader dropped (missing
// cells, rows that are not rotations) and, with --group-by, the group of
// every sample read (ReadOptions::group_by; analyse_groups.hpp averages them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rotavg::io {

// Rows left out by ReadOptions::drop_missing and skip_invalid.
struct DroppedRows {
  static constexpr std::size_t kLinesKept = 5;  // line numbers kept of each kind
  std::size_t missing = 0;                      // an empty, NA, NaN or nan cell
  std::size_t invalid = 0;                      // not a rotation
  std::vector<long> missing_lines;              // the first kLinesKept, 1-based
  std::vector<long> invalid_lines;
  std::size_t total() const { return missing + invalid; }
};

struct RowGroups {
  std::vector<std::string> columns;            // the key columns: header names, else "column N"
  std::vector<std::vector<std::string>> keys;  // each group's cells as written, first appearance
  std::vector<std::uint32_t> of_sample;        // the group of each sample of the set
  std::vector<std::size_t> missing, invalid;   // each group's dropped rows
  std::size_t size() const { return keys.size(); }
};

// "Subject=1, Joint=2" of group g.
std::string key_text(const RowGroups& groups, std::size_t g);
// The {key} of a figure per group (`render -o 'out-{key}.png'`, the window's
// small multiples): the cells joined by `_`, every character but letters,
// digits, `.` and `-` replaced by `-`.
std::string figure_key(const std::vector<std::string>& cells);

}  // namespace rotavg::io
