// io::list_arrays: the arrays of an .npz, a .npy and a MAT-file with their
// shapes and what each would be read as (the GUI's variable chooser lists
// them); none for a text file; an unreadable array is listed with its refusal.
#include <gtest/gtest.h>
#include <matio.h>

#include "io_test_util.hpp"
#include "npy_writer.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace {

using rotavg::io::ArrayVariable;

const std::vector<double> kMatrices{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1};

TEST(ListArrays, AnNpzsEntriesWithWhatTheyReadAs) {
  iotest::TempDir dir;
  const std::string path = dir.write(
      "a.npz", iotest::zip_bytes({{"A.npy", iotest::npy_bytes({2, 3, 3}, kMatrices)},
                                  {"q.npy", iotest::npy_bytes({2, 4}, std::vector<double>(8, 0.5))},
                                  {"v.npy", iotest::npy_bytes({2, 3}, std::vector<double>(6))},
                                  {"m.npy", iotest::npy_bytes({2, 9}, std::vector<double>(18))},
                                  {"w.npy", iotest::npy_bytes({2}, {1.0, 3.0})},
                                  {"big.npy", iotest::npy_bytes({2, 5}, std::vector<double>(10))},
                                  {"notes.txt", "hello"}}));
  const std::optional<std::vector<ArrayVariable>> arrays = rotavg::io::list_arrays(path);
  ASSERT_TRUE(arrays);
  ASSERT_EQ(arrays->size(), 7u);
  const auto& a = *arrays;
  EXPECT_EQ(a[0].name, "A");
  EXPECT_EQ(a[0].shape_text, "2x3x3");
  EXPECT_EQ(a[0].reads_as, "matrices");
  EXPECT_TRUE(a[0].rotations);
  EXPECT_EQ(a[1].reads_as, "quaternions or axis-angle");
  EXPECT_EQ(a[2].reads_as, "rotation vectors or Euler angles");
  EXPECT_EQ(a[3].reads_as, "matrices (row-major)");
  EXPECT_EQ(a[4].reads_as, "vector");
  EXPECT_TRUE(a[4].vector);
  EXPECT_FALSE(a[4].rotations);
  EXPECT_EQ(a[5].reads_as, "");
  EXPECT_FALSE(a[5].rotations || a[5].vector);
  EXPECT_EQ(a[6].name, "notes.txt");
  EXPECT_EQ(a[6].refusal, "not a .npy entry");
}

TEST(ListArrays, ANpyHasOneArrayAndTextNone) {
  iotest::TempDir dir;
  const auto one =
      rotavg::io::list_arrays(dir.write("r.npy", iotest::npy_bytes({2, 3, 3}, kMatrices)));
  ASSERT_TRUE(one);
  ASSERT_EQ(one->size(), 1u);
  EXPECT_EQ(one->front().name, "array");
  EXPECT_TRUE(one->front().rotations);
  EXPECT_FALSE(rotavg::io::list_arrays(dir.write("r.csv", "rx,ry,rz\n0,0,0\n")));
  EXPECT_THROW(rotavg::io::list_arrays(dir.path("missing.npz")), rotavg::io::InputError);
}

TEST(ListArrays, AMatFilesVariablesAndTheirRefusals) {
  iotest::TempDir dir;
  const std::string path = dir.path("v.mat");
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  std::vector<double> data(kMatrices);
  std::size_t dims3[3] = {3, 3, 2};
  matvar_t* v = Mat_VarCreate("R", MAT_C_DOUBLE, MAT_T_DOUBLE, 3, dims3, data.data(), 0);
  Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  char text[] = "ab";
  std::size_t dims2[2] = {1, 2};
  v = Mat_VarCreate("s", MAT_C_CHAR, MAT_T_UINT8, 2, dims2, text, 0);
  Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
  Mat_VarFree(v);
  Mat_Close(mat);
  const auto arrays = rotavg::io::list_arrays(path);
  ASSERT_TRUE(arrays);
  ASSERT_EQ(arrays->size(), 2u);
  EXPECT_EQ((*arrays)[0].name, "R");
  EXPECT_EQ((*arrays)[0].shape_text, "3x3x2");
  EXPECT_EQ((*arrays)[0].reads_as, "matrices");
  EXPECT_EQ((*arrays)[1].name, "s");
  EXPECT_EQ((*arrays)[1].refusal, "text (char)");
}

}  // namespace
