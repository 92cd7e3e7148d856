// Hand-made C3D bytes, Intel format, laid out field by field from c3d.org's
// format description, independent of rotavg's writer: for layouts that writer
// never makes (parameters before their group, locked names, a parameter
// section further on, descriptions, gaps between records) and for bad files.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace c3dfix {

inline std::string le16(int v) {
  const auto u = static_cast<std::uint16_t>(v);
  return std::string{static_cast<char>(u & 0xFF), static_cast<char>(u >> 8)};
}

inline std::string le32f(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  std::string s;
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((b >> (8 * i)) & 0xFF));
  return s;
}

// One record; `tail` (between the record and the next) is padding the
// next-pointer skips.
struct Record {
  int group = 0;  // negative: a group definition
  std::string name;
  int type = 0;  // parameters: -1, 1, 2, 4
  std::vector<int> dims;
  std::string data;
  std::string description;
  bool locked = false;
  std::string tail;
  bool last = false;  // a next-pointer of 0
};

inline Record group(int id, const std::string& name) {
  Record r;
  r.group = -id;
  r.name = name;
  r.description = "a group";
  return r;
}

inline Record i16(int g, const std::string& name, std::vector<int> values) {
  Record r;
  r.group = g;
  r.name = name;
  r.type = 2;
  if (values.size() != 1) r.dims = {static_cast<int>(values.size())};
  for (int v : values) r.data += le16(v);
  return r;
}

inline Record f32(int g, const std::string& name, float value) {
  Record r;
  r.group = g;
  r.name = name;
  r.type = 4;
  r.data = le32f(value);
  return r;
}

inline Record chars(int g, const std::string& name, const std::vector<std::string>& values,
                    int len) {
  Record r;
  r.group = g;
  r.name = name;
  r.type = -1;
  r.dims = {len, static_cast<int>(values.size())};
  for (const std::string& v : values) r.data += v + std::string(len - v.size(), ' ');
  return r;
}

inline std::string encode(const Record& r) {
  std::string body;  // after the next-pointer
  if (r.group < 0) {
    body += static_cast<char>(r.description.size());
    body += r.description;
  } else {
    body += static_cast<char>(r.type);
    body += static_cast<char>(r.dims.size());
    for (int d : r.dims) body += static_cast<char>(d);
    body += r.data;
    body += static_cast<char>(r.description.size());
    body += r.description;
  }
  body += r.tail;
  std::string out;
  out += static_cast<char>(r.locked ? -static_cast<int>(r.name.size()) : r.name.size());
  out += static_cast<char>(r.group);
  out += r.name;
  out += le16(r.last ? 0 : static_cast<int>(2 + body.size()));
  return out + body;
}

struct File {
  int parameter_block = 2;
  int processor = 84;
  int points = 3;
  int analog_per_frame = 0;
  int first_frame = 1, last_frame = 2;
  float scale = -1.0f;
  int data_block = 0;  // 0: right after the parameter section
  float rate = 100.0f;
  std::vector<Record> records;
  std::string data;          // the point (and analog) data
  int parameter_blocks = 0;  // 0: as many as needed

  std::string bytes() const {
    std::string params;
    params += '\x01';
    params += '\x50';
    params += '\0';  // patched
    params += static_cast<char>(processor);
    for (std::size_t i = 0; i < records.size(); ++i) {
      Record r = records[i];
      if (i + 1 == records.size()) r.last = true;
      params += encode(r);
    }
    params.resize((params.size() + 511) / 512 * 512, '\0');
    const int blocks = parameter_blocks ? parameter_blocks : static_cast<int>(params.size() / 512);
    params[2] = static_cast<char>(blocks);
    const int start =
        data_block ? data_block : parameter_block + static_cast<int>(params.size() / 512);
    std::string h;
    h += static_cast<char>(parameter_block);
    h += '\x50';
    h += le16(points) + le16(analog_per_frame) + le16(first_frame) + le16(last_frame) + le16(0);
    h += le32f(scale) + le16(start) + le16(0) + le32f(rate);
    h.resize(static_cast<std::size_t>(parameter_block - 1) * 512, '\0');
    return h + params + data;
  }
};

// Frame data of float storage: per point x, y, z, residual.
inline std::string float_points(const std::vector<std::vector<float>>& frames) {
  std::string s;
  for (const auto& f : frames)
    for (float v : f) s += le32f(v);
  return s;
}

}  // namespace c3dfix
