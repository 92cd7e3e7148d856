// Computing the averages of a data set off the GUI thread, with progress and
// cancellation, and the head of a file for the format preview. Data sets are
// read by the core reader itself (io::read_rotations with an io::ReadControl),
// the same function `rotavg average` calls.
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

// Every method in `ids` by average_all, in order, reporting the fraction done
// after each; `cancel` (may be null) stops even an iteration mid-way, and then
// this throws Cancelled.
std::vector<MethodResult> compute_methods(const std::vector<std::string>& ids,
                                          const RotationSet& set,
                                          const std::atomic<bool>* cancel = nullptr,
                                          const std::function<void(double)>& progress = {});

// The first `max_lines` lines of a text file (for the format preview), from
// at most its first 256 KiB; each line cut at 400 bytes.
std::vector<std::string> read_head(const std::string& path, int max_lines);

}  // namespace rotavg::widgets
