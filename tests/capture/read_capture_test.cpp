// Every vendor's files of ../shared/data/capture read as their README says
// (issue 25): sizes, the oddities of each (parameters past the section, a
// header frame count larger than the data, labels without a description
// byte, duplicate labels, (0,0,0) gaps, TRC trailing tabs, padded headers,
// blank and NaN cells, metres and E-format numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "capture_files.hpp"
#include "rotavg/core/io/read_markers.hpp"

namespace {

using rotavg::MarkerTrajectories;
using rotavg::io::read_markers;

bool mentions(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

double gap_fraction(const MarkerTrajectories& m) {
  const auto seen = std::count(m.visible.begin(), m.visible.end(), std::uint8_t{1});
  return 1.0 - static_cast<double>(seen) / static_cast<double>(m.visible.size());
}

MarkerTrajectories read_named(const std::string& name) {
  const std::filesystem::path p = capture::find(name);
  if (p.empty()) throw std::runtime_error(name + " is in neither capture folder");
  return read_markers(p.string());
}

TEST(CaptureFolder, EveryFileInTheFolderIsInTheTable) {
  const std::filesystem::path dir = capture::shared_dir();
  if (dir.empty()) {  // CMake said so at configure time; the copies stand in
    for (const auto& e : std::filesystem::directory_iterator(capture::copies_dir())) {
      if (e.path().extension() == ".md") continue;
      const std::string n = e.path().filename().string();
      EXPECT_TRUE(std::any_of(capture::table().begin(), capture::table().end(),
                              [&](const capture::CaptureFile& f) { return f.name == n; }))
          << n;
    }
    return;
  }
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir << " (ROTAVG_CAPTURE_DATA) is gone";
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".md") continue;
    ++files;
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(std::any_of(capture::table().begin(), capture::table().end(),
                            [&](const capture::CaptureFile& f) { return f.name == n; }))
        << n << " is not in the test's table";
  }
  EXPECT_EQ(files, capture::table().size());
}

TEST(CaptureFiles, EveryFileReadsWithItsSize) {
  const std::vector<capture::CaptureFile> files = capture::present();
  ASSERT_FALSE(files.empty());
  for (const capture::CaptureFile& f : files) {
    SCOPED_TRACE(f.name);
    MarkerTrajectories m;
    ASSERT_NO_THROW(m = read_named(f.name));
    EXPECT_EQ(m.markers(), f.points);
    EXPECT_EQ(m.frames, f.frames);
    EXPECT_EQ(m.time.size(), m.frames);
    EXPECT_EQ(m.positions.size(), m.frames * m.markers());
    // A seen point is never (0,0,0): that is a gap whatever its residual.
    std::size_t zero_seen = 0;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      zero_seen += m.visible[i] && m.positions[i].isZero(0.0) ? 1 : 0;
    EXPECT_EQ(zero_seen, 0u);
  }
}

TEST(CaptureFiles, SampleOneDecodesAlikeInAllSixForms) {
  const MarkerTrajectories ref = read_named("Eb015pr.c3d");  // Intel float
  for (const char* name :
       {"Eb015pi.c3d", "Eb015si.c3d", "Eb015sr.c3d", "Eb015vi.c3d", "Eb015vr.c3d"}) {
    if (capture::find(name).empty()) continue;  // only two forms are copied
    SCOPED_TRACE(name);
    const MarkerTrajectories m = read_named(name);
    ASSERT_EQ(m.positions.size(), ref.positions.size());
    EXPECT_EQ(m.labels, ref.labels);
    double worst = 0.0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      ASSERT_EQ(m.visible[i], ref.visible[i]) << i;
      if (m.visible[i]) worst = std::max(worst, (m.positions[i] - ref.positions[i]).norm());
    }
    EXPECT_LT(worst, 1.25e-4) << "mm";  // half a float32 step at 2 m: the float forms' rounding
  }
}

TEST(CaptureFiles, ParameterPastTheSectionIsReadWithAWarning) {
  const MarkerTrajectories m = read_named("btk_parameterOverflow_ViconWorkstation_DEC.c3d");
  EXPECT_TRUE(mentions(m.warnings, "parameter ANALYSIS:VALUES lies past the declared"))
      << (m.warnings.empty() ? "" : m.warnings[0]);
  // 84% of its samples are (0,0,0) with a valid residual: gaps.
  EXPECT_NEAR(gap_fraction(m), 0.84, 0.01);
  // Its model outputs (POINT:ANGLES, ...) are marked.
  ASSERT_EQ(m.model_output.size(), m.markers());
  EXPECT_GT(std::count(m.model_output.begin(), m.model_output.end(), std::uint8_t{1}), 0);
}

TEST(CaptureFiles, HeaderFrameCountLargerThanTheData) {
  const MarkerTrajectories m = read_named("ezc3d_Optotrak.c3d");
  EXPECT_EQ(m.frames, 29u);
  EXPECT_TRUE(mentions(m.warnings, "the header says 1149 frames, the file holds 29"))
      << (m.warnings.empty() ? "no warning" : m.warnings[0]);
}

TEST(CaptureFiles, OptiTrackLabelsWithoutDescriptionByte) {
  if (capture::find("btk_mocap36_OptiTrack.c3d").empty()) GTEST_SKIP() << "not copied";
  const MarkerTrajectories m = read_named("btk_mocap36_OptiTrack.c3d");
  const std::set<std::string> distinct(m.labels.begin(), m.labels.end());
  EXPECT_EQ(distinct.size(), 36u);
  for (const std::string& l : m.labels) EXPECT_EQ(l.rfind("point", 0), std::string::npos) << l;
  // 229 frames see no marker.
  std::size_t empty = 0;
  for (std::size_t f = 0; f < m.frames; ++f) {
    bool any = false;
    for (std::size_t k = 0; k < m.markers(); ++k) any = any || m.seen(f, k);
    empty += any ? 0 : 1;
  }
  EXPECT_EQ(empty, 229u);
}

TEST(CaptureFiles, DuplicateLabelsAreFineUntilChosen) {
  const MarkerTrajectories m = read_named("btk_Gait_MotionAnalysis_DEC.c3d");
  EXPECT_EQ(std::count(m.labels.begin(), m.labels.end(), "RKNE"), 2);
  try {
    rotavg::select_markers(m, "RKNE,RANK,RTOE");
    ADD_FAILURE() << "a duplicate label was taken";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto first = std::find(m.labels.begin(), m.labels.end(), "RKNE") - m.labels.begin();
    const auto second =
        std::find(m.labels.begin() + first + 1, m.labels.end(), "RKNE") - m.labels.begin();
    EXPECT_NE(
        what.find("points " + std::to_string(first + 1) + " and " + std::to_string(second + 1)),
        std::string::npos)
        << what;
  }
}

TEST(CaptureFiles, TrcGapsUnitsAndNumbers) {
  const MarkerTrajectories blanks = read_named("opensim-core_dataWithBlanksForMissingMarkers.trc");
  EXPECT_NEAR(gap_fraction(blanks), 0.81, 0.01);  // the README: gaps as empty cells (81%)
  const MarkerTrajectories nans = read_named("opensim-core_dataWithNaNsOfDifferentCases.trc");
  EXPECT_GT(gap_fraction(nans), 0.0);
  const MarkerTrajectories e = read_named("opensim-core_dataWithEformat.trc");
  EXPECT_EQ(e.units, "m");
  EXPECT_NEAR(e.at(0, 0).x(), -273.0, 1e-9);  // -2.73E-01 m
  EXPECT_NEAR(e.at(0, 0).z(), -1570.0, 1e-9);
  if (!capture::find("opensim-models_Rajagopal_motion_capture_walk.trc").empty()) {
    const MarkerTrajectories r = read_named("opensim-models_Rajagopal_motion_capture_walk.trc");
    EXPECT_EQ(r.rate_hz, 100.0);  // "  100.0\t\t  100.0": the padded header
    EXPECT_EQ(r.labels.front(), "R.Shoulder");
  }
}

}  // namespace
