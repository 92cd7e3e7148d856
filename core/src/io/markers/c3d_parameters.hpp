// The parameter section of a C3D file (c3d.org, "The parameter section"):
// a 4-byte header (parameter blocks, processor type), then group and
// parameter records chained by their next-pointers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/markers/c3d_bytes.hpp"

namespace rotavg::io::detail {

struct C3dParameter {
  std::string group, name;  // upper case, as "POINT", "LABELS"
  int type = 0;             // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  std::size_t data = 0;    // byte offset of the values in the file
  std::size_t offset = 0;  // byte offset of the record
  std::size_t count() const;
};

class C3dParameters {
 public:
  // Parses the section starting at byte `start` of `bytes`. Throws InputError.
  C3dParameters(std::string_view bytes, std::size_t start, const std::string& file);

  C3dProcessor processor() const { return processor_; }
  const C3dParameter* find(const std::string& group, const std::string& name) const;
  // Value `index` as a number: int16 unsigned when `unsigned16` (counts).
  double number(const C3dParameter& p, std::size_t index = 0, bool unsigned16 = false) const;
  std::optional<double> number(const std::string& group, const std::string& name,
                               bool unsigned16 = false) const;
  // A char parameter as strings of dims[0] characters, trailing blanks trimmed.
  std::vector<std::string> strings(const C3dParameter& p) const;
  // What was read in spite of the file: parameters past the declared section.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string_view bytes_;
  std::string file_;
  C3dProcessor processor_ = C3dProcessor::intel;
  std::vector<C3dParameter> params_;
  std::vector<std::string> warnings_;
};

}  // namespace rotavg::io::detail
