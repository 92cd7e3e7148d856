// `rotavg markers FILE --list` on every real capture (issue 25): exit 0, the
// model outputs listed apart and never proposed, and every proposed rigid
// cluster then fitted by `rotavg markers --markers` (exit 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "capture_files.hpp"
#include "run_rotavg.hpp"

namespace {

using rotavg::cli_test::run_rotavg;
using rotavg::cli_test::RunResult;

// The clusters of a listing: the line before each "N markers, RMS radius" line.
std::vector<std::string> proposed(const std::string& listing) {
  std::vector<std::string> out;
  std::istringstream in(listing);
  std::string line, previous;
  while (std::getline(in, line)) {
    if (line.find(" markers, RMS radius ") != std::string::npos)
      out.push_back(previous.substr(previous.find_first_not_of(' ')));
    previous = line;
  }
  return out;
}

// The model outputs of a listing: the words of the lines after its heading.
std::vector<std::string> model_outputs(const std::string& listing) {
  std::vector<std::string> out;
  std::istringstream in(listing);
  std::string line;
  bool in_block = false;
  while (std::getline(in, line)) {
    if (line.rfind("model outputs", 0) == 0) {
      in_block = true;
      continue;
    }
    if (!in_block) continue;
    if (line.rfind("  ", 0) != 0) break;
    std::istringstream words(line);
    for (std::string w; words >> w;) out.push_back(w);
  }
  return out;
}

TEST(CaptureList, EveryFileListsAndEveryProposedClusterFits) {
  const std::vector<capture::CaptureFile> files = capture::present();
  ASSERT_FALSE(files.empty());
  std::size_t clusters = 0;
  for (const capture::CaptureFile& f : files) {
    const std::string path = capture::find(f.name).string();
    SCOPED_TRACE(f.name);
    const RunResult list = run_rotavg({"markers", path, "--list"});
    ASSERT_EQ(list.exit_code, 0) << list.err;
    EXPECT_NE(list.out.find(std::to_string(f.points) + " points, " + std::to_string(f.frames) +
                            " frames"),
              std::string::npos)
        << list.out.substr(0, 200);
    const std::vector<std::string> outputs = model_outputs(list.out);
    for (const std::string& cluster : proposed(list.out)) {
      ++clusters;
      std::stringstream names(cluster);
      for (std::string name; std::getline(names, name, ',');)
        EXPECT_EQ(std::find(outputs.begin(), outputs.end(), name), outputs.end())
            << name << " is a model output";
      const RunResult fit = run_rotavg({"markers", path, "--markers", cluster, "-o", "/dev/null"});
      EXPECT_EQ(fit.exit_code, 0) << cluster << ": " << fit.err;
    }
  }
  EXPECT_GT(clusters, 0u);
}

TEST(CaptureList, ModelOutputsAreListedApart) {
  const std::string path = capture::find("btk_parameterOverflow_ViconWorkstation_DEC.c3d").string();
  const RunResult list = run_rotavg({"markers", path, "--list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const std::vector<std::string> outputs = model_outputs(list.out);
  for (const char* name : {"LKneeAngles", "PELO", "PELA", "PELL", "PELP", "LAnkleForce"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), name), outputs.end()) << name;
  // The parameter past the declared section is named on stderr.
  EXPECT_NE(list.err.find("ANALYSIS:VALUES"), std::string::npos) << list.err;
}

TEST(CaptureList, SubjectPrefixesGroupTheLabels) {
  if (capture::find("ezc3d_Vicon.c3d").empty()) GTEST_SKIP() << "ezc3d_Vicon.c3d is not copied";
  const RunResult list =
      run_rotavg({"markers", capture::find("ezc3d_Vicon.c3d").string(), "--list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const std::size_t box = list.out.find("subject boite: (8;");
  const std::size_t daphnee = list.out.find("subject Daphnee: (");
  EXPECT_NE(box, std::string::npos) << list.out.substr(0, 400);
  EXPECT_NE(daphnee, std::string::npos);
  // The box's eight markers are found as one cluster.
  bool found = false;
  for (const std::string& c : proposed(list.out))
    found = found || (c.find("boite:") == 0 && std::count(c.begin(), c.end(), ',') == 7);
  EXPECT_TRUE(found) << list.out;
}

}  // namespace
