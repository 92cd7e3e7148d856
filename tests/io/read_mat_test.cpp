// MATLAB MAT-files written with matio (v5, compressed or not, and v7.3 on
// HDF5): every shape in double and single read to the same rotations as the
// text reader; the choice of variable, weights and labels; what is refused.
#include <matio.h>

#include "array_cases.hpp"

namespace {

using iotest::ArrayShape;
using rotavg::io::ReadOptions;
using rotavg::io::ReadResult;

struct Variable {
  std::string name;
  std::vector<std::size_t> shape;
  std::vector<double> c_values;  // C order; written in MATLAB's (column-major) order
  bool single = false;
};

// Column-major (first index fastest) copy of C-ordered values.
std::vector<double> column_major(const std::vector<std::size_t>& shape,
                                 const std::vector<double>& c) {
  std::vector<double> f(c.size());
  std::vector<std::size_t> cs(shape.size(), 1), fs(shape.size(), 1);
  for (std::size_t d = shape.size() - 1; d-- > 0;) cs[d] = cs[d + 1] * shape[d + 1];
  for (std::size_t d = 1; d < shape.size(); ++d) fs[d] = fs[d - 1] * shape[d - 1];
  for (std::size_t i = 0; i < c.size(); ++i) {
    std::size_t at = 0;
    for (std::size_t d = 0; d < shape.size(); ++d) at += (i / cs[d] % shape[d]) * fs[d];
    f[at] = c[i];
  }
  return f;
}

void write_variable(mat_t* mat, const Variable& v, matio_compression compression) {
  std::vector<std::size_t> dims = v.shape;
  if (dims.size() == 1) dims.push_back(1);
  const std::vector<double> d = column_major(v.shape, v.c_values);
  std::vector<float> f(d.begin(), d.end());
  matvar_t* var = v.single ? Mat_VarCreate(v.name.c_str(), MAT_C_SINGLE, MAT_T_SINGLE,
                                           static_cast<int>(dims.size()), dims.data(), f.data(), 0)
                           : Mat_VarCreate(v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE,
                                           static_cast<int>(dims.size()), dims.data(),
                                           const_cast<double*>(d.data()), 0);
  ASSERT_NE(var, nullptr);
  ASSERT_EQ(Mat_VarWrite(mat, var, compression), 0);
  Mat_VarFree(var);
}

std::string write_mat(const iotest::TempDir& dir, const std::string& name, mat_ft version,
                      const std::vector<Variable>& vars,
                      matio_compression compression = MAT_COMPRESSION_NONE) {
  const std::string path = dir.path(name);
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
  EXPECT_NE(mat, nullptr) << "matio cannot write " << path;
  if (mat == nullptr) return path;
  for (const Variable& v : vars) write_variable(mat, v, compression);
  Mat_Close(mat);
  return path;
}

ReadOptions with_format(const std::string& format) {
  ReadOptions o;
  o.format = format;
  return o;
}

// The message of the InputError that reading `path` throws (naming `path`).
std::string message_of(const std::string& path, const ReadOptions& o = {}) {
  try {
    rotavg::io::read_rotations(path, o);
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(e.file, path);
    return e.message;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

struct Version {
  mat_ft ft;
  matio_compression compression;
  const char* container;
};
const Version kVersions[] = {{MAT_FT_MAT5, MAT_COMPRESSION_NONE, "mat v5"},
                             {MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, "mat v5"},
                             {MAT_FT_MAT73, MAT_COMPRESSION_NONE, "mat v7.3"}};

TEST(ReadMat, EveryShapeInDoubleAndSingleMatchesTheTextReader) {
  iotest::TempDir dir;
  const std::vector<iotest::Quat> qs = iotest::random_rotations(23, 3);
  for (const Version& v : kVersions) {
    for (ArrayShape shape : iotest::all_shapes()) {
      for (bool single : {false, true}) {
        SCOPED_TRACE(std::string(v.container) + " " + iotest::shape_name(shape) +
                     (single ? " single" : " double") +
                     (v.compression == MAT_COMPRESSION_ZLIB ? " compressed" : ""));
        const iotest::ArrayCase c = single ? iotest::array_case(shape, qs, iotest::to_float)
                                           : iotest::array_case(shape, qs, iotest::keep);
        const std::string path =
            write_mat(dir, "r.mat", v.ft, {{"R", c.shape, c.c_values, single}}, v.compression);
        const bool quat = c.shape.size() == 2 && c.shape[1] == 4;
        const ReadResult r =
            rotavg::io::read_rotations(path, with_format(quat ? c.format : "auto"));
        iotest::expect_same_rotations(r, iotest::parse(c.table, c.format));
        EXPECT_EQ(r.format, std::string(v.container) + " " + c.format + " (variable R)");
      }
    }
  }
}

TEST(ReadMat, ThreeByThreeByThreeIsMatlabsStacking) {
  iotest::TempDir dir;
  const std::vector<iotest::Quat> qs = iotest::random_rotations(3, 6);
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::_33n, qs, iotest::keep);
  const std::string path = write_mat(dir, "r.mat", MAT_FT_MAT5, {{"R", c.shape, c.c_values}});
  const ReadResult r = rotavg::io::read_rotations(path);
  iotest::expect_same_rotations(r, iotest::parse(c.table, "matrix"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("3x3x3: read as 3x3xN (MATLAB's stacking"), std::string::npos);
}

TEST(ReadMat, TheOnlyRotationVariableWithWeightsAndTimes) {
  iotest::TempDir dir;
  const std::vector<iotest::Quat> qs = iotest::random_rotations(10, 7);
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::_33n, qs, iotest::keep);
  std::vector<double> w, t;
  for (int i = 0; i < 10; ++i) {
    w.push_back(0.5 * i + 1);
    t.push_back(i / 500.0);
  }
  for (const Version& v : kVersions) {
    SCOPED_TRACE(v.container);
    const std::string path = write_mat(dir, "r.mat", v.ft,
                                       {{"name_note", {1, 2}, {1, 2}},
                                        {"w", {10, 1}, w},
                                        {"R", c.shape, c.c_values},
                                        {"time", {1, 10}, t}},
                                       v.compression);
    ReadOptions o;
    o.weights_column = "w";
    const ReadResult r = rotavg::io::read_rotations(path, o);
    iotest::expect_same_rotations(r, iotest::parse(c.table, "matrix"));
    EXPECT_EQ(r.set.weights, w);
    EXPECT_EQ(r.weights_column, "w");
    ASSERT_EQ(r.set.labels.size(), 10u);
    EXPECT_EQ(r.set.labels[5], "0.01");
    EXPECT_FALSE(rotavg::io::read_rotations(path).set.weighted());  // no `weight(s)`: unweighted
  }
}

TEST(ReadMat, SeveralCandidatesNeedTheVariableOption) {
  iotest::TempDir dir;
  const std::vector<iotest::Quat> qs = iotest::random_rotations(5, 8);
  const iotest::ArrayCase m = iotest::array_case(ArrayShape::n33, qs, iotest::keep);
  const iotest::ArrayCase q = iotest::array_case(ArrayShape::n4_wxyz, qs, iotest::keep);
  for (const Version& v : kVersions) {
    SCOPED_TRACE(v.container);
    const std::string path =
        write_mat(dir, "two.mat", v.ft, {{"Rm", m.shape, m.c_values}, {"q", q.shape, q.c_values}});
    EXPECT_EQ(message_of(path),
              "several variables could hold the rotations: 'Rm' (5x3x3: matrices), 'q' (5x4: "
              "quaternions or axis-angle); choose one with --variable NAME");
    ReadOptions o;
    o.variable = "q";
    o.format = "quat-wxyz";
    iotest::expect_same_rotations(rotavg::io::read_rotations(path, o),
                                  iotest::parse(q.table, "quat-wxyz"));
    o.variable = "x";
    EXPECT_EQ(message_of(path, o),

              "--variable x: no such variable (variables: 'Rm' (5x3x3), 'q' (5x4))");
  }
}

TEST(ReadMat, ComplexIntegerCellAndTextAreRefused) {
  iotest::TempDir dir;
  const std::string path = dir.path("odd.mat");
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  std::size_t dims[2] = {2, 4};
  double re[8] = {1, 1, 0, 0, 0, 0, 0, 0}, im[8] = {};
  mat_complex_split_t z{re, im};
  matvar_t* v = Mat_VarCreate("zq", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX);
  Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  std::int32_t ints[8] = {1, 1, 0, 0, 0, 0, 0, 0};
  v = Mat_VarCreate("iq", MAT_C_INT32, MAT_T_INT32, 2, dims, ints, 0);
  Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  char text[8] = {'a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'};
  v = Mat_VarCreate("tq", MAT_C_CHAR, MAT_T_UINT8, 2, dims, text, 0);
  Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  std::size_t cell_dims[2] = {1, 1};
  matvar_t* cell = Mat_VarCreate("cq", MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0);
  Mat_VarSetCell(cell, 0, Mat_VarCreate(nullptr, MAT_C_INT32, MAT_T_INT32, 2, dims, ints, 0));
  Mat_VarWrite(mat, cell, MAT_COMPRESSION_NONE);
  Mat_VarFree(cell);
  Mat_Close(mat);
  EXPECT_EQ(message_of(path),

            "no variable holds rotations (3x3xN, Nx3x3, Nx4, Nx3 or Nx9 real double or single); "
            "variables: 'zq' (complex), 'iq' (integer), 'tq' (text (char)), 'cq' (a cell array)");
  ReadOptions o;
  o.variable = "iq";
  EXPECT_EQ(message_of(path, o),

            "--variable iq: variable 'iq' is integer; rotavg reads real double or single "
            "arrays");
}

TEST(ReadMat, BadValuesNameTheVariableAndElement) {
  iotest::TempDir dir;
  std::vector<double> m{1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m[9 + 4] = 2;  // rotation 1 of 2x3x3, R(1, 1)
  for (const Version& v : kVersions) {
    SCOPED_TRACE(v.container);
    const std::string path = write_mat(dir, "bad.mat", v.ft, {{"R", {2, 3, 3}, m}});
    const std::string message = message_of(path);
    EXPECT_EQ(
        message.rfind("variable 'R' rotation 1 (element [1, :, :]): matrix is not orthonormal", 0),
        0u)
        << message;
  }
}

TEST(ReadMat, ATruncatedOrFakeMatFileIsAnInputError) {
  iotest::TempDir dir;
  std::string header(128, ' ');
  header.replace(0, 19, "MATLAB 5.0 MAT-file");
  header[124] = 0;
  header[125] = 1;
  header[126] = 'I';
  header[127] = 'M';
  const std::string path = dir.write("fake.mat", header + "garbage");
  std::string from_file;
  try {
    rotavg::io::read_rotations(path);
    FAIL() << "no error";
  } catch (const rotavg::io::InputError& e) {
    from_file = e.message;
  }
  // From memory (through a temporary copy for libmatio): the same message.
  const std::string mem = header + "garbage";
  try {
    rotavg::io::parse_rotations(mem, "m.mat");
    FAIL() << "no error";
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(e.message, from_file);
    EXPECT_EQ(e.file, "m.mat");
  }
}

}  // namespace
