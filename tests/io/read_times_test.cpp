// Each sample's time (RotationSet::times): from a `time`/`t` or `frame`
// column, --time-column by name or number, none; bad cells named by
// file:line:column; a marker file's frame times; the pendulum generator's.
#include <cmath>

#include "io_test_util.hpp"
#include "npy_writer.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_markers.hpp"

namespace {

using iotest::error_of;
using iotest::parse;
using rotavg::io::ReadOptions;

ReadOptions time_column(const std::string& col, const std::string& format = "auto") {
  ReadOptions o;
  o.time_column = col;
  o.format = format;
  return o;
}

TEST(ReadTimes, AColumnNamedTimeGivesSecondsAndStaysTheLabel) {
  const auto r = parse("time,qw,qx,qy,qz\n0.002,1,0,0,0\n0.004,0,1,0,0\n");
  EXPECT_EQ(r.set.times, (std::vector<double>{0.002, 0.004}));
  EXPECT_EQ(r.set.labels, (std::vector<std::string>{"0.002", "0.004"}));
  EXPECT_EQ(r.time_column, "time");
  EXPECT_EQ(r.time_unit, "s");
  EXPECT_DOUBLE_EQ(r.set.time(1), 0.004);
}

TEST(ReadTimes, ATColumnAndALabelColumnAreBothKept) {
  const auto r = parse("label,qw,qx,qy,qz,T\nfirst,1,0,0,0,1.5\nsecond,1,0,0,0,-2e-3\n");
  EXPECT_EQ(r.set.labels, (std::vector<std::string>{"first", "second"}));
  EXPECT_EQ(r.set.times, (std::vector<double>{1.5, -0.002}));
  EXPECT_EQ(r.time_column, "T");
  EXPECT_EQ(r.format, "quat-wxyz");
}

TEST(ReadTimes, AFrameColumnGivesFrameNumbersAndSaysSo) {
  const auto r = parse("frame,rx,ry,rz\n10,0,0,0\n11,0,0,0.1\n");
  EXPECT_EQ(r.set.times, (std::vector<double>{10, 11}));
  EXPECT_EQ(r.time_unit, "frame");
  EXPECT_TRUE(r.set.labels.empty());  // a frame column is no label
  // A time column wins over a frame column.
  const auto both = parse("frame,time,rx,ry,rz\n10,0.5,0,0,0\n");
  EXPECT_EQ(both.set.times, (std::vector<double>{0.5}));
  EXPECT_EQ(both.time_unit, "s");
}

TEST(ReadTimes, NoTimeColumnLeavesTheIndex) {
  const auto r = parse("qw,qx,qy,qz\n1,0,0,0\n1,0,0,0\n");
  EXPECT_TRUE(r.set.times.empty());
  EXPECT_TRUE(r.time_column.empty());
  EXPECT_DOUBLE_EQ(r.set.time(1), 1.0);
}

TEST(ReadTimes, TimeColumnByNameOrNumberOrNone) {
  const std::string text = "stamp,qw,qx,qy,qz\n3,1,0,0,0\n4.25,1,0,0,0\n";
  EXPECT_TRUE(parse(text).set.times.empty());  // an unknown name is not a time
  const auto named = parse(text, time_column("STAMP"));
  EXPECT_EQ(named.set.times, (std::vector<double>{3, 4.25}));
  EXPECT_EQ(named.time_column, "stamp");
  const auto numbered = parse(text, time_column("1"));
  EXPECT_EQ(numbered.set.times, (std::vector<double>{3, 4.25}));
  // No header: by number, and the column is not a rotation component.
  const auto bare = parse("7 0 0 0\n8 0 0 1\n", time_column("1", "rotvec"));
  EXPECT_EQ(bare.set.times, (std::vector<double>{7, 8}));
  EXPECT_EQ(bare.time_column, "column 1");
  EXPECT_NEAR(bare.set.rotations[1].z(), std::sin(0.5), 1e-15);
  const auto none = parse("time,qw,qx,qy,qz\n0.5,1,0,0,0\n", time_column("none"));
  EXPECT_TRUE(none.set.times.empty());
  EXPECT_EQ(none.set.labels, (std::vector<std::string>{"0.5"}));  // still the label
}

TEST(ReadTimes, BadTimeColumnOptionsAreNamed) {
  const std::string text = "time,qw,qx,qy,qz\n0.5,1,0,0,0\n";
  EXPECT_EQ(std::string(error_of(text, time_column("when")).what()),
            "t.csv:1: --time-column 'when': no such column (columns: time, qw, qx, qy, qz)");
  EXPECT_EQ(std::string(error_of(text, time_column("9")).what()),
            "t.csv:1: --time-column 9: the file has 5 columns");
  const rotavg::io::InputError e = error_of(text, time_column("qx"));
  EXPECT_NE(std::string(e.what()).find("is a rotation component, not a time"), std::string::npos)
      << e.what();
  ReadOptions same = time_column("weight");
  EXPECT_NE(std::string(error_of("weight,qw,qx,qy,qz\n1,1,0,0,0\n", same).what())
                .find("the weight and the time column are the same"),
            std::string::npos);
}

TEST(ReadTimes, BadTimeCellsNameFileLineAndColumn) {
  EXPECT_EQ(std::string(error_of("qw,qx,qy,qz,time\n1,0,0,0,0.1\n1,0,0,0,abc\n").what()),
            "t.csv:3:9: malformed time 'abc' in field 5 (time)");
  EXPECT_EQ(std::string(error_of("time,qw,qx,qy,qz\nnan,1,0,0,0\n").what()),
            "t.csv:2:1: not a finite time 'nan' in field 1 (time)");
  EXPECT_EQ(std::string(error_of("t,qw,qx,qy,qz\n1,1,0,0,0\n ,1,0,0,0\n").what()),
            "t.csv:3:2: missing time in field 1 (t)");
  EXPECT_EQ(std::string(error_of("frame rx ry rz\n1 0 0 0\ninf 0 0 0\n").what()),
            "t.csv:3:1: not a finite time 'inf' in field 1 (frame)");
}

TEST(ReadTimes, ManyRowsOnTwoThreadsKeepTheirTimes) {
  // Over 1 MiB: the reader splits the text in two halves read in parallel.
  std::string text = "time,qw,qx,qy,qz\n";
  const int n = 80000;
  for (int i = 0; i < n; ++i) text += std::to_string(i) + ".5,1,0,0,0\n";
  ASSERT_GT(text.size(), std::size_t(1) << 20);
  const auto r = parse(text);
  ASSERT_EQ(r.set.times.size(), std::size_t(n));
  for (int i = 0; i < n; ++i) ASSERT_EQ(r.set.times[i], i + 0.5) << i;
}

TEST(ReadTimes, AFileThatOutgrowsTheRowEstimateKeepsItsTimes) {
  // Long rows first (the reader sizes its arrays from the first 64 KiB), then
  // short ones: the rest goes to extra pieces, read from a file by pread.
  std::string text = "time,qw,qx,qy,qz\n";
  int n = 0;
  for (; n < 2000; ++n)
    text += std::string(60, '0') + std::to_string(n) + ".25,1.000000000000000000,0,0,0\n";
  for (; n < 200000; ++n) text += std::to_string(n) + ".25,1,0,0,0\n";
  iotest::TempDir dir;
  const auto r = rotavg::io::read_rotations(dir.write("long-then-short.csv", text));
  ASSERT_EQ(r.set.times.size(), std::size_t(n));
  for (int i = 0; i < n; ++i) ASSERT_EQ(r.set.times[i], i + 0.25) << i;
}

TEST(ReadTimes, AnNpzTimeVectorByNameOrOption) {
  const std::vector<double> identity{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const std::vector<double> t{0.5, 1.0, 1.5}, bad{0.5, NAN, 1.5};
  ReadOptions quat;
  quat.format = "quat-wxyz";
  const auto read = [&](const std::string& name, const std::vector<double>& v, ReadOptions o) {
    return rotavg::io::parse_rotations(
        iotest::zip_bytes({{"q.npy", iotest::npy_bytes({3, 4}, identity)},
                           {name + ".npy", iotest::npy_bytes({3}, v)}}),
        "a.npz", o);
  };
  const auto named = read("t", t, quat);
  EXPECT_EQ(named.set.times, t);
  EXPECT_EQ(named.time_column, "t");
  EXPECT_EQ(read("frame", t, quat).time_unit, "frame");
  ReadOptions asked = quat;
  asked.time_column = "stamp";
  EXPECT_EQ(read("stamp", t, asked).set.times, t);
  EXPECT_TRUE(read("stamp", t, quat).set.times.empty());
  try {
    read("time", bad, quat);
    ADD_FAILURE() << "no InputError for a NaN time";
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "a.npz: times entry 'time' element 1: not a finite time nan");
  }
}

TEST(ReadTimes, AMarkerFileGivesItsFrameTimes) {
  rotavg::PendulumMarkerOptions o;
  o.pendulum.frames = 200;
  o.gap_fraction = 0.0;
  const rotavg::MarkerTrajectories data = rotavg::generate_pendulum_markers(o);
  iotest::TempDir dir;
  for (const std::string& path : {dir.write("p.c3d", rotavg::io::c3d_bytes(data)),
                                  dir.write("p.trc", rotavg::io::trc_text(data, "p.trc"))}) {
    const auto r = rotavg::io::read_rotations(path);
    ASSERT_EQ(r.set.times.size(), r.set.size()) << path;
    ASSERT_EQ(r.set.size(), data.frames) << path;
    for (std::size_t i = 0; i < r.set.size(); ++i)
      ASSERT_NEAR(r.set.times[i], data.time[i], 1e-6) << path << " frame " << i;
    EXPECT_EQ(r.time_column, "frame times");
    EXPECT_TRUE(rotavg::io::read_rotations(path, time_column("none")).set.times.empty());
  }
}

TEST(ReadTimes, ThePendulumGeneratorTimesItsFrames) {
  rotavg::PendulumOptions o;
  o.frames = 100;
  const rotavg::RotationSet set = rotavg::generate_pendulum(o);
  ASSERT_EQ(set.times.size(), set.size());
  for (std::size_t i = 0; i < set.size(); ++i)
    EXPECT_DOUBLE_EQ(set.times[i], std::stod(set.labels[i]));
  for (std::size_t i = 1; i < set.size(); ++i) EXPECT_GT(set.times[i], set.times[i - 1]);
}

}  // namespace
