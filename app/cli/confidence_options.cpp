#include "cli/confidence_options.hpp"

#include "cli/commands.hpp"
#include "cli/whole_number_option.hpp"

namespace rotavg::cli {

void add_confidence_options(CLI::App& cmd, ConfidenceFlags& flags) {
  CLI::Option* level =
      cmd.add_option("--confidence", flags.level,
                     "Add to each method a confidence region of its average at LEVEL, in (0, "
                     "1), e.g. 0.95: asymptotic unless --bootstrap")
          ->type_name("LEVEL");
  CLI::Option* bootstrap =
      add_whole_number_option(cmd, "--bootstrap", flags.bootstrap, 1, kMaxBootstrapReplicates,
                              "With --confidence: bootstrap regions from N resamples of the "
                              "samples (with their weights), e.g. 1000; at most " +
                                  std::to_string(kMaxBootstrapReplicates),
                              "must be a whole number: at least 1 replicate, at most " +
                                  std::to_string(kMaxBootstrapReplicates))
          ->needs(level);
  add_seed_option(cmd, flags.seed,
                  "With --bootstrap: the seed of the resampling; the same seed gives the same "
                  "region, bit for bit")
      ->needs(bootstrap);
  flags.level_given = level;
  flags.bootstrap_given = bootstrap;
}

std::optional<ConfidenceOptions> confidence_options(const ConfidenceFlags& flags) {
  if (flags.level_given->count() == 0) return std::nullopt;
  ConfidenceOptions conf;
  conf.level = flags.level;
  if (!(conf.level > 0 && conf.level < 1))
    throw UsageError("--confidence: the level must be between 0 and 1 (exclusive), e.g. 0.95");
  if (flags.bootstrap_given->count() > 0) {
    conf.kind = ConfidenceKind::bootstrap;
    conf.replicates = flags.bootstrap;  // checked while parsing
  }
  conf.seed = flags.seed;
  return conf;
}

}  // namespace rotavg::cli
