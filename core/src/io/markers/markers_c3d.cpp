// C3D point data (c3d.org, "The C3D file format"): a 512-byte header block,
// the parameter section, then per frame X, Y, Z and a residual word for each
// point (16-bit integers times |POINT:SCALE| when the scale is positive,
// floats when it is negative), followed by the frame's analog samples, which
// are skipped.
#include <cmath>
#include <string>

#include "io/huge_pages.hpp"
#include "io/markers/c3d_parameters.hpp"
#include "rotavg/core/io/read_markers.hpp"

namespace rotavg::io {
namespace {

using detail::C3dParameter;
using detail::C3dParameters;
using detail::C3dProcessor;

constexpr std::size_t kBlock = 512;

[[noreturn]] void fail(const std::string& file, std::size_t at, const std::string& what) {
  throw InputError(file, 0, 0, "byte offset " + std::to_string(at) + ": " + what);
}

[[noreturn]] void fail_param(const std::string& file, const std::string& param,
                             const std::string& what) {
  throw InputError(file, 0, 0, "parameter " + param + ": " + what);
}

// The frame count: POINT:LONG_FRAMES, else the TRIAL fields when POINT:FRAMES
// is at its 16-bit limit, else POINT:FRAMES (a float or an unsigned int16),
// else the header's first and last frame (c3d.org, "The C3D frame count").
std::size_t frame_count(const C3dParameters& params, std::size_t header_frames,
                        const std::string& file) {
  const auto checked = [&](double v, const char* param) {
    if (!(v >= 0.0 && v <= 4294967295.0)) fail_param(file, param, "not a frame count");
    return static_cast<std::size_t>(v);
  };
  if (const auto v = params.number("POINT", "LONG_FRAMES")) return checked(*v, "POINT:LONG_FRAMES");
  const C3dParameter* frames = params.find("POINT", "FRAMES");
  const double point_frames = frames != nullptr && frames->type != -1 && frames->count() > 0
                                  ? params.number(*frames, 0, true)
                                  : static_cast<double>(header_frames);
  const C3dParameter* start = params.find("TRIAL", "ACTUAL_START_FIELD");
  const C3dParameter* end = params.find("TRIAL", "ACTUAL_END_FIELD");
  if (point_frames >= 65535.0 && start != nullptr && end != nullptr && start->type == 2 &&
      end->type == 2 && start->count() >= 2 && end->count() >= 2) {
    // Two unsigned words, least significant first, make a 32-bit frame number.
    const auto field = [&](const C3dParameter& p) {
      return params.number(p, 0, true) + 65536.0 * params.number(p, 1, true);
    };
    const double n = field(*end) - field(*start) + 1.0;
    if (n >= 1.0) return checked(n, "TRIAL:ACTUAL_END_FIELD");
  }
  return checked(point_frames, "POINT:FRAMES");
}

std::vector<std::string> point_labels(const C3dParameters& params, std::size_t points,
                                      const std::string& file) {
  std::vector<std::string> labels;
  for (const char* name : {"LABELS", "LABELS2", "LABELS3", "LABELS4"}) {
    if (labels.size() >= points) break;
    const C3dParameter* p = params.find("POINT", name);
    if (p == nullptr) break;
    for (std::string& s : params.strings(*p)) labels.push_back(std::move(s));
  }
  if (labels.size() < points)
    fail_param(file, "POINT:LABELS",
               std::to_string(labels.size()) + " labels for " + std::to_string(points) +
                   " points (POINT:USED)");
  labels.resize(points);
  for (std::size_t i = 0; i < points; ++i) {
    if (labels[i].empty()) labels[i] = "point" + std::to_string(i + 1);
  }
  return labels;
}

// Marks the points listed under POINT:ANGLES, FORCES, MOMENTS and POWERS
// (Vicon's model outputs stored as points) in out.model_output.
void mark_model_outputs(const C3dParameters& params, MarkerTrajectories& out) {
  out.model_output.assign(out.labels.size(), 0);
  for (const char* group : {"ANGLES", "FORCES", "MOMENTS", "POWERS"}) {
    const C3dParameter* p = params.find("POINT", group);
    if (p == nullptr) continue;
    for (const std::string& label : params.strings(*p)) {
      for (std::size_t i = 0; i < out.labels.size(); ++i)
        if (!label.empty() && out.labels[i] == label) out.model_output[i] = 1;
    }
  }
}

template <C3dProcessor P, bool Float>
void read_points(const unsigned char* data, std::size_t frames, std::size_t points,
                 std::size_t frame_bytes, double scale, double to_mm, MarkerTrajectories& out) {
  constexpr std::size_t word = Float ? 4 : 2;
#pragma omp parallel for schedule(static) if (frames * points >= 65536)
  for (std::ptrdiff_t fi = 0; fi < static_cast<std::ptrdiff_t>(frames); ++fi) {
    const auto f = static_cast<std::size_t>(fi);
    const unsigned char* p = data + f * frame_bytes;
    Vec3* pos = out.positions.data() + f * points;
    std::uint8_t* seen = out.visible.data() + f * points;
    for (std::size_t k = 0; k < points; ++k, p += 4 * word) {
      double x, y, z, residual;
      if constexpr (Float) {
        x = detail::c3d_f32(p, P);
        y = detail::c3d_f32(p + 4, P);
        z = detail::c3d_f32(p + 8, P);
        residual = detail::c3d_f32(p + 12, P);
      } else {
        x = detail::c3d_i16(p, P) * scale;
        y = detail::c3d_i16(p + 2, P) * scale;
        z = detail::c3d_i16(p + 4, P) * scale;
        residual = detail::c3d_i16(p + 6, P);
      }
      // A negative residual word marks a point not seen in this frame; so does
      // (0,0,0) whatever its residual (Vicon Workstation writes gaps so).
      const bool ok = residual >= 0.0 && std::isfinite(x) && std::isfinite(y) && std::isfinite(z) &&
                      !(x == 0.0 && y == 0.0 && z == 0.0);
      seen[k] = ok ? 1 : 0;
      pos[k] = ok ? Vec3(x * to_mm, y * to_mm, z * to_mm) : Vec3::Zero();
    }
  }
}

}  // namespace

MarkerTrajectories parse_c3d(std::string_view bytes, const std::string& name) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < kBlock)
    fail(name, bytes.size(),
         "a C3D file needs a 512-byte header, the file has " + std::to_string(bytes.size()) +
             " bytes");
  if (b[1] != 0x50) fail(name, 1, "not a C3D file (key byte is not 0x50)");
  if (b[0] < 2) fail(name, 0, "parameter block pointer " + std::to_string(b[0]) + " (at least 2)");
  const std::size_t param_start = (static_cast<std::size_t>(b[0]) - 1) * kBlock;
  const C3dParameters params(bytes, param_start, name);
  const C3dProcessor proc = params.processor();

  // Header words (1-based in the description): 2 points, 3 analog samples per
  // frame, 4-5 first and last frame, 7-8 scale, 9 data start, 11-12 rate.
  const std::size_t header_points = detail::c3d_u16(b + 2, proc);
  const std::size_t analog_per_frame = detail::c3d_u16(b + 4, proc);
  const int first = detail::c3d_u16(b + 6, proc), last = detail::c3d_u16(b + 8, proc);
  const double header_scale = detail::c3d_f32(b + 12, proc);
  const std::size_t header_start = detail::c3d_u16(b + 16, proc);
  const double header_rate = detail::c3d_f32(b + 20, proc);

  std::size_t points = header_points;
  if (const auto used = params.number("POINT", "USED", true)) {
    if (static_cast<std::size_t>(*used) != header_points)
      fail_param(name, "POINT:USED",
                 std::to_string(static_cast<std::size_t>(*used)) + " points, the header says " +
                     std::to_string(header_points));
    points = static_cast<std::size_t>(*used);
  }
  const double scale = params.number("POINT", "SCALE").value_or(header_scale);
  if (!std::isfinite(scale) || scale == 0.0)
    fail_param(name, "POINT:SCALE", "the scale must be a non-zero number");
  const bool is_float = scale < 0.0;  // a negative scale: float storage
  const double rate = params.number("POINT", "RATE").value_or(header_rate);
  if (!std::isfinite(rate) || rate <= 0.0)
    fail_param(name, "POINT:RATE", "the rate must be positive");
  std::size_t data_start = header_start;
  if (const auto start = params.number("POINT", "DATA_START", true)) {
    if (static_cast<std::size_t>(*start) != header_start)
      fail_param(name, "POINT:DATA_START",
                 "block " + std::to_string(static_cast<std::size_t>(*start)) +
                     ", the header says " + std::to_string(header_start));
  }
  const std::size_t header_frames = last >= first ? static_cast<std::size_t>(last - first + 1) : 0;
  std::size_t frames = frame_count(params, header_frames, name);

  MarkerTrajectories out;
  out.warnings = params.warnings();
  out.rate_hz = rate;
  out.labels = point_labels(params, points, name);
  std::string units = "mm";
  if (const C3dParameter* u = params.find("POINT", "UNITS")) {
    const std::vector<std::string> s = params.strings(*u);
    if (!s.empty() && !s[0].empty()) units = s[0];
  }
  const double to_mm = millimetres_per_unit(units);
  if (to_mm == 0.0) fail_param(name, "POINT:UNITS", "unknown unit '" + units + "'");
  out.units = units;
  if (points == 0) return out;  // a file of analog data only
  if (data_start < 2)
    fail(name, 16, "data start block " + std::to_string(data_start) + " (at least 2)");
  if (frames == 0) fail_param(name, "POINT:FRAMES", "no frames");

  const std::size_t word = is_float ? 4 : 2;
  const std::size_t frame_bytes = (points * 4 + analog_per_frame) * word;
  const std::size_t begin = (data_start - 1) * kBlock;
  if (begin > bytes.size()) fail(name, 16, "the point data start past the end of the file");
  const std::size_t available = (bytes.size() - begin) / frame_bytes;
  const std::size_t rest = bytes.size() - begin - std::min(available, frames) * frame_bytes;
  const std::string_view tail = bytes.substr(begin + std::min(available, frames) * frame_bytes);
  const bool cut_in_a_frame =
      available < frames && tail.find_first_not_of('\0') != std::string_view::npos;
  if (available == 0 || cut_in_a_frame)  // a file cut in the middle of a frame: truncated
    fail(name, begin + available * frame_bytes,
         "the file ends in frame " + std::to_string(available + 1) + " of " +
             std::to_string(frames) + " (" + std::to_string(frame_bytes) + " bytes per frame)");
  if (available < frames) {  // Optotrak: the header counts frames never written; read those present
    out.warnings.push_back(name + ": byte offset " +
                           std::to_string(begin + available * frame_bytes) + ": the header says " +
                           std::to_string(frames) + " frames, the file holds " +
                           std::to_string(available) +
                           (rest > 0 ? " (and " + std::to_string(rest) + " zero bytes)" : "") +
                           "; the frames present are read");
    frames = available;
  }
  mark_model_outputs(params, out);

  out.frames = frames;
  out.positions.resize(frames * points);  // Eigen's constructor leaves the memory untouched
  prefer_huge_pages(out.positions.data(), out.positions.size() * sizeof(Vec3));
  out.visible.resize(frames * points);
  out.time.resize(frames);
  for (std::size_t f = 0; f < frames; ++f) out.time[f] = static_cast<double>(f) / rate;
  const double s = std::abs(scale);
  const unsigned char* data = b + begin;
  switch (proc) {
    case C3dProcessor::intel:
      is_float
          ? read_points<C3dProcessor::intel, true>(data, frames, points, frame_bytes, s, to_mm, out)
          : read_points<C3dProcessor::intel, false>(data, frames, points, frame_bytes, s, to_mm,
                                                    out);
      break;
    case C3dProcessor::dec:
      is_float
          ? read_points<C3dProcessor::dec, true>(data, frames, points, frame_bytes, s, to_mm, out)
          : read_points<C3dProcessor::dec, false>(data, frames, points, frame_bytes, s, to_mm, out);
      break;
    case C3dProcessor::mips:
      is_float
          ? read_points<C3dProcessor::mips, true>(data, frames, points, frame_bytes, s, to_mm, out)
          : read_points<C3dProcessor::mips, false>(data, frames, points, frame_bytes, s, to_mm,
                                                   out);
      break;
  }
  return out;
}

}  // namespace rotavg::io
