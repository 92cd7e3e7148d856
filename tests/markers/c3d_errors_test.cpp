// Bad C3D files: each an InputError naming the file and the byte offset or
// the parameter, through io::read_rotations as every caller reads them.
#include <gtest/gtest.h>

#include "c3d_fixture.hpp"
#include "marker_test_util.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/io/write_markers.hpp"

namespace {

using namespace markertest;

std::string good() { return rotavg::io::c3d_bytes(turning_cluster(20, Vec3(0, 0, 1))); }

void expect_error(const std::string& bytes, const std::string& part) {
  const std::string e = read_error("bad.c3d", bytes);
  EXPECT_NE(e.find(part), std::string::npos) << e;
}

TEST(C3dErrors, Truncated) {
  const std::string b = good();
  expect_error(b.substr(0, 300), "byte offset 300: a C3D file needs a 512-byte header");
  expect_error(b.substr(0, 600), "byte offset");
  expect_error(b.substr(0, 1024 + 10), "the file ends in frame 1 of 20");
}

// A header frame count larger than the data (Optotrak writes such files):
// the frames present are read, with a warning (issue 25).
TEST(C3dErrors, FramesMissingAtTheEndAreAWarning) {
  const std::string b = good();
  // Cut after three whole frames: read, with a warning.
  const rotavg::MarkerTrajectories m =
      rotavg::io::parse_c3d(b.substr(0, 1024 + 16 * 4 * 3), "t.c3d");
  EXPECT_EQ(m.frames, 3u);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find(
                "t.c3d: byte offset 1216: the header says 20 frames, the file holds 3; the frames"),
            std::string::npos)
      << m.warnings[0];
  // Cut in the middle of a frame: truncated, refused.
  expect_error(b.substr(0, 1024 + 16 * 4 * 3 + 5),
               "byte offset 1216: the file ends in frame 4 of 20");
  c3dfix::File f;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::i16(1, "FRAMES", {-2}),
               c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1)};
  expect_error(f.bytes(), "the file ends in frame 1 of 65534");  // no frame at all: refused
  const std::vector<float> frame = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  f.data = c3dfix::float_points({frame, frame});
  const rotavg::MarkerTrajectories u = rotavg::io::parse_c3d(f.bytes(), "u.c3d");
  EXPECT_EQ(u.frames, 2u);
  ASSERT_EQ(u.warnings.size(), 1u);
  EXPECT_NE(u.warnings[0].find("the header says 65534 frames"), std::string::npos) << u.warnings[0];
}

TEST(C3dErrors, PointersPastTheEnd) {
  std::string b = good();
  b[0] = 100;  // the parameter section past the end
  expect_error(b, "byte offset 50688: the parameter section starts past the end");
  b = good();
  b[16] = 90;  // data start block (header word 9) past the end: the header disagrees too
  expect_error(b, "parameter POINT:DATA_START: block 3, the header says 90");
  c3dfix::File f;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1)};
  f.data_block = 40;
  expect_error(f.bytes(), "the point data start past the end of the file");
  // A next-pointer that points backwards, and a record past the section.
  std::string p = f.bytes();
  p[512 + 4 + 2 + 5] = static_cast<char>(0xF0);
  p[512 + 4 + 2 + 5 + 1] = static_cast<char>(0xFF);
  expect_error(p, "the next-pointer of POINT points backwards");
  c3dfix::Record huge = c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1);
  huge.dims = {200, 200};
  f.records = {c3dfix::group(1, "POINT"), huge};
  f.data_block = 0;
  expect_error(f.bytes(), "the values of parameter LABELS run past the end of the file");
}

TEST(C3dErrors, InconsistentCounts) {
  c3dfix::File f;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::i16(1, "USED", {4}),
               c3dfix::chars(1, "LABELS", {"a", "b", "c", "d"}, 1)};
  expect_error(f.bytes(), "parameter POINT:USED: 4 points, the header says 3");
}

TEST(C3dErrors, UnknownProcessor) {
  std::string b = good();
  b[512 + 3] = 87;
  expect_error(b, "byte offset 515: unknown processor type 87 (84 Intel, 85 DEC, 86 MIPS)");
}

TEST(C3dErrors, MissingLabels) {
  c3dfix::File f;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::i16(1, "USED", {3})};
  expect_error(f.bytes(), "parameter POINT:LABELS: 0 labels for 3 points");
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b"}, 1)};
  expect_error(f.bytes(), "parameter POINT:LABELS: 2 labels for 3 points");
}

TEST(C3dErrors, TooFewMarkersAndBadParameters) {
  c3dfix::File f;
  f.points = 2;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b"}, 1)};
  f.data = std::string(2 * 2 * 16, '\0');
  expect_error(f.bytes(), "a rigid fit needs at least 3 markers, the cluster has 2");
  f.points = 3;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1),
               c3dfix::chars(1, "UNITS", {"yd"}, 2)};
  expect_error(f.bytes(), "parameter POINT:UNITS: unknown unit 'yd'");
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1),
               c3dfix::f32(1, "SCALE", 0.0f)};
  expect_error(f.bytes(), "parameter POINT:SCALE: the scale must be a non-zero number");
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1),
               c3dfix::f32(1, "RATE", -5.0f)};
  expect_error(f.bytes(), "parameter POINT:RATE: the rate must be positive");
  c3dfix::Record odd = c3dfix::i16(1, "USED", {3});
  odd.type = 3;
  f.records = {c3dfix::group(1, "POINT"), odd};
  expect_error(f.bytes(), "parameter USED has unknown data type 3");
}

TEST(C3dErrors, NoFrameSeesTheWholeCluster) {
  MarkerTrajectories m = turning_cluster(5, Vec3(0, 0, 1));
  for (std::size_t f = 0; f < 5; ++f) m.visible[f * 4 + f % 4] = 0;
  expect_error(rotavg::io::c3d_bytes(m), "no frame sees every marker of the cluster");
}

}  // namespace
