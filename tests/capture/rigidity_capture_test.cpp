// The rigidity check on real captures (issue 25): every real cluster the
// capture README names passes; whole bodies are refused (exit 2) naming the
// worst markers and --list, and --allow-nonrigid puts a caveat on every result.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "capture_files.hpp"
#include "run_rotavg.hpp"

namespace {

using rotavg::cli_test::run_rotavg;
using rotavg::cli_test::RunResult;

struct Named {
  const char* file;
  const char* markers;
};

// The capture README's real clusters: thigh and shank plates, the box, the pelvis.
const Named kRealClusters[] = {
    {"opensim_sideCutting_MotionAnalysisCortex.c3d", "R.TH1,R.TH2,R.TH3,R.TH4"},
    {"opensim_sideCutting_MotionAnalysisCortex.c3d", "R.SH1,R.SH2,R.SH3"},
    {"opensim_sideCutting_MotionAnalysisCortex.c3d", "R.ASIS,L.ASIS,R.PSIS,L.PSIS"},
    {"opensim_walking2_ViconNexus.c3d", "RTH1,RTH2,RTH3"},
    {"opensim_walking2_ViconNexus.c3d", "LTH1,LTH2,LTH3"},
    {"opensim_walking2_ViconNexus.c3d", "RTB1,RTB2,RTB3"},
    {"opensim_walking2_ViconNexus.c3d", "LTB1,LTB2,LTB3"},
    {"opensim_walking2_ViconNexus.c3d", "RASI,LASI,RPSI,LPSI"},
    {"ezc3d_Vicon.c3d",
     "boite:gauche_ext,boite:gauche_int,boite:droite_int,boite:droite_ext,boite:avant_gauche,"
     "boite:avant_droit,boite:arriere_droit,boite:arriere_gauche"},
    {"ezc3d_Vicon.c3d", "ASISr,ASISl,PSISr,PSISl"},
    {"opensim_jogging_ViconNexus_277points.c3d", "RASI,LASI,RPSI,LPSI"},
    {"opensim-models_Rajagopal_motion_capture_walk.trc", "R.ASIS,L.ASIS,R.PSIS,L.PSIS"},
    {"opensim-models_subject01_walk1.trc", "R.Thigh.Upper,R.Thigh.Front,R.Thigh.Rear"},
};

TEST(CaptureRigidity, EveryRealClusterPasses) {
  std::size_t tried = 0;
  for (const Named& c : kRealClusters) {
    const std::filesystem::path p = capture::find(c.file);
    if (p.empty()) continue;  // only in the shared folder
    ++tried;
    const RunResult r =
        run_rotavg({"markers", p.string(), "--markers", c.markers, "-o", "/dev/null"});
    EXPECT_EQ(r.exit_code, 0) << c.file << " " << c.markers << ": " << r.err;
  }
  if (capture::shared_dir().empty()) GTEST_SKIP() << "the real clusters are in ROTAVG_CAPTURE_DATA";
  EXPECT_EQ(tried, std::size(kRealClusters));
}

void expect_refused(const std::vector<std::string>& args, const std::string& worst_hint) {
  const RunResult r = run_rotavg(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("are not one rigid body"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the markers moving most against the others: " + worst_hint),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--list"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CaptureRigidity, WholeBodiesAreRefused) {
  const std::string eb015 = capture::find("Eb015pr.c3d").string();
  for (const char* command : {"markers", "average"}) expect_refused({command, eb015}, "");
  const std::string jog = capture::find("opensim_jogging_ViconNexus_277points.c3d").string();
  if (jog.empty()) GTEST_SKIP() << "the jogging file is in ROTAVG_CAPTURE_DATA";
  // Its real markers (seen in every frame, not model outputs) fitted as one body.
  const RunResult list = run_rotavg({"markers", jog, "--list"});
  std::istringstream in(list.out);
  std::string line, markers;
  bool in_markers = false;
  while (std::getline(in, line)) {
    if (line.rfind("markers (", 0) == 0)
      in_markers = true;
    else if (line.rfind("  ", 0) != 0)
      in_markers = false;
    else if (in_markers && line.find("  0.0% gaps") != std::string::npos)
      markers += (markers.empty() ? "" : ",") + line.substr(2, line.find(' ', 2) - 2);
  }
  EXPECT_GT(std::count(markers.begin(), markers.end(), ','), 50);
  expect_refused({"markers", jog, "--markers", markers}, "");
  expect_refused({"average", jog, "--markers", markers}, "");
}

TEST(CaptureRigidity, AllowNonrigidPutsACaveatOnEveryResult) {
  const std::string eb015 = capture::find("Eb015pr.c3d").string();
  const RunResult r = run_rotavg({"average", eb015, "--allow-nonrigid", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("methods")) << r.out.substr(0, 300);
  std::size_t results = 0;
  for (const auto& m : j["methods"]) {
    ++results;
    EXPECT_NE(m.dump().find("not a rigid cluster (--allow-nonrigid)"), std::string::npos)
        << m.dump().substr(0, 300);
  }
  EXPECT_GT(results, 3u);
  const RunResult csv = run_rotavg({"markers", eb015, "--allow-nonrigid"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("# caveat: not a rigid cluster"), std::string::npos);
}

// Three markers across the knee (two on the thigh, one on the shank) fit with
// a small residual (4.7% and 3.2% of their radius, under the 5% bound), but
// the thigh-to-shank distance moves by 15 and 10 mm: the pair bound refuses
// them and names the pair.
TEST(CaptureRigidity, ThreeMarkersAcrossAJointAreRefused) {
  const Named across[] = {
      {"opensim_sideCutting_MotionAnalysisCortex.c3d", "R.TH1,R.TH2,R.SH1"},
      {"opensim_walking2_ViconNexus.c3d", "RTH1,RTH2,RTB1"},
      {"opensim-models_Rajagopal_motion_capture_walk.trc", "R.TH1,R.TH2,R.SH1"},
  };
  std::size_t tried = 0;
  for (const Named& c : across) {
    const std::filesystem::path p = capture::find(c.file);
    if (p.empty()) continue;  // only in the shared folder
    ++tried;
    SCOPED_TRACE(std::string(c.file) + " " + c.markers);
    const RunResult r = run_rotavg({"average", p.string(), "--markers", c.markers});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("are not one rigid body"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("markers across a joint?"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--list"), std::string::npos) << r.err;
  }
  EXPECT_GE(tried, 1u);  // sideCutting is copied into tests/data/capture
  // The thigh alone of the same file passes.
  const RunResult thigh = run_rotavg({"average", capture::find(across[0].file).string(),
                                      "--markers", "R.TH1,R.TH2,R.TH3,R.TH4", "--json"});
  ASSERT_EQ(thigh.exit_code, 0) << thigh.err;
  EXPECT_EQ(thigh.out.find("rigidity seen over only"), std::string::npos);  // 115 frames
}

// A capture of fewer than 30 frames is too little evidence of rigidity: the
// cluster fits, and every result says how few frames it rests on.
TEST(CaptureRigidity, AFewFramesCaptureSaysSoOnEveryResult) {
  const std::string optotrak = capture::find("ezc3d_Optotrak.c3d").string();  // 29 frames
  ASSERT_FALSE(optotrak.empty());
  const RunResult r = run_rotavg(
      {"average", optotrak, "--markers", "Marker_1,Marker_2,Marker_3,Marker_4", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::size_t results = 0;
  for (const auto& m : j["methods"]) {
    if (m["status"] == "failed") continue;
    ++results;
    EXPECT_NE(
        m["message"].get<std::string>().find("rigidity seen over only 29 frames (fewer than 30)"),
        std::string::npos)
        << m.dump().substr(0, 300);
  }
  EXPECT_GT(results, 3u);
  const RunResult csv =
      run_rotavg({"markers", optotrak, "--markers", "Marker_1,Marker_2,Marker_3,Marker_4"});
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("# caveat: rigidity seen over only 29 frames"), std::string::npos);
}

}  // namespace
