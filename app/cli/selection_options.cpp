#include "cli/selection_options.hpp"

#include "cli/commands.hpp"
#include "cli/request_options.hpp"
#include "rotavg/core/request/select.hpp"

namespace rotavg::cli {

void add_selection_options(CLI::App& cmd, SelectionOptions& o) {
  add_table_options(cmd, request::selection_option_table(), o);
}

SelectionResult apply_selection(const SelectionOptions& options, const RotationSet& set) {
  try {
    return request::select(options, set);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace rotavg::cli
