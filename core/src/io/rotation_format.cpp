#include "rotavg/core/io/rotation_format.hpp"

#include <algorithm>
#include <cctype>

#include "rotavg/core/text.hpp"

namespace rotavg::io {
namespace {

// Tait-Bryan, then proper Euler sequences.
const char* const kEulerSequences[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                       "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

// The angle a column name starts with ("yaw" of "yaw_deg"), "" when it names none.
std::string euler_word(const std::string& name) {
  static const char* const kWords[] = {"yaw",   "pitch", "roll",    "heading",   "attitude",
                                       "bank",  "tilt",  "azimuth", "elevation", "phi",
                                       "theta", "psi",   "alpha",   "beta",      "gamma"};
  std::size_t n = 0;
  while (n < name.size() && std::isalpha(static_cast<unsigned char>(name[n]))) ++n;
  const std::string word = name.substr(0, n);
  for (const char* w : kWords)
    if (word == w) return word;
  return {};
}

}  // namespace

std::string euler_header_refusal(const std::vector<std::string>& names) {
  std::vector<std::string> words;
  for (const std::string& n : names) {
    const std::string w = euler_word(n);
    // Three different angles (phi_x, phi_y, phi_z is a rotation vector).
    if (w.empty() || std::find(words.begin(), words.end(), w) != words.end()) return {};
    words.push_back(w);
  }
  if (words.size() != 3) return {};
  return "columns " + names[0] + ", " + names[1] + ", " + names[2] +
         " hold Euler angles in an unknown sequence: give --format euler-<seq> (e.g. euler-ZYX "
         "intrinsic for yaw, pitch, roll; euler-zyx extrinsic) and --degrees if they are in "
         "degrees";
}

int component_count(RotationKind kind) {
  switch (kind) {
    case RotationKind::matrix:
      return 9;
    case RotationKind::quat:
    case RotationKind::axis_angle:
      return 4;
    case RotationKind::rotvec:
    case RotationKind::euler:
      return 3;
  }
  return 0;
}

const std::vector<std::vector<std::string>>& component_names(RotationKind kind) {
  static const std::vector<std::vector<std::string>> matrix{
      {"r11"}, {"r12"}, {"r13"}, {"r21"}, {"r22"}, {"r23"}, {"r31"}, {"r32"}, {"r33"}};
  static const std::vector<std::vector<std::string>> quat{
      {"qw", "w"}, {"qx", "x"}, {"qy", "y"}, {"qz", "z"}};
  static const std::vector<std::vector<std::string>> rotvec{{"rx"}, {"ry"}, {"rz"}};
  static const std::vector<std::vector<std::string>> axis_angle{{"ax"}, {"ay"}, {"az"}, {"angle"}};
  static const std::vector<std::vector<std::string>> euler{{"a1"}, {"a2"}, {"a3"}};
  switch (kind) {
    case RotationKind::matrix:
      return matrix;
    case RotationKind::quat:
      return quat;
    case RotationKind::rotvec:
      return rotvec;
    case RotationKind::axis_angle:
      return axis_angle;
    case RotationKind::euler:
      return euler;
  }
  return quat;
}

std::optional<RotationFormat> parse_rotation_format(std::string_view name) {
  RotationFormat f;
  const std::string low = lower_ascii(name);
  if (low == "matrix") {
    f.kind = RotationKind::matrix;
  } else if (low == "quat-wxyz") {
    f.kind = RotationKind::quat;
  } else if (low == "quat-xyzw") {
    f.kind = RotationKind::quat;
    f.positional = {1, 2, 3, 0, 4, 5, 6, 7, 8};
  } else if (low == "rotvec") {
    f.kind = RotationKind::rotvec;
  } else if (low == "axis-angle") {
    f.kind = RotationKind::axis_angle;
  } else if (low.rfind("euler-", 0) == 0) {
    // The sequence keeps its case: upper intrinsic, lower extrinsic.
    const std::optional<EulerSequence> seq = parse_euler_sequence(name.substr(6));
    if (!seq) return std::nullopt;
    f.kind = RotationKind::euler;
    f.euler = *seq;
    f.name = "euler-" + to_string(*seq);
    return f;
  } else {
    return std::nullopt;
  }
  f.name = low;
  return f;
}

std::vector<std::string> rotation_format_names() {
  std::vector<std::string> names{"auto",      "matrix", "quat-wxyz",
                                 "quat-xyzw", "rotvec", "axis-angle"};
  for (const char* seq : kEulerSequences) {
    names.push_back("euler-" + upper_ascii(seq));
  }
  for (const char* seq : kEulerSequences) names.push_back(std::string("euler-") + seq);
  return names;
}

bool has_angles(RotationKind kind) {
  return kind == RotationKind::rotvec || kind == RotationKind::axis_angle ||
         kind == RotationKind::euler;
}

RotationFormat canonical_format(RotationKind kind) {
  switch (kind) {
    case RotationKind::matrix:
      return *parse_rotation_format("matrix");
    case RotationKind::rotvec:
      return *parse_rotation_format("rotvec");
    case RotationKind::axis_angle:
      return *parse_rotation_format("axis-angle");
    case RotationKind::euler:
      return *parse_rotation_format("euler-ZYX");
    case RotationKind::quat:
      break;
  }
  return *parse_rotation_format("quat-wxyz");
}

std::string rotation_format_list() {
  return "matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle, euler-<seq> (e.g. euler-ZYX "
         "intrinsic, euler-zyx extrinsic)";
}

std::vector<std::string> column_names(const RotationFormat& format) {
  const std::vector<std::vector<std::string>>& names = component_names(format.kind);
  std::vector<std::string> out;
  for (int k = 0; k < component_count(format.kind); ++k)
    out.push_back(names[std::size_t(format.positional[std::size_t(k)])].front());
  return out;
}

int rotation_components(const RotationFormat& format, const Quat& q, double* out) {
  double canonical[9];
  switch (format.kind) {
    case RotationKind::matrix: {
      const Mat3 m = matrix_from_quat(q);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) canonical[3 * r + c] = m(r, c);
      break;
    }
    case RotationKind::quat: {
      const double c[4] = {q.w(), q.x(), q.y(), q.z()};
      std::copy(c, c + 4, canonical);
      break;
    }
    case RotationKind::rotvec: {
      const Vec3 r = rotvec_from_quat(q);
      for (int i = 0; i < 3; ++i) canonical[i] = r[i];
      break;
    }
    case RotationKind::axis_angle: {
      const AxisAngle aa = axis_angle_from_quat(q);
      for (int i = 0; i < 3; ++i) canonical[i] = aa.axis[i];
      canonical[3] = aa.angle;
      break;
    }
    case RotationKind::euler: {
      const Vec3 e = euler_from_quat(q, format.euler);
      for (int i = 0; i < 3; ++i) canonical[i] = e[i];
      break;
    }
  }
  const int n = component_count(format.kind);
  for (int k = 0; k < n; ++k) out[k] = canonical[format.positional[std::size_t(k)]];
  return n;
}

}  // namespace rotavg::io
