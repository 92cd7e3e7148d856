// The rotation shapes of array files (NumPy and MAT-file tests alike): the
// same random rotations as an array of each shape, and as the text table the
// text reader takes, so that the two readers can be compared.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "io_test_util.hpp"

namespace iotest {

enum class ArrayShape { n33, _33n, n9, n4_wxyz, n4_xyzw, n4_axis_angle, n3_rotvec };

struct ArrayCase {
  std::vector<std::size_t> shape;
  std::vector<double> c_values;  // C order of `shape`
  std::string table;             // the same rotations as headerless text rows
  std::string format;            // --format for both readers
};

inline const char* shape_name(ArrayShape s) {
  switch (s) {
    case ArrayShape::n33:
      return "Nx3x3";
    case ArrayShape::_33n:
      return "3x3xN";
    case ArrayShape::n9:
      return "Nx9";
    case ArrayShape::n4_wxyz:
      return "Nx4 wxyz";
    case ArrayShape::n4_xyzw:
      return "Nx4 xyzw";
    case ArrayShape::n4_axis_angle:
      return "Nx4 axis-angle";
    case ArrayShape::n3_rotvec:
      return "Nx3 rotvec";
  }
  return "?";
}

inline const std::vector<ArrayShape>& all_shapes() {
  static const std::vector<ArrayShape> all{
      ArrayShape::n33,     ArrayShape::_33n,          ArrayShape::n9,       ArrayShape::n4_wxyz,
      ArrayShape::n4_xyzw, ArrayShape::n4_axis_angle, ArrayShape::n3_rotvec};
  return all;
}

// `round` maps each value as the array stores it (e.g. to float32), so that
// the table holds exactly what the array holds. `angle_scale` multiplies angles.
template <class Round>
ArrayCase array_case(ArrayShape shape, const std::vector<Quat>& qs, Round round,
                     double angle_scale = 1.0) {
  const std::size_t n = qs.size();
  ArrayCase c;
  std::vector<std::vector<double>> rows;  // per rotation, in the table's column order
  for (const Quat& q : qs) {
    const Eigen::Matrix3d m = q.toRotationMatrix();
    const Eigen::AngleAxisd aa(q);
    std::vector<double> r;
    r.reserve(
        9);  // (also keeps GCC 12's -Wnonnull false alarm on assigning to an empty vector away)
    switch (shape) {
      case ArrayShape::n33:
      case ArrayShape::_33n:
      case ArrayShape::n9:
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r.push_back(m(i, j));
        break;
      case ArrayShape::n4_wxyz:
        r = {q.w(), q.x(), q.y(), q.z()};
        break;
      case ArrayShape::n4_xyzw:
        r = {q.x(), q.y(), q.z(), q.w()};
        break;
      case ArrayShape::n4_axis_angle:
        r = {aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle() * angle_scale};
        break;
      case ArrayShape::n3_rotvec: {
        const Eigen::Vector3d v = aa.axis() * aa.angle() * angle_scale;
        r = {v.x(), v.y(), v.z()};
        break;
      }
    }
    for (double& v : r) v = round(v);
    rows.push_back(r);
  }
  const std::size_t k = rows[0].size();
  switch (shape) {
    case ArrayShape::n33:
      c.shape = {n, 3, 3};
      break;
    case ArrayShape::_33n:
      c.shape = {3, 3, n};
      break;
    default:
      c.shape = {n, k};
      break;
  }
  if (shape == ArrayShape::_33n) {
    for (std::size_t e = 0; e < 9; ++e)
      for (std::size_t s = 0; s < n; ++s) c.c_values.push_back(rows[s][e]);
  } else {
    for (const auto& r : rows) c.c_values.insert(c.c_values.end(), r.begin(), r.end());
  }
  for (const auto& r : rows) c.table += join(r) + "\n";
  c.format = shape == ArrayShape::n4_wxyz         ? "quat-wxyz"
             : shape == ArrayShape::n4_xyzw       ? "quat-xyzw"
             : shape == ArrayShape::n4_axis_angle ? "axis-angle"
             : shape == ArrayShape::n3_rotvec     ? "rotvec"
                                                  : "matrix";
  return c;
}

inline double keep(double v) { return v; }
inline double to_float(double v) { return static_cast<double>(static_cast<float>(v)); }

// The same rotations, bit for bit.
inline void expect_same_rotations(const rotavg::io::ReadResult& a,
                                  const rotavg::io::ReadResult& b) {
  ASSERT_EQ(a.set.size(), b.set.size());
  for (std::size_t i = 0; i < a.set.size(); ++i) {
    ASSERT_EQ(a.set.rotations[i].coeffs(), b.set.rotations[i].coeffs()) << "rotation " << i;
  }
}

}  // namespace iotest
