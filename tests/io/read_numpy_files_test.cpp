// Files written by NumPy itself (numpy_files/make-numpy-files.py): np.save in
// several dtypes, byte and memory orders, np.savez and np.savez_compressed
// (whose local headers carry ZIP64 fields), read to the same rotations as the
// text reader reads from the same numbers printed by NumPy.
#include "io_test_util.hpp"

namespace {

using rotavg::io::ReadOptions;
using rotavg::io::ReadResult;

std::string fixture(const std::string& name) {
  return std::string(ROTAVG_NUMPY_FILES) + "/" + name;
}

ReadResult read(const std::string& name, const std::string& format = "auto") {
  ReadOptions o;
  o.format = format;
  return rotavg::io::read_rotations(fixture(name), o);
}

void expect_same(const ReadResult& a, const ReadResult& b) {
  ASSERT_EQ(a.set.size(), 5u);
  ASSERT_EQ(a.set.size(), b.set.size());
  for (std::size_t i = 0; i < a.set.size(); ++i) {
    EXPECT_EQ(a.set.rotations[i].coeffs(), b.set.rotations[i].coeffs()) << "rotation " << i;
  }
}

TEST(NumpyFiles, NpyInEveryLayoutNumPyWrites) {
  const ReadResult matrices = read("matrices.csv", "matrix");
  expect_same(read("n33_f8.npy"), matrices);
  expect_same(read("33n_f8_fortran.npy"), matrices);
  expect_same(read("n33_f8_big.npy"), matrices);
  expect_same(read("n33_f4.npy"), read("matrices_f4.csv", "matrix"));
  expect_same(read("n4_f8.npy", "quat-wxyz"), read("quaternions.csv", "quat-wxyz"));
  expect_same(read("n3_f8_fortran.npy"), read("rotvecs.csv", "rotvec"));
  EXPECT_EQ(read("n33_f8.npy").format, "npy matrix");
}

TEST(NumpyFiles, SavezAndSavezCompressed) {
  const ReadResult stored = read("stored.npz");
  expect_same(stored, read("matrices.csv", "matrix"));
  EXPECT_EQ(stored.set.weights, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(stored.weights_column, "weights");
  const ReadResult deflated = read("deflated.npz", "quat-wxyz");
  expect_same(deflated, read("quaternions.csv", "quat-wxyz"));
  EXPECT_EQ(deflated.format, "npz quat-wxyz (entry q)");
  EXPECT_EQ(deflated.set.labels,
            (std::vector<std::string>{"0", "0.002", "0.004", "0.006", "0.008"}));
}

}  // namespace
