// TRC and marker-CSV files: layouts, units, gaps, and bad input.
#include <gtest/gtest.h>

#include "marker_test_util.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/io/write_markers.hpp"

namespace {

using namespace markertest;
using rotavg::io::MarkerFormat;

const char* kTrcMetres =
    "PathFileType\t4\t(X/Y/Z)\tx.trc\r\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\r\n"
    "60\t60\t2\t3\tm\t60\r\n"
    "Frame#\tTime\tA\t\t\tB\t\t\tC\r\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\r\n"
    "\r\n"
    "1\t0\t0.1\t0\t0\t0\t0.1\t0\t0\t0\t0.1\r\n"
    "2\t0.0166667\t0.1\t0\t0\t\t\t\t0\t0\t0.1\r\n";

TEST(Trc, UnitsGapsAndNames) {
  EXPECT_EQ(rotavg::io::detect_marker_format("x.txt", kTrcMetres), MarkerFormat::trc);
  const MarkerTrajectories m = rotavg::io::parse_trc(kTrcMetres, "x.trc");
  ASSERT_EQ(m.frames, 2u);
  EXPECT_EQ(m.labels, (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(m.units, "m");
  EXPECT_EQ(m.rate_hz, 60.0);
  EXPECT_EQ(m.at(0, 0), Vec3(100, 0, 0));  // metres honoured: mm
  EXPECT_FALSE(m.seen(1, 1));
  EXPECT_TRUE(m.seen(1, 2));
  EXPECT_DOUBLE_EQ(m.time[1], 0.0166667);
}

TEST(Trc, WriterRoundTrip) {
  const MarkerTrajectories m = turning_cluster(30, Vec3(1, 1, 0), 0);
  const MarkerTrajectories r = rotavg::io::parse_trc(rotavg::io::trc_text(m, "r.trc"), "r.trc");
  ASSERT_EQ(r.frames, 30u);
  for (std::size_t f = 0; f < 30; ++f)
    for (std::size_t k = 0; k < 4; ++k) {
      ASSERT_EQ(r.seen(f, k), m.seen(f, k));
      if (m.seen(f, k)) {
        EXPECT_LT((r.at(f, k) - m.at(f, k)).norm(), 1e-5);
      }
    }
}

TEST(Trc, BadInput) {
  std::string t = kTrcMetres;
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const auto error = [](const std::string& text) { return read_error("bad.trc", text); };
  EXPECT_NE(error(replaced("\tm\t60", "\tfurlong\t60")).find(":3:11: unknown Units 'furlong'"),
            std::string::npos)
      << error(replaced("\tm\t60", "\tfurlong\t60"));
  {  // NumFrames unlike the rows present: the rows are read, with a warning (issue 25)
    const MarkerTrajectories m =
        rotavg::io::parse_trc(replaced("60\t60\t2\t3", "60\t60\t5\t3"), "x.trc");
    EXPECT_EQ(m.frames, 2u);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_NE(m.warnings[0].find("x.trc:3:7: NumFrames says 5, the file has 2 rows"),
              std::string::npos)
        << m.warnings[0];
  }
  EXPECT_NE(
      error(replaced("60\t60\t2\t3", "60\t60\t2\t4")).find(":4: 3 marker names, NumMarkers says 4"),
      std::string::npos);
  EXPECT_NE(error(replaced("0.1\t0\t0\t0\t0.1", "0.1\t0\tzz\t0\t0.1")).find(":7:"),
            std::string::npos);
  EXPECT_NE(error("PathFileType\t4\n").find("the file ends before the line of keys"),
            std::string::npos);
  EXPECT_NE(error(replaced("NumMarkers", "NumThings")).find("the header has no nummarkers value"),
            std::string::npos);
}

TEST(MarkerCsv, BothNamingStylesTimeAndUnits) {
  const std::string a =
      "# units: cm\n"
      "Frame,Time,P1_x,P1_y,P1_z,P2_x,P2_y,P2_z,P3_x,P3_y,P3_z\n"
      "1,0.00,1,0,0,0,1,0,0,0,1\n"
      "2,0.01,1,0,0,,,,0,0,1\n";
  EXPECT_EQ(rotavg::io::detect_marker_format("a.csv", a), MarkerFormat::csv);
  const MarkerTrajectories m = rotavg::io::parse_marker_csv(a, "a.csv");
  ASSERT_EQ(m.frames, 2u);
  EXPECT_EQ(m.labels, (std::vector<std::string>{"P1", "P2", "P3"}));
  EXPECT_EQ(m.at(0, 0), Vec3(10, 0, 0));
  EXPECT_FALSE(m.seen(1, 1));
  EXPECT_NEAR(m.rate_hz, 100.0, 1e-9);
  const std::string b = "time;LASI:X;LASI:Y;LASI:Z;RASI:X;RASI:Y;RASI:Z\n0;1;2;3;NaN;NaN;NaN\n";
  const MarkerTrajectories n = rotavg::io::parse_marker_csv(b, "b.csv");
  EXPECT_EQ(n.labels, (std::vector<std::string>{"LASI", "RASI"}));
  EXPECT_FALSE(n.seen(0, 1));
}

TEST(MarkerCsv, RotationFilesAreNotMarkerFiles) {
  for (const char* text : {"qw,qx,qy,qz\n1,0,0,0\n", "rx,ry,rz\n0,0,0\n", "1,0,0,0,1,0,0,0,1\n",
                           "time,a_x,a_y\n0,1,2\n", "a_x,b_y,a_z\n1,2,3\n"}) {
    EXPECT_EQ(rotavg::io::detect_marker_format("r.csv", text), MarkerFormat::none) << text;
  }
}

TEST(MarkerCsv, BadInput) {
  const std::string head = "t,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z\n";
  EXPECT_NE(read_error("c.csv", head + "0,1,2,3\n").find("c.csv:2: 4 fields, the header has 10"),
            std::string::npos);
  EXPECT_NE(
      read_error("c.csv", head + "0,1,2,x,1,2,3,4,5,6\n").find("c.csv:2:7: 'x' is not a number"),
      std::string::npos);
  EXPECT_NE(read_error("c.csv", head).find("empty input"), std::string::npos);
  EXPECT_NE(read_error("c.csv", "# units: parsec\n" + head).find("unknown units 'parsec'"),
            std::string::npos);
}

}  // namespace
