// The thresholds, image reading and verdict of render --reference and compare.
#include "cli/render/image_check.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <stdexcept>

#include "cli/commands.hpp"
#include "rotavg/core/io/output_file.hpp"

namespace rotavg::cli::image_check {
namespace {

std::string size_text(const render::Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

std::string settings_text(const render::CompareOptions& o) {
  return "at most " + std::to_string(o.max_differing) + " allowed; threshold " +
         std::to_string(o.threshold) + ", radius " + std::to_string(o.radius);
}

// Digits only: CLI11 would take -1 for a std::size_t as its largest value.
const CLI::Validator whole_number(
    [](std::string& text) {
      const bool digits = !text.empty() && text.size() <= 18 &&
                          text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "'" + text + "' is not a whole number of pixels";
    },
    "");

}  // namespace

void add_threshold_options(CLI::App& cmd, render::CompareOptions& options, CLI::Option* needs) {
  CLI::Option* added[] = {
      cmd.add_option("--threshold", options.threshold,
                     "Largest difference of a colour channel that is still the same colour")
          ->check(CLI::Range(0, 255))
          ->type_name("N"),
      cmd.add_option("--radius", options.radius,
                     "Pixels a feature may move: a pixel matches when one within this distance in "
                     "the other image has its colour")
          ->check(CLI::Range(0, 10))
          ->type_name("R"),
      cmd.add_option("--max-differing", options.max_differing, "Differing pixels still tolerated")
          ->check(whole_number)
          ->type_name("K"),
  };
  for (CLI::Option* o : added) {
    o->capture_default_str();
    if (needs) o->needs(needs);
  }
}

render::Image read_image(const std::string& path, const std::string& option) {
  try {
    return render::read_png(path);
  } catch (const std::runtime_error& e) {
    throw UsageError(option.empty() ? std::string(e.what()) : option + ": " + e.what());
  }
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && S_ISREG(sa.st_mode) &&
         sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string diff_path_for(const std::string& output) {
  const std::string ext = io::file_extension(output);
  const std::string stem = ext.empty() ? output : output.substr(0, output.size() - ext.size() - 1);
  return stem + ".diff.png";
}

void check(const render::Image& expected, const std::string& expected_name,
           const render::Image& actual, const std::string& actual_name,
           const std::string& diff_path, const render::CompareOptions& options) {
  const render::CompareResult r = render::compare_images(expected, actual, options);
  const std::string pixels = std::to_string(std::size_t(expected.width) * expected.height);
  if (r.passed) {
    std::printf("%s matches %s: %zu of %s pixels differ (%s)\n", actual_name.c_str(),
                expected_name.c_str(), r.differing, pixels.c_str(), settings_text(options).c_str());
    return;
  }
  std::string what = actual_name + " differs from " + expected_name + ": ";
  if (!r.same_size)
    throw CheckFailed(what + "the sizes differ (" + size_text(actual) + ", expected " +
                      size_text(expected) + "); no difference image");
  what += std::to_string(r.differing) + " of " + pixels + " pixels differ (" +
          settings_text(options) + ")";
  if (!diff_path.empty()) {
    render::write_png(r.diff, diff_path);
    what += "; difference: " + diff_path;
  }
  throw CheckFailed(what);
}

}  // namespace rotavg::cli::image_check
