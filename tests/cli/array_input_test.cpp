// NumPy and MAT-files on the command line: `rotavg average` reads them by
// their first bytes, takes --variable and --format, and rejects bad ones with
// exit code 2, a message naming the file and where, and nothing on stdout.
#include <gtest/gtest.h>
#include <matio.h>

#include <regex>

#include "npy_writer.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

const std::vector<double> kTwoMatrices{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1};

void expect_rejected(const RunResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
  EXPECT_NE(r.err.find(message), std::string::npos) << "want '" << message << "' in " << r.err;
}

TEST(CliArrays, AveragesANpyWhateverItsName) {
  TempDir dir;
  const std::string path = dir.write("two.dat", iotest::npy_bytes({2, 3, 3}, kTwoMatrices));
  const RunResult r = run_rotavg({"average", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(path + ": 2 rotations, format npy matrix"), std::string::npos) << r.out;
}

TEST(CliArrays, AnNpzSaysWhichEntryWeighs) {
  TempDir dir;
  const std::string path =
      dir.write("w.npz", iotest::zip_bytes({{"R.npy", iotest::npy_bytes({2, 3, 3}, kTwoMatrices)},
                                            {"weights.npy", iotest::npy_bytes({2}, {1.0, 3.0})}},
                                           true));
  const RunResult r = run_rotavg({"average", path});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": 2 rotations, format npz matrix (entry R), weighted by entry 'weights'"),
            std::string::npos)
      << r.out;
}

TEST(CliArrays, StandardInputRedirectedFromAnArrayFile) {
  TempDir dir;
  const std::string path = dir.write("two.npy", iotest::npy_bytes({2, 3, 3}, kTwoMatrices));
  const RunResult r = run_rotavg({"average", "-"}, path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("-: 2 rotations, format npy matrix"), std::string::npos) << r.out;
}

TEST(CliArrays, QuaternionsWantTheirOrder) {
  TempDir dir;
  const std::string path = dir.write("q.npy", iotest::npy_bytes({2, 4}, {1, 0, 0, 0, 0, 0, 0, 1}));
  expect_rejected(run_rotavg({"average", path}),
                  path + ": array 2x4: quat-wxyz, quat-xyzw or axis-angle? Give --format");
  const RunResult r = run_rotavg({"average", path, "--format", "quat-xyzw"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("format npy quat-xyzw"), std::string::npos) << r.out;
}

TEST(CliArrays, BadValuesAndHeadersExit2) {
  TempDir dir;
  std::vector<double> m = kTwoMatrices;
  m[9] = 0.5;
  const std::string bad = dir.write("bad.npy", iotest::npy_bytes({2, 3, 3}, m));
  expect_rejected(run_rotavg({"average", bad}),
                  bad +
                      ": array rotation 1 (element [1, :, :], byte offset 200): matrix is not "
                      "orthonormal");
  const std::string cut =
      dir.write("cut.npy", iotest::npy_bytes({2, 3, 3}, kTwoMatrices).substr(0, 200));
  expect_rejected(run_rotavg({"average", cut}),
                  cut +
                      ": truncated: array 2x3x3 needs 144 bytes of data from byte offset 128, "
                      "the file has 72");
  const std::string int_file = dir.write(
      "i.npy",
      iotest::npy_header("{'descr': '<i8', 'fortran_order': False, 'shape': (1, 9), }", 1) +
          std::string(72, '\0'));
  expect_rejected(run_rotavg({"average", int_file}),
                  int_file + ": byte offset 20: dtype '<i8': rotavg reads float64 or float32");
  expect_rejected(run_rotavg({"average", bad, "--weights", "w"}),
                  bad + ": --weights w: a .npy file holds one array");
}

TEST(CliArrays, MatFileVariables) {
  TempDir dir;
  const std::string path = (dir.path() / "r.mat").string();
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT73);
  ASSERT_NE(mat, nullptr);
  // 3x3x2 in MATLAB's order: the identity and a quarter turn about z.
  std::vector<double> data{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, -1, 0, 0, 0, 0, 1};
  for (const char* name : {"A", "B"}) {
    std::size_t dims[3] = {3, 3, 2};
    matvar_t* v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 3, dims, data.data(), 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
  }
  Mat_Close(mat);
  expect_rejected(
      run_rotavg({"average", path}),
      path +
          ": several variables could hold the rotations: 'A' (3x3x2: matrices), 'B' (3x3x2: "
          "matrices); "
          "choose one with --variable NAME");
  const RunResult r = run_rotavg({"average", path, "--variable", "B"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 rotations, format mat v7.3 matrix (variable B)"), std::string::npos)
      << r.out;
  expect_rejected(run_rotavg({"average", path, "--variable", "C"}),
                  path + ": --variable C: no such variable (variables: 'A' (3x3x2), 'B' (3x3x2))");
}

}  // namespace
}  // namespace rotavg::cli_test
