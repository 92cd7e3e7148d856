// The three processor formats of C3D files (c3d.org, "The C3D file format":
// parameter section byte 4 is 83 + 1 Intel, 2 DEC, 3 MIPS/SGI): Intel is
// little-endian IEEE, DEC little-endian integers and VAX F floats, MIPS
// big-endian IEEE.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace rotavg::io::detail {

enum class C3dProcessor : std::uint8_t { intel = 84, dec = 85, mips = 86 };

inline std::uint16_t c3d_u16(const unsigned char* p, C3dProcessor proc) {
  return proc == C3dProcessor::mips ? static_cast<std::uint16_t>(p[0] << 8 | p[1])
                                    : static_cast<std::uint16_t>(p[1] << 8 | p[0]);
}

inline std::int16_t c3d_i16(const unsigned char* p, C3dProcessor proc) {
  return static_cast<std::int16_t>(c3d_u16(p, proc));
}

// DEC F: two little-endian 16-bit words, the first holding sign, an excess-128
// exponent and the top of the mantissa 0.1fff... (hidden bit); exponent 0 is
// zero (or, with the sign set, a reserved operand: NaN here).
inline float dec_float(const unsigned char* p) {
  const std::uint32_t hi = static_cast<std::uint32_t>(p[1]) << 8 | p[0];
  const std::uint32_t lo = static_cast<std::uint32_t>(p[3]) << 8 | p[2];
  const int exponent = static_cast<int>((hi >> 7) & 0xFF);
  const bool negative = (hi & 0x8000) != 0;
  if (exponent == 0) return negative ? NAN : 0.0f;
  const std::uint32_t mantissa = (hi & 0x7F) << 16 | lo | 0x800000;
  const float v = std::ldexp(static_cast<float>(mantissa), exponent - 128 - 24);
  return negative ? -v : v;
}

inline float c3d_f32(const unsigned char* p, C3dProcessor proc) {
  if (proc == C3dProcessor::dec) return dec_float(p);
  std::uint32_t bits;
  if (proc == C3dProcessor::mips) {
    bits = static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
           static_cast<std::uint32_t>(p[2]) << 8 | p[3];
  } else {
    bits = static_cast<std::uint32_t>(p[3]) << 24 | static_cast<std::uint32_t>(p[2]) << 16 |
           static_cast<std::uint32_t>(p[1]) << 8 | p[0];
  }
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

}  // namespace rotavg::io::detail
