#include "cli/confidence_options.hpp"

#include "cli/request_options.hpp"
#include "rotavg/core/request/analyse.hpp"

namespace rotavg::cli {

void add_confidence_options(CLI::App& cmd, ConfidenceFlags& flags) {
  add_table_options(cmd, request::confidence_option_table(), flags);
}

std::optional<ConfidenceOptions> confidence_options(const ConfidenceFlags& flags) {
  return request::confidence_options(flags);
}

}  // namespace rotavg::cli
