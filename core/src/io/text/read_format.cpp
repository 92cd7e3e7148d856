#include "io/text/read_format.hpp"

#include <algorithm>
#include <cctype>

#include "io/ascii.hpp"

namespace rotavg::io::detail {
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

int component_count(Kind kind) {
  switch (kind) {
    case Kind::matrix:
      return 9;
    case Kind::quat:
    case Kind::axis_angle:
      return 4;
    case Kind::rotvec:
    case Kind::euler:
      return 3;
  }
  return 0;
}

const std::vector<std::vector<std::string>>& component_names(Kind kind) {
  static const std::vector<std::vector<std::string>> matrix{
      {"r11"}, {"r12"}, {"r13"}, {"r21"}, {"r22"}, {"r23"}, {"r31"}, {"r32"}, {"r33"}};
  static const std::vector<std::vector<std::string>> quat{
      {"qw", "w"}, {"qx", "x"}, {"qy", "y"}, {"qz", "z"}};
  static const std::vector<std::vector<std::string>> rotvec{{"rx"}, {"ry"}, {"rz"}};
  static const std::vector<std::vector<std::string>> axis_angle{{"ax"}, {"ay"}, {"az"}, {"angle"}};
  static const std::vector<std::vector<std::string>> euler{{"a1"}, {"a2"}, {"a3"}};
  switch (kind) {
    case Kind::matrix:
      return matrix;
    case Kind::quat:
      return quat;
    case Kind::rotvec:
      return rotvec;
    case Kind::axis_angle:
      return axis_angle;
    case Kind::euler:
      return euler;
  }
  return quat;
}

std::optional<Format> parse_format(std::string_view name) {
  Format f;
  const std::string low = lower_ascii(name);
  if (low == "matrix") {
    f.kind = Kind::matrix;
  } else if (low == "quat-wxyz") {
    f.kind = Kind::quat;
  } else if (low == "quat-xyzw") {
    f.kind = Kind::quat;
    f.positional = {1, 2, 3, 0, 4, 5, 6, 7, 8};
  } else if (low == "rotvec") {
    f.kind = Kind::rotvec;
  } else if (low == "axis-angle") {
    f.kind = Kind::axis_angle;
  } else if (low.rfind("euler-", 0) == 0) {
    // The sequence keeps its case: upper intrinsic, lower extrinsic.
    const std::optional<EulerSequence> seq = parse_euler_sequence(name.substr(6));
    if (!seq) return std::nullopt;
    f.kind = Kind::euler;
    f.euler = *seq;
    f.name = "euler-" + to_string(*seq);
    return f;
  } else {
    return std::nullopt;
  }
  f.name = low;
  return f;
}

std::vector<std::string> format_names() {
  std::vector<std::string> names{"auto",      "matrix", "quat-wxyz",
                                 "quat-xyzw", "rotvec", "axis-angle"};
  for (const char* seq : kEulerSequences) {
    names.push_back("euler-" + upper_ascii(seq));
  }
  for (const char* seq : kEulerSequences) names.push_back(std::string("euler-") + seq);
  return names;
}

bool has_angles(Kind kind) {
  return kind == Kind::rotvec || kind == Kind::axis_angle || kind == Kind::euler;
}

}  // namespace rotavg::io::detail
