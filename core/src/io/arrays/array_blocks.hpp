// The elements of an array read block by block (a run of samples at a time,
// one run per component for planar layouts), decoded to double.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/arrays/array_shape.hpp"

namespace rotavg::io::detail {

// Reads the components of samples [begin, end) into `out` (canonical order,
// `m` per sample). Throws when the input has fewer bytes than the shape says.
class BlockReader {
 public:
  BlockReader(const ArrayInfo& a, const Addressing& ad, const std::string& file)
      : a_(a), ad_(ad), file_(file), m_(ad.component_offset.size()) {}
  void read(std::size_t begin, std::size_t end, std::vector<double>& out);

 private:
  const unsigned char* bytes(std::size_t first_element, std::size_t count);

  const ArrayInfo& a_;
  const Addressing& ad_;
  const std::string& file_;
  std::size_t m_;
  std::string scratch_;
};

}  // namespace rotavg::io::detail
