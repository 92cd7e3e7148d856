// The methods' table of `rotavg average` (a whole file, or each group of a table).
#pragma once

#include <vector>

#include "rotavg/core/methods.hpp"

namespace rotavg::cli {

// The header row, one row per method, then each method's message and the caveat note.
void print_results_table(const std::vector<MethodResult>& results);

}  // namespace rotavg::cli
