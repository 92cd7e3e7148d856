#include "io/arrays/array_blocks.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {
namespace {

double element(const unsigned char* p, const ArrayInfo& a) {
  if (a.item_size == 8) {
    std::uint64_t u = 0;
    std::memcpy(&u, p, 8);
    if (a.swap_bytes) u = __builtin_bswap64(u);
    double v = 0.0;
    std::memcpy(&v, &u, 8);
    return v;
  }
  std::uint32_t u = 0;
  std::memcpy(&u, p, 4);
  if (a.swap_bytes) u = __builtin_bswap32(u);
  float v = 0.0f;
  std::memcpy(&v, &u, 4);
  return static_cast<double>(v);
}

}  // namespace

void BlockReader::read(std::size_t begin, std::size_t end, std::vector<double>& out) {
  const std::size_t n = end - begin;
  out.resize(n * m_);
  if (ad_.sample_stride == 1 && m_ > 1) {  // one run of samples per component
    for (std::size_t c = 0; c < m_; ++c) {
      const unsigned char* p = bytes(ad_.component_offset[c] + begin, n);
      for (std::size_t s = 0; s < n; ++s) out[s * m_ + c] = element(p + s * a_.item_size, a_);
    }
    return;
  }
  // The samples one after the other: one run for the block.
  const std::size_t span =
      (n - 1) * ad_.sample_stride +
      *std::max_element(ad_.component_offset.begin(), ad_.component_offset.end()) + 1;
  const unsigned char* p = bytes(begin * ad_.sample_stride, span);
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t c = 0; c < m_; ++c) {
      out[s * m_ + c] =
          element(p + (s * ad_.sample_stride + ad_.component_offset[c]) * a_.item_size, a_);
    }
  }
}

const unsigned char* BlockReader::bytes(std::size_t first_element, std::size_t count) {
  const std::size_t at = a_.offset + first_element * a_.item_size;
  const std::size_t want = count * a_.item_size;
  const std::string_view got = a_.bytes->peek(at, want, scratch_);
  if (got.size() < want) {
    throw InputError(file_, 0, 0,
                     "truncated: " + a_.name + " " + shape_text(a_.shape) +
                         " needs data up to byte offset " + std::to_string(at + want) +
                         ", the file ends at " + std::to_string(at + got.size()));
  }
  return reinterpret_cast<const unsigned char*>(got.data());
}

}  // namespace rotavg::io::detail
