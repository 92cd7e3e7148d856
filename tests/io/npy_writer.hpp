// Test-only writers of NumPy files: a .npy in any dtype the reader takes
// (float64/float32), byte order ('<', '>', '='), memory order (C, Fortran) and
// format version, and .npz archives of stored or deflated entries. Values are
// given in C order of the shape (the last index fastest), as NumPy prints them.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace iotest {

struct NpyStyle {
  bool f32 = false;
  char byte_order = '<';  // '<', '>' or '='
  bool fortran = false;
  int version = 1;
  std::string extra_header;  // appended inside the dict, e.g. "'x': 1, "
};

inline bool host_little() {
  const std::uint16_t one = 1;
  unsigned char b = 0;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

inline std::string npy_dict(const std::vector<std::size_t>& shape, const NpyStyle& s) {
  std::string shape_text = "(";
  for (std::size_t d : shape) shape_text += std::to_string(d) + ", ";
  if (shape.size() > 1) shape_text.resize(shape_text.size() - 2);
  if (shape.size() == 1) shape_text.resize(shape_text.size() - 1);  // "(5,)"
  shape_text += ")";
  return std::string("{'descr': '") + s.byte_order + (s.f32 ? "f4" : "f8") +
         "', 'fortran_order': " + (s.fortran ? "True" : "False") + ", 'shape': " + shape_text +
         ", " + s.extra_header + "}";
}

// Magic, version, length and `dict` padded with blanks to a multiple of 64.
inline std::string npy_header(const std::string& dict, int version) {
  const std::size_t length_bytes = version == 1 ? 2 : 4;
  std::string text = dict;
  const std::size_t fixed = 8 + length_bytes;
  while ((fixed + text.size() + 1) % 64 != 0) text += ' ';
  text += '\n';
  std::string h = "\x93NUMPY";
  h += static_cast<char>(version);
  h += '\0';
  for (std::size_t k = 0; k < length_bytes; ++k)
    h += static_cast<char>((text.size() >> (8 * k)) & 0xFF);
  return h + text;
}

// The raw values: `c_values` (C order of `shape`) laid out as `s` says.
inline std::string npy_data(const std::vector<std::size_t>& shape,
                            const std::vector<double>& c_values, const NpyStyle& s) {
  std::vector<double> laid = c_values;
  if (s.fortran && shape.size() > 1) {
    // Element with C index i goes to its Fortran position.
    std::vector<std::size_t> c_stride(shape.size(), 1), f_stride(shape.size(), 1);
    for (std::size_t d = shape.size() - 1; d-- > 0;) c_stride[d] = c_stride[d + 1] * shape[d + 1];
    for (std::size_t d = 1; d < shape.size(); ++d) f_stride[d] = f_stride[d - 1] * shape[d - 1];
    for (std::size_t i = 0; i < c_values.size(); ++i) {
      std::size_t f = 0;
      for (std::size_t d = 0; d < shape.size(); ++d)
        f += (i / c_stride[d] % shape[d]) * f_stride[d];
      laid[f] = c_values[i];
    }
  }
  const bool little = s.byte_order == '<' || (s.byte_order == '=' && host_little());
  const bool swap = little != host_little();
  const std::size_t size = s.f32 ? 4 : 8;
  std::string out(laid.size() * size, '\0');
  for (std::size_t i = 0; i < laid.size(); ++i) {
    unsigned char b[8];
    if (s.f32) {
      const float f = static_cast<float>(laid[i]);
      std::memcpy(b, &f, 4);
    } else {
      std::memcpy(b, &laid[i], 8);
    }
    for (std::size_t k = 0; k < size; ++k)
      out[i * size + k] = static_cast<char>(b[swap ? size - 1 - k : k]);
  }
  return out;
}

inline std::string npy_bytes(const std::vector<std::size_t>& shape,
                             const std::vector<double>& c_values, const NpyStyle& s = {}) {
  return npy_header(npy_dict(shape, s), s.version) + npy_data(shape, c_values, s);
}

// A ZIP archive of (name, bytes) entries, stored or raw-deflated.
inline std::string zip_bytes(const std::vector<std::pair<std::string, std::string>>& files,
                             bool deflated = false) {
  const auto put = [](std::string& out, std::uint64_t v, int n) {
    for (int k = 0; k < n; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
  };
  std::string out, directory;
  for (const auto& [name, data] : files) {
    std::string body = data;
    if (deflated) {
      z_stream z{};
      deflateInit2(&z, 6, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
      body.assign(deflateBound(&z, data.size()), '\0');
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
      z.avail_in = static_cast<uInt>(data.size());
      z.next_out = reinterpret_cast<Bytef*>(body.data());
      z.avail_out = static_cast<uInt>(body.size());
      deflate(&z, Z_FINISH);
      body.resize(z.total_out);
      deflateEnd(&z);
    }
    const std::uint32_t crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    const std::size_t offset = out.size();
    const int method = deflated ? 8 : 0;
    std::string local = "PK\x03\x04";
    put(local, 20, 2);
    put(local, 0, 2);
    put(local, method, 2);
    put(local, 0, 4);  // time, date
    put(local, crc, 4);
    put(local, body.size(), 4);
    put(local, data.size(), 4);
    put(local, name.size(), 2);
    put(local, 0, 2);
    out += local + name + body;
    std::string central = "PK\x01\x02";
    put(central, 20, 2);
    put(central, 20, 2);
    put(central, 0, 2);
    put(central, method, 2);
    put(central, 0, 4);
    put(central, crc, 4);
    put(central, body.size(), 4);
    put(central, data.size(), 4);
    put(central, name.size(), 2);
    put(central, 0, 2);  // extra
    put(central, 0, 2);  // comment
    put(central, 0, 2);  // disk
    put(central, 0, 2);  // internal attributes
    put(central, 0, 4);  // external attributes
    put(central, offset, 4);
    directory += central + name;
  }
  const std::size_t dir_at = out.size();
  out += directory;
  std::string end = "PK\x05\x06";
  put(end, 0, 4);
  put(end, files.size(), 2);
  put(end, files.size(), 2);
  put(end, directory.size(), 4);
  put(end, dir_at, 4);
  put(end, 0, 2);
  return out + end;
}

}  // namespace iotest
