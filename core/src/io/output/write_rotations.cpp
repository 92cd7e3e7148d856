// CSV writer for rotation data sets; the inverse of read_rotations.
#include "rotavg/core/io/write_rotations.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "rotavg/core/euler.hpp"
#include "rotavg/core/io/output_file.hpp"

namespace rotavg::io {
namespace {

const char* const kFixedFormats[] = {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle"};

std::optional<EulerSequence> euler_of(const std::string& format) {
  if (format.rfind("euler-", 0) != 0) return std::nullopt;
  return parse_euler_sequence(std::string_view(format).substr(6));
}

std::string header_of(const std::string& format) {
  if (format == "matrix") return "r11,r12,r13,r21,r22,r23,r31,r32,r33";
  if (format == "quat-wxyz") return "qw,qx,qy,qz";
  if (format == "quat-xyzw") return "qx,qy,qz,qw";
  if (format == "rotvec") return "rx,ry,rz";
  if (format == "axis-angle") return "ax,ay,az,angle";
  return "a1,a2,a3";  // euler-<seq>
}

// The row's numbers in the format's column order.
int components(const Quat& q, const std::string& format, const std::optional<EulerSequence>& seq,
               double* v) {
  if (seq) {
    const Vec3 e = euler_from_quat(q, *seq);
    for (int i = 0; i < 3; ++i) v[i] = e[i];
    return 3;
  }
  if (format == "matrix") {
    const Mat3 m = matrix_from_quat(q);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) v[3 * r + c] = m(r, c);
    return 9;
  }
  if (format == "quat-wxyz" || format == "quat-xyzw") {
    const bool w_first = format == "quat-wxyz";
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int i = 0; i < 4; ++i) v[i] = c[w_first ? i : (i + 1) % 4];
    return 4;
  }
  if (format == "rotvec") {
    const Vec3 r = rotvec_from_quat(q);
    for (int i = 0; i < 3; ++i) v[i] = r[i];
    return 3;
  }
  const AxisAngle aa = axis_angle_from_quat(q);
  for (int i = 0; i < 3; ++i) v[i] = aa.axis[i];
  v[3] = aa.angle;
  return 4;
}

// Labels are quoted ("" for a quote) when they hold a delimiter, a comment
// sign, blanks or nothing; newlines, which the reader forbids, become blanks.
std::string label_field(const std::string& label) {
  std::string s = label;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  const bool plain = !s.empty() && s.find_first_of(",\"# \t") == std::string::npos;
  if (plain) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void write_comment(std::ostream& out, const std::string& comment) {
  out << "# rotavg " << ROTAVG_VERSION;
  std::size_t start = 0;
  bool first = true;
  while (start < comment.size()) {
    std::size_t end = comment.find('\n', start);
    if (end == std::string::npos) end = comment.size();
    std::string line = comment.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out << (first ? (line.empty() ? "" : " ") : "\n#" + std::string(line.empty() ? "" : " "))
        << line;
    first = false;
    start = end + 1;
  }
  out << '\n';
}

void check_arguments(const RotationSet& set, const std::string& format) {
  if (!is_writable_format(format))
    throw std::invalid_argument("unknown output format '" + format +
                                "' (matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle, "
                                "euler-<seq>)");
  if (set.weighted() && set.weights.size() != set.size())
    throw std::invalid_argument("the set has a different number of weights and rotations");
  if (!set.labels.empty() && set.labels.size() != set.size())
    throw std::invalid_argument("the set has a different number of labels and rotations");
  if (!set.times.empty() && set.times.size() != set.size())
    throw std::invalid_argument("the set has a different number of times and rotations");
}

}  // namespace

std::vector<std::string> writable_formats() {
  std::vector<std::string> out(std::begin(kFixedFormats), std::end(kFixedFormats));
  for (bool intrinsic : {true, false})
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          if (a != b && b != c)
            out.push_back("euler-" + to_string(EulerSequence{{a, b, c}, intrinsic}));
  return out;
}

bool is_writable_format(const std::string& format) {
  for (const char* f : kFixedFormats)
    if (format == f) return true;
  return euler_of(format).has_value();
}

void write_rotations_csv(std::ostream& out, const RotationSet& set, const std::string& format,
                         const std::string& comment) {
  check_arguments(set, format);
  const std::optional<EulerSequence> seq = euler_of(format);

  write_comment(out, comment);
  out << header_of(format) << (set.weighted() ? ",weight" : "")
      << (set.times.empty() ? "" : ",time") << (set.labels.empty() ? "" : ",label") << '\n';
  char buf[40];
  std::string row;
  for (std::size_t i = 0; i < set.size(); ++i) {
    double v[9];
    const int n = components(set.rotations[i], format, seq, v);
    row.clear();
    for (int k = 0; k < n; ++k) {
      std::snprintf(buf, sizeof buf, k == 0 ? "%.17g" : ",%.17g", v[k]);
      row += buf;
    }
    if (set.weighted()) {
      std::snprintf(buf, sizeof buf, ",%.17g", set.weights[i]);
      row += buf;
    }
    if (!set.times.empty()) {  // seconds, the shortest text that reads back as the same double
      buf[0] = ',';
      const std::to_chars_result t = std::to_chars(buf + 1, buf + sizeof buf, set.times[i]);
      row.append(buf, t.ptr);
    }
    if (!set.labels.empty()) row += "," + label_field(set.labels[i]);
    row += '\n';
    out << row;
  }
  out.flush();
  if (!out) throw std::runtime_error("writing the rotations failed");
}

void write_rotations_file(const std::string& path, const RotationSet& set,
                          const std::string& format, const std::string& comment) {
  // Check the arguments before touching the file system.
  check_arguments(set, format);
  OutputFile out(path);  // refuses what cannot be written; removes its temporary on error
  try {
    std::ofstream file(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!file) throw OutputError(path + ": cannot write");
    write_rotations_csv(file, set, format, comment);
    file.close();
    if (!file) throw OutputError(path + ": write failed");
  } catch (const OutputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // Stream failures deep in the writer name no path: add it.
    throw OutputError(path + ": " + e.what());
  }
  out.commit();
}

}  // namespace rotavg::io
