// A C3D writer (c3d.org, "The C3D file format"): header block, parameter
// section of POINT (and TRIAL) records, then the point data, no analog data.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "rotavg/core/io/write_markers.hpp"

namespace rotavg::io {
namespace {

using Proc = C3dWriteOptions::Processor;

class Sink {
 public:
  explicit Sink(Proc proc) : proc_(proc) {}
  std::string bytes;

  void u8(int v) { bytes.push_back(static_cast<char>(static_cast<std::uint8_t>(v))); }
  void i16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (proc_ == Proc::mips) {
      u8(u >> 8);
      u8(u & 0xFF);
    } else {
      u8(u & 0xFF);
      u8(u >> 8);
    }
  }
  void f32(double value) {
    const auto v = static_cast<float>(value);
    if (proc_ == Proc::dec) return dec(v);
    std::uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    if (proc_ == Proc::mips) {
      for (int s = 24; s >= 0; s -= 8) u8(static_cast<int>((b >> s) & 0xFF));
    } else {
      for (int s = 0; s <= 24; s += 8) u8(static_cast<int>((b >> s) & 0xFF));
    }
  }
  void text(const std::string& s) { bytes += s; }
  void pad_to_block() { bytes.resize((bytes.size() + 511) / 512 * 512, '\0'); }
  void put_i16(std::size_t at, int v) {  // patch a word written before
    Sink s(proc_);
    s.i16(v);
    bytes.replace(at, 2, s.bytes);
  }

 private:
  // DEC F: sign, excess-128 exponent, 0.1fff mantissa with hidden bit, as two
  // little-endian words, the high word first.
  void dec(float v) {
    std::uint32_t hi = 0, lo = 0;
    if (v != 0.0f) {
      int e = 0;
      const double m = std::frexp(std::abs(static_cast<double>(v)), &e);  // m in [0.5, 1)
      if (e + 128 < 1 || e + 128 > 255) throw std::invalid_argument("C3D DEC: float out of range");
      const auto mant = static_cast<std::uint32_t>(std::ldexp(m, 24)) & 0x7FFFFF;
      hi = (v < 0 ? 0x8000u : 0u) | static_cast<std::uint32_t>(e + 128) << 7 | mant >> 16;
      lo = mant & 0xFFFF;
    }
    u8(static_cast<int>(hi & 0xFF));
    u8(static_cast<int>(hi >> 8));
    u8(static_cast<int>(lo & 0xFF));
    u8(static_cast<int>(lo >> 8));
  }
  Proc proc_;
};

// Parameter records chained by their next-pointers.
class Records {
 public:
  explicit Records(Sink& s) : s_(s) {}
  void group(int id, const std::string& name) {
    begin(-id, name);
    s_.u8(0);  // no description
  }
  void int16(int group, const std::string& name, const std::vector<int>& values) {
    begin(group, name);
    s_.u8(2);
    dims(values.size());
    for (int v : values) s_.i16(v);
    s_.u8(0);
  }
  void real(int group, const std::string& name, double value) {
    begin(group, name);
    s_.u8(4);
    s_.u8(0);
    s_.f32(value);
    s_.u8(0);
  }
  void strings(int group, const std::string& name, const std::vector<std::string>& values) {
    std::size_t len = 1;
    for (const std::string& v : values) len = std::max(len, v.size());
    begin(group, name);
    s_.u8(-1);
    s_.u8(values.size() == 1 ? 1 : 2);
    s_.u8(static_cast<int>(len));
    if (values.size() != 1) s_.u8(static_cast<int>(values.size()));
    for (const std::string& v : values) s_.text(v + std::string(len - v.size(), ' '));
    s_.u8(0);
  }
  void finish() { link(true); }

 private:
  void dims(std::size_t n) {
    s_.u8(1);
    s_.u8(static_cast<int>(n));
  }
  void begin(int id, const std::string& name) {
    link(false);
    s_.u8(static_cast<int>(name.size()));
    s_.u8(id);
    s_.text(name);
    pointer_ = s_.bytes.size();
    s_.i16(0);
  }
  void link(bool last) {  // the previous record's next-pointer
    if (pointer_ == 0) return;
    s_.put_i16(pointer_, last ? 0 : static_cast<int>(s_.bytes.size() - pointer_));
  }
  Sink& s_;
  std::size_t pointer_ = 0;
};

}  // namespace

std::string c3d_bytes(const MarkerTrajectories& data, const C3dWriteOptions& o) {
  const std::size_t points = data.markers();
  if (points > 65535) throw std::invalid_argument("C3D: more than 65535 markers");
  if (o.parameter_block < 2 || o.parameter_block > 255)
    throw std::invalid_argument("C3D: parameter block must be in 2..255");
  const std::size_t frames = data.frames;
  const double scale = o.floats ? -std::abs(o.scale_mm) : std::abs(o.scale_mm);
  const double rate = data.rate_hz > 0 ? data.rate_hz : 1.0;
  const int short_frames = static_cast<int>(std::min<std::size_t>(frames, 65535));

  // The parameter section first, to know where the data start.
  Sink params(o.processor);
  params.u8(1);
  params.u8(0x50);
  params.u8(0);  // blocks: patched below
  params.u8(o.processor == Proc::intel ? 84 : o.processor == Proc::dec ? 85 : 86);
  Records r(params);
  r.group(1, "POINT");
  r.int16(1, "USED", {static_cast<int>(points)});
  r.real(1, "SCALE", scale);
  r.real(1, "RATE", rate);
  r.int16(1, "DATA_START", {0});
  const std::size_t data_start_at = params.bytes.size() - 3;  // its value, patched below
  const bool long_count = frames > 65535;
  if (long_count && o.long_frames == C3dWriteOptions::LongFrames::point_frames_float) {
    r.real(1, "FRAMES", static_cast<double>(frames));
  } else {
    r.int16(1, "FRAMES", {short_frames});
  }
  r.strings(1, "UNITS", {"mm"});
  std::vector<std::string> labels(
      data.labels.begin(),
      data.labels.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(points, 255)));
  if (!labels.empty()) r.strings(1, "LABELS", labels);
  if (points > 255) r.strings(1, "LABELS2", {data.labels.begin() + 255, data.labels.end()});
  if (long_count && o.long_frames == C3dWriteOptions::LongFrames::long_frames)
    r.real(1, "LONG_FRAMES", static_cast<double>(frames));
  if (long_count && o.long_frames == C3dWriteOptions::LongFrames::trial_fields) {
    r.group(2, "TRIAL");
    r.int16(2, "ACTUAL_START_FIELD", {1, 0});
    r.int16(2, "ACTUAL_END_FIELD",
            {static_cast<int>(frames & 0xFFFF), static_cast<int>(frames >> 16)});
  }
  r.finish();
  params.pad_to_block();
  const std::size_t blocks = params.bytes.size() / 512;
  params.bytes[2] = static_cast<char>(blocks);
  const std::size_t data_block = static_cast<std::size_t>(o.parameter_block) + blocks;
  if (data_block > 65535) throw std::invalid_argument("C3D: parameter section too large");
  params.put_i16(data_start_at, static_cast<int>(data_block));

  Sink out(o.processor);
  out.u8(o.parameter_block);
  out.u8(0x50);
  out.i16(static_cast<int>(points));
  out.i16(0);  // analog samples per frame
  out.i16(1);
  out.i16(short_frames);
  out.i16(0);
  out.f32(scale);
  out.i16(static_cast<int>(data_block));
  out.i16(0);
  out.f32(rate);
  out.pad_to_block();
  out.bytes.resize((static_cast<std::size_t>(o.parameter_block) - 1) * 512, '\0');
  out.bytes += params.bytes;

  out.bytes.reserve(out.bytes.size() + frames * points * (o.floats ? 16 : 8));
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < points; ++k) {
      const bool seen = data.seen(f, k);
      const Vec3 p = seen ? data.at(f, k) : Vec3::Zero();
      if (o.floats) {
        for (int j = 0; j < 3; ++j) out.f32(p[j]);
        out.f32(seen ? 0.0 : -1.0);
      } else {
        for (int j = 0; j < 3; ++j) {
          const double v = std::round(p[j] / scale);
          if (!(std::abs(v) <= 32767.0))
            throw std::invalid_argument("C3D: a coordinate does not fit the integer scale");
          out.i16(static_cast<int>(v));
        }
        out.i16(seen ? 0 : -1);
      }
    }
  }
  out.pad_to_block();
  return out.bytes;
}

}  // namespace rotavg::io
