// The head of a file for the format preview. Data sets are read and averaged
// by LoadJob and SubsetJob through request::analyse_set, as `rotavg average`.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotavg/core/cancelled.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::widgets {

using rotavg::Cancelled;

// The first `max_lines` lines of a text file (for the format preview), from
// at most its first 256 KiB; each line cut at 400 bytes.
std::vector<std::string> read_head(const std::string& path, int max_lines);

}  // namespace rotavg::widgets
