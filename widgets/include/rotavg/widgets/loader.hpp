// Loading a data set and computing its averages off the GUI thread, with
// progress and cancellation. Large files are parsed in line-aligned chunks
// through io::parse_rotations (the same parser as `rotavg average`), so the
// caller sees progress and can stop between chunks; errors keep the file's
// own line numbers.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::widgets {

// Called with the fraction done in [0, 1]; returns false to cancel.
using ProgressFn = std::function<bool(double)>;

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// Throws io::InputError for bad input, std::runtime_error when the file cannot
// be read, Cancelled when `progress` returned false.
io::ReadResult load_rotations(const std::string& path, const io::ReadOptions& options,
                              const ProgressFn& progress = {},
                              std::size_t chunk_bytes = std::size_t(4) << 20);

// Every method in `ids`, in order, reporting after each; throws Cancelled.
std::vector<MethodResult> compute_methods(const std::vector<std::string>& ids,
                                          const RotationSet& set, const ProgressFn& progress = {});

// The first `max_lines` lines of a text file (for the format preview).
std::vector<std::string> read_head(const std::string& path, int max_lines);

}  // namespace rotavg::widgets
