// What `rotavg render --reference` and `rotavg compare` share: the thresholds
// of the perceptual metric (render/image_compare.hpp, as the test suite uses
// it), reading the images, and the verdict.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "rotavg/render/image_compare.hpp"

namespace rotavg::cli::image_check {

// --threshold, --radius, --max-differing into `options` (defaults: the test
// suite's); each needs `needs` when given (nullptr: stands alone).
void add_threshold_options(CLI::App& cmd, render::CompareOptions& options,
                           CLI::Option* needs = nullptr);

// The image, or UsageError naming the file (missing, unreadable, not PNG),
// after `option` unless it is empty.
render::Image read_image(const std::string& path, const std::string& option);

// Do the names reach one existing regular file (maybe through a link)?
bool same_file(const std::string& a, const std::string& b);

// OUT.png -> OUT.diff.png (OUT -> OUT.diff.png without an extension).
std::string diff_path_for(const std::string& output);

// Compares `actual` with `expected`. A match prints one line to stdout; a
// difference writes the difference image to `diff_path` (when given and the
// sizes agree) and throws CheckFailed saying how many pixels differ.
void check(const render::Image& expected, const std::string& expected_name,
           const render::Image& actual, const std::string& actual_name,
           const std::string& diff_path, const render::CompareOptions& options);

}  // namespace rotavg::cli::image_check
