// --confidence, --bootstrap and --seed, shared by `rotavg average` and
// `rotavg render` (which draws the regions).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>

#include "rotavg/core/confidence_region.hpp"

namespace rotavg::cli {

// --bootstrap's bound: far above the thousands a region needs. Each replicate reruns
// the method and its result is kept until the end, so a mistyped 10^9 would take
// hours and tens of GB before failing.
inline constexpr int kMaxBootstrapReplicates = 1'000'000;

struct ConfidenceFlags {
  double level = 0;   // with --confidence only
  int bootstrap = 0;  // replicates, with --bootstrap only
  std::uint64_t seed = ConfidenceOptions{}.seed;
  const CLI::Option* level_given = nullptr;
  const CLI::Option* bootstrap_given = nullptr;
};

void add_confidence_options(CLI::App& cmd, ConfidenceFlags& flags);

// The regions asked for, or none without --confidence. Throws UsageError for
// a level outside (0, 1); --bootstrap and --seed are checked while parsing.
std::optional<ConfidenceOptions> confidence_options(const ConfidenceFlags& flags);

}  // namespace rotavg::cli
