#include "snapshot_check.hpp"

#include <cstdlib>
#include <filesystem>

namespace rotavg::render::testing {

::testing::AssertionResult matches_baseline(const std::string& name, const Image& actual,
                                            const std::string& baseline_dir,
                                            const std::string& output_dir,
                                            const CompareOptions& options) {
  namespace fs = std::filesystem;
  const std::string baseline = baseline_dir + "/" + name + ".png";
  const char* update = std::getenv("ROTAVG_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    fs::create_directories(baseline_dir);
    write_png(actual, baseline);
    std::printf("updated baseline %s\n", baseline.c_str());
    return ::testing::AssertionSuccess();
  }
  fs::create_directories(output_dir);
  const std::string actual_path = output_dir + "/" + name + ".actual.png";
  const std::string diff_path = output_dir + "/" + name + ".diff.png";
  if (!fs::exists(baseline)) {
    write_png(actual, actual_path);
    return ::testing::AssertionFailure() << "no baseline " << baseline << "; actual image in "
                                         << actual_path << " (tools/refresh-baselines.sh)";
  }
  const CompareResult r = compare_images(read_png(baseline), actual, options);
  if (r.passed) return ::testing::AssertionSuccess();
  write_png(actual, actual_path);
  if (r.same_size) write_png(r.diff, diff_path);
  auto failure = ::testing::AssertionFailure();
  failure << name << ": " << r.differing << " pixels differ from " << baseline << " (at most "
          << options.max_differing << " allowed";
  if (!r.same_size) failure << "; sizes differ";
  failure << "); actual: " << actual_path;
  if (r.same_size) failure << ", difference: " << diff_path;
  return failure;
}

}  // namespace rotavg::render::testing
