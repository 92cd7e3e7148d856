// NumPy .npy and .npz: every dtype, byte order, memory order, version and
// shape read to the same rotations as the text reader reads from the same
// numbers; the shape rules; entries, weights and labels of an .npz.
#include <atomic>
#include <chrono>

#include "array_cases.hpp"
#include "npy_writer.hpp"

namespace {

using iotest::ArrayShape;
using iotest::NpyStyle;
using rotavg::io::ReadOptions;
using rotavg::io::ReadResult;

ReadResult parse_npy(const std::string& bytes, const ReadOptions& o = {}) {
  return rotavg::io::parse_rotations(bytes, "a.npy", o);
}

ReadOptions with_format(const std::string& format, bool degrees = false) {
  ReadOptions o;
  o.format = format;
  o.degrees = degrees;
  return o;
}

TEST(ReadNpy, EveryDtypeByteOrderMemoryOrderVersionAndShapeMatchesTheTextReader) {
  const std::vector<iotest::Quat> qs = iotest::random_rotations(37, 11);
  for (ArrayShape shape : iotest::all_shapes()) {
    for (bool f32 : {false, true}) {
      const iotest::ArrayCase c = f32 ? iotest::array_case(shape, qs, iotest::to_float)
                                      : iotest::array_case(shape, qs, iotest::keep);
      const ReadResult text = iotest::parse(c.table, c.format);
      for (char order : {'<', '>', '='}) {
        for (bool fortran : {false, true}) {
          for (int version : {1, 2, 3}) {
            SCOPED_TRACE(std::string(iotest::shape_name(shape)) + (f32 ? " f4 " : " f8 ") + order +
                         (fortran ? " F v" : " C v") + std::to_string(version));
            NpyStyle s;
            s.f32 = f32;
            s.byte_order = order;
            s.fortran = fortran;
            s.version = version;
            const ReadResult r = parse_npy(
                iotest::npy_bytes(c.shape, c.c_values, s),
                with_format(shape == ArrayShape::n4_wxyz || shape == ArrayShape::n4_xyzw ||
                                    shape == ArrayShape::n4_axis_angle
                                ? c.format
                                : "auto"));
            iotest::expect_same_rotations(r, text);
            EXPECT_EQ(r.format, "npy " + c.format);
            EXPECT_EQ(r.warnings.size(), text.warnings.size());
          }
        }
      }
    }
  }
}

TEST(ReadNpy, DegreesApplyToRotationVectorsAndAxisAngle) {
  const std::vector<iotest::Quat> qs = iotest::random_rotations(9, 2);
  for (ArrayShape shape : {ArrayShape::n3_rotvec, ArrayShape::n4_axis_angle}) {
    const iotest::ArrayCase c = iotest::array_case(shape, qs, iotest::keep, 180.0 / M_PI);
    const ReadResult r =
        parse_npy(iotest::npy_bytes(c.shape, c.c_values), with_format(c.format, true));
    ReadOptions o = with_format(c.format, true);
    iotest::expect_same_rotations(r, iotest::parse(c.table, o));
    for (std::size_t i = 0; i < qs.size(); ++i) {
      EXPECT_LT(iotest::angle_between(r.set.rotations[i], qs[i]), 1e-12);
    }
  }
}

TEST(ReadNpy, QuaternionsNeedAnExplicitOrder) {
  const iotest::ArrayCase c =
      iotest::array_case(ArrayShape::n4_wxyz, iotest::random_rotations(5, 1), iotest::keep);
  try {
    parse_npy(iotest::npy_bytes(c.shape, c.c_values));
    FAIL() << "no FormatNeeded";
  } catch (const rotavg::io::FormatNeeded& e) {
    EXPECT_NE(e.message.find("quat-wxyz, quat-xyzw or axis-angle? Give --format"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message.find("5x4"), std::string::npos) << e.what();
  }
}

TEST(ReadNpy, AmbiguousAndSmallShapesAreReadByTheRulesAndSaySo) {
  const std::vector<iotest::Quat> qs = iotest::random_rotations(3, 4);
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::n33, qs, iotest::keep);
  const ReadResult r = parse_npy(iotest::npy_bytes(c.shape, c.c_values));  // 3x3x3
  iotest::expect_same_rotations(r, iotest::parse(c.table, "matrix"));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("3x3x3: read as Nx3x3"), std::string::npos) << r.warnings[0];

  const iotest::ArrayCase v = iotest::array_case(ArrayShape::n3_rotvec, qs, iotest::keep);
  const ReadResult rv = parse_npy(iotest::npy_bytes(v.shape, v.c_values));  // 3x3
  iotest::expect_same_rotations(rv, iotest::parse(v.table, "rotvec"));
  ASSERT_EQ(rv.warnings.size(), 1u);
  EXPECT_NE(rv.warnings[0].find("read as 3 rotation vectors"), std::string::npos);
}

TEST(ReadNpy, EulerAnglesWithTheirSequence) {
  const std::string bytes = iotest::npy_bytes({2, 3}, {10, 20, 30, 0, 0, 90});
  const ReadResult r = parse_npy(bytes, with_format("euler-ZYX", true));
  iotest::expect_same_rotations(
      r, iotest::parse("10,20,30\n0,0,90\n", with_format("euler-ZYX", true)));
}

TEST(ReadNpy, DetectedByMagicWhateverTheNameAndReadFromAFileInBlocks) {
  const std::vector<iotest::Quat> qs = iotest::random_rotations(20000, 5);
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::_33n, qs, iotest::keep);
  iotest::TempDir dir;
  NpyStyle s;
  s.byte_order = '>';
  const std::string bytes = iotest::npy_bytes(c.shape, c.c_values, s);
  const std::string path = dir.write("rotations.csv", bytes);
  std::vector<double> progress;
  rotavg::io::ReadControl control;
  control.progress = [&](double f) { progress.push_back(f); };
  const ReadResult r = rotavg::io::read_rotations(path, {}, control);
  iotest::expect_same_rotations(r, parse_npy(bytes));
  EXPECT_EQ(r.path, path);
  EXPECT_EQ(r.format, "npy matrix");
  ASSERT_GE(progress.size(), 2u);
  EXPECT_EQ(progress.back(), 1.0);
}

TEST(ReadNpy, ACancelledReadThrowsReadCancelled) {
  const iotest::ArrayCase c =
      iotest::array_case(ArrayShape::n33, iotest::random_rotations(10, 5), iotest::keep);
  iotest::TempDir dir;
  const std::string path = dir.write("r.npy", iotest::npy_bytes(c.shape, c.c_values));
  std::atomic<bool> cancel{true};
  rotavg::io::ReadControl control;
  control.cancel = &cancel;
  EXPECT_THROW(rotavg::io::read_rotations(path, {}, control), rotavg::io::ReadCancelled);
}

TEST(ReadNpy, AMillionMatricesLoadFast) {
  const std::size_t n = 1000000;
  std::vector<double> values(n * 9);
  for (std::size_t s = 0; s < n; ++s) {
    const double a = 1e-6 * static_cast<double>(s), co = std::cos(a), si = std::sin(a);
    const double m[9] = {co, -si, 0, si, co, 0, 0, 0, 1};
    std::copy(m, m + 9, values.begin() + static_cast<std::ptrdiff_t>(9 * s));
  }
  iotest::TempDir dir;
  const std::string path = dir.write("big.npy", iotest::npy_bytes({n, 3, 3}, values));
  const auto t0 = std::chrono::steady_clock::now();
  const ReadResult r = rotavg::io::read_rotations(path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.set.size(), n);
  std::printf("10^6 matrices (72 MB .npy) read in %.3f s\n", seconds);
  EXPECT_LT(seconds, 5.0);  // about 0.1 s here; the bound only catches a pathology
}

// --- .npz ---

std::string quat_entry(const std::vector<iotest::Quat>& qs) {
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::n4_wxyz, qs, iotest::keep);
  return iotest::npy_bytes(c.shape, c.c_values);
}

// The message of the InputError that reading `zip` as "a.npz" throws.
std::string npz_error(const std::string& zip, const ReadOptions& o) {
  try {
    rotavg::io::parse_rotations(zip, "a.npz", o);
  } catch (const rotavg::io::InputError& e) {
    return e.message;
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(ReadNpz, StoredAndDeflatedEntriesWithWeightsAndTimes) {
  const std::vector<iotest::Quat> qs = iotest::random_rotations(50, 8);
  const iotest::ArrayCase c = iotest::array_case(ArrayShape::n33, qs, iotest::keep);
  std::vector<double> w(50), t(50);
  for (int i = 0; i < 50; ++i) {
    w[static_cast<std::size_t>(i)] = 1.0 + i;
    t[static_cast<std::size_t>(i)] = 0.002 * i;
  }
  for (bool deflate : {false, true}) {
    SCOPED_TRACE(deflate ? "deflated" : "stored");
    const std::string zip = iotest::zip_bytes({{"R.npy", iotest::npy_bytes(c.shape, c.c_values)},
                                               {"weights.npy", iotest::npy_bytes({50}, w)},
                                               {"time.npy", iotest::npy_bytes({50, 1}, t)}},
                                              deflate);
    const ReadResult r = rotavg::io::parse_rotations(zip, "a.npz");
    iotest::expect_same_rotations(r, iotest::parse(c.table, "matrix"));
    EXPECT_EQ(r.format, "npz matrix (entry R)");
    EXPECT_EQ(r.set.weights, w);
    EXPECT_EQ(r.weights_column, "weights");
    ASSERT_EQ(r.set.labels.size(), 50u);
    EXPECT_EQ(r.set.labels[1], "0.002");
    ReadOptions none;
    none.weights_column = "none";
    EXPECT_FALSE(rotavg::io::parse_rotations(zip, "a.npz", none).set.weighted());
  }
}

TEST(ReadNpz, ATimeEntryOfAnotherLengthIsNotTakenForLabels) {
  const std::string zip =
      iotest::zip_bytes({{"q.npy", quat_entry(iotest::random_rotations(4, 3))},
                         {"time.npy", iotest::npy_bytes({3}, {0.0, 1.0, 2.0})}});
  const ReadResult r = rotavg::io::parse_rotations(zip, "a.npz", with_format("quat-wxyz"));
  EXPECT_TRUE(r.set.labels.empty());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "a.npz: entry 'time' (3) is not one value per rotation: not used as labels");
  ReadOptions asked = with_format("quat-wxyz");
  asked.label_column = "time";
  EXPECT_EQ(npz_error(zip, asked),
            "labels entry 'time' has shape 3: it needs one value per rotation (4)");
}

TEST(ReadNpz, TheVariableOptionChoosesAmongSeveral) {
  const std::vector<iotest::Quat> a = iotest::random_rotations(4, 1),
                                  b = iotest::random_rotations(6, 2);
  const std::string zip = iotest::zip_bytes({{"a.npy", quat_entry(a)}, {"b.npy", quat_entry(b)}});
  ReadOptions o = with_format("quat-wxyz");
  EXPECT_EQ(npz_error(zip, o),
            "several entries could hold the rotations: 'a' (4x4: quaternions or axis-angle), 'b' "
            "(6x4: quaternions or axis-angle); choose one with --variable NAME");
  o.variable = "b";
  EXPECT_EQ(rotavg::io::parse_rotations(zip, "a.npz", o).set.size(), 6u);
  o.variable = "b.npy";
  EXPECT_EQ(rotavg::io::parse_rotations(zip, "a.npz", o).set.size(), 6u);
  o.variable = "c";
  EXPECT_EQ(npz_error(zip, o), "--variable c: no such entry (entries: 'a' (4x4), 'b' (6x4))");
}

}  // namespace
