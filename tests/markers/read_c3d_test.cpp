// The C3D reader: round trips through the writer in every processor format
// and storage, frame counts over 65535, and hand-made layouts.
#include <gtest/gtest.h>

#include "c3d_fixture.hpp"
#include "marker_test_util.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/io/write_markers.hpp"

namespace {

using namespace markertest;
using rotavg::io::C3dWriteOptions;
using rotavg::io::parse_c3d;

struct Storage {
  C3dWriteOptions::Processor processor;
  bool floats;
};

class C3dRoundTrip : public ::testing::TestWithParam<Storage> {};

TEST_P(C3dRoundTrip, PositionsGapsLabelsRate) {
  const MarkerTrajectories m = turning_cluster(50, Vec3(1, 2, 3), 2);
  C3dWriteOptions o;
  o.processor = GetParam().processor;
  o.floats = GetParam().floats;
  const std::string bytes = rotavg::io::c3d_bytes(m, o);
  EXPECT_EQ(rotavg::io::detect_marker_format("x.dat", bytes), rotavg::io::MarkerFormat::c3d);
  const MarkerTrajectories r = parse_c3d(bytes, "t.c3d");
  ASSERT_EQ(r.frames, 50u);
  EXPECT_EQ(r.labels, m.labels);
  EXPECT_EQ(r.rate_hz, 100.0);
  EXPECT_EQ(r.units, "mm");
  EXPECT_DOUBLE_EQ(r.time[10], 0.1);
  const double tolerance = o.floats ? 1e-4 : o.scale_mm / 2 + 1e-9;
  for (std::size_t f = 0; f < 50; ++f) {
    for (std::size_t k = 0; k < 4; ++k) {
      ASSERT_EQ(r.seen(f, k), m.seen(f, k)) << f << " " << k;
      if (m.seen(f, k)) {
        EXPECT_LT((r.at(f, k) - m.at(f, k)).cwiseAbs().maxCoeff(), tolerance);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllFormats, C3dRoundTrip,
                         ::testing::Values(Storage{C3dWriteOptions::Processor::intel, true},
                                           Storage{C3dWriteOptions::Processor::intel, false},
                                           Storage{C3dWriteOptions::Processor::dec, true},
                                           Storage{C3dWriteOptions::Processor::dec, false},
                                           Storage{C3dWriteOptions::Processor::mips, true},
                                           Storage{C3dWriteOptions::Processor::mips, false}));

TEST(C3dDecFloat, KnownBitPatterns) {
  // DEC F 1.0 is 0x4080 0x0000 (exponent 129, mantissa .1); -0.75 is 0xC040 0x0000.
  const unsigned char one[4] = {0x80, 0x40, 0x00, 0x00};
  const unsigned char minus[4] = {0x40, 0xC0, 0x00, 0x00};
  std::string bytes = rotavg::io::c3d_bytes(turning_cluster(1, Vec3(0, 0, 1)),
                                            {C3dWriteOptions::Processor::dec, true});
  // The header's rate (words 11-12) of the written file is DEC 100.0 = 0x43C8 0x0000.
  EXPECT_EQ(static_cast<unsigned char>(bytes[20]), 0xC8);
  EXPECT_EQ(static_cast<unsigned char>(bytes[21]), 0x43);
  c3dfix::File f;
  f.processor = 85;
  f.points = 3;
  f.last_frame = 1;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1)};
  // Frame data in DEC: 1.0, -0.75, 0 for each point; residual 0.
  std::string frame;
  for (int k = 0; k < 3; ++k) {
    frame += std::string(reinterpret_cast<const char*>(one), 4);
    frame += std::string(reinterpret_cast<const char*>(minus), 4);
    frame += std::string(8, '\0');
  }
  f.data = frame;
  std::string b = f.bytes();
  // The header scale and rate were written in IEEE by the fixture: patch them to DEC.
  b.replace(12, 4, std::string("\x80\xC0\x00\x00", 4));  // -1.0
  b.replace(20, 4, std::string("\xC8\x43\x00\x00", 4));  // 100.0
  const MarkerTrajectories r = parse_c3d(b, "dec.c3d");
  ASSERT_EQ(r.frames, 1u);
  EXPECT_EQ(r.rate_hz, 100.0);
  EXPECT_EQ(r.at(0, 2), Vec3(1.0, -0.75, 0.0));
}

TEST(C3dFrames, OverSixtyFiveThousandInEachWayWritersStoreIt) {
  MarkerTrajectories m = turning_cluster(70001, Vec3(0, 1, 0));
  m.labels.resize(3);  // 3 markers: keep the file small
  std::vector<Vec3> pos;
  std::vector<std::uint8_t> vis;
  for (std::size_t f = 0; f < m.frames; ++f) {
    for (std::size_t k = 0; k < 3; ++k) {
      pos.push_back(m.positions[f * 4 + k]);
      vis.push_back(1);
    }
  }
  m.positions = pos;
  m.visible = vis;
  for (auto how :
       {C3dWriteOptions::LongFrames::trial_fields, C3dWriteOptions::LongFrames::long_frames,
        C3dWriteOptions::LongFrames::point_frames_float}) {
    C3dWriteOptions o;
    o.long_frames = how;
    o.floats = false;
    const MarkerTrajectories r = parse_c3d(rotavg::io::c3d_bytes(m, o), "long.c3d");
    EXPECT_EQ(r.frames, 70001u);
    EXPECT_NEAR(r.at(70000, 1).x(), m.at(70000, 1).x(), 0.03);
  }
}

TEST(C3dLayouts, HandMadeParameterSection) {
  c3dfix::File f;
  f.parameter_block = 3;  // a block between the header and the parameters
  f.points = 3;
  f.last_frame = 2;
  c3dfix::Record used = c3dfix::i16(7, "USED", {3});
  used.locked = true;
  used.description = "points used";
  used.tail = std::string(5, 'x');  // bytes the next-pointer skips
  c3dfix::Record labels = c3dfix::chars(7, "LABELS", {"Sub:A", "Sub:B", "Sub:C"}, 8);
  c3dfix::Record units = c3dfix::chars(7, "UNITS", {"m"}, 1);
  units.dims = {1};
  // The parameters come before their group (id 7), which has a locked name.
  c3dfix::Record point = c3dfix::group(7, "POINT");
  point.locked = true;
  f.records = {used,
               labels,
               units,
               c3dfix::f32(7, "RATE", 250.0f),
               c3dfix::f32(7, "SCALE", -1.0f),
               point,
               c3dfix::group(2, "ANALOG")};
  f.data = c3dfix::float_points({{0.1f, 0.2f, 0.3f, 0.0f, 1, 0, 0, 0, 0, 1, 0, -1.0f},
                                 {0.1f, 0.2f, 0.3f, 2.0f, 1, 0, 0, 1, 0, 0, 1, 0}});
  const MarkerTrajectories r = parse_c3d(f.bytes(), "hand.c3d");
  ASSERT_EQ(r.frames, 2u);
  EXPECT_EQ(r.labels, (std::vector<std::string>{"Sub:A", "Sub:B", "Sub:C"}));
  EXPECT_EQ(r.rate_hz, 250.0);
  EXPECT_EQ(r.units, "m");
  EXPECT_LT((r.at(0, 0) - Vec3(100, 200, 300)).norm(), 1e-4);  // metres to mm
  EXPECT_FALSE(r.seen(0, 2));                                  // negative residual
  EXPECT_TRUE(r.seen(1, 2));
}

TEST(C3dLayouts, AnalogSamplesAreSkipped) {
  c3dfix::File f;
  f.points = 3;
  f.analog_per_frame = 4;
  f.last_frame = 2;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::chars(1, "LABELS", {"a", "b", "c"}, 1)};
  std::vector<float> frame = {1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0, 99, 99, 99, 99};
  f.data = c3dfix::float_points({frame, frame});
  const MarkerTrajectories r = parse_c3d(f.bytes(), "analog.c3d");
  EXPECT_EQ(r.at(1, 2), Vec3(7, 8, 9));
}

TEST(C3dLayouts, ZeroMarkerFileReadsAndCannotBeFitted) {
  c3dfix::File f;
  f.points = 0;
  f.records = {c3dfix::group(1, "POINT"), c3dfix::i16(1, "USED", {0})};
  const MarkerTrajectories r = parse_c3d(f.bytes(), "none.c3d");
  EXPECT_EQ(r.markers(), 0u);
  const std::string e = read_error("none.c3d", f.bytes());
  EXPECT_NE(e.find("at least 3 markers, the cluster has 0"), std::string::npos) << e;
}

TEST(C3dLayouts, MoreThan255LabelsInLabels2) {
  MarkerTrajectories m;
  m.frames = 1;
  m.rate_hz = 10;
  m.time = {0};
  for (int k = 0; k < 300; ++k) {
    m.labels.push_back("m" + std::to_string(k));
    m.positions.push_back(Vec3(k, k % 7, k % 11));
    m.visible.push_back(1);
  }
  const MarkerTrajectories r = parse_c3d(rotavg::io::c3d_bytes(m), "many.c3d");
  ASSERT_EQ(r.markers(), 300u);
  EXPECT_EQ(r.labels[299], "m299");
  EXPECT_EQ(r.at(0, 299), Vec3(299, 299 % 7, 299 % 11));
}

}  // namespace
