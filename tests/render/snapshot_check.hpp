// Compares a rendered image with its baseline; on failure writes the actual
// and difference images to the output directory and names them.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "rotavg/render/image_compare.hpp"

namespace rotavg::render::testing {

// With ROTAVG_UPDATE_BASELINES=1 in the environment, writes the baseline
// instead (tools/refresh-baselines.sh).
::testing::AssertionResult matches_baseline(const std::string& name, const Image& actual,
                                            const std::string& baseline_dir,
                                            const std::string& output_dir,
                                            const CompareOptions& options = {});

}  // namespace rotavg::render::testing
