// The hot loop: data rows of one part of the text straight into the output
// arrays, one pass, no allocation per row (labels aside).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/text/read_diagnostics.hpp"
#include "io/text/read_layout.hpp"
#include "io/text/row_keys.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::io::detail {

struct ChunkOutput {
  Quat* rotations = nullptr;  // room for `capacity` rows
  double* weights = nullptr;  // same, when the layout is weighted
  double* times = nullptr;    // same, when the layout is timed
  std::size_t capacity = 0;   // rows that fit
  std::vector<std::string> labels;
  std::size_t rows = 0;
  std::optional<Diag> error;  // the first problem; parsing stops there
  Warnings warnings;
  const char* stopped = nullptr;  // start of the first row that found no room
  long next_line = 0;             // line number where parsing ended
  PartKeys keys;                  // each row's group (a keyed layout) and the rows dropped
};

// Parses [begin, end), which starts at the beginning of line `first_line`
// and ends after a newline or at the end of the text. Stops at an error, or
// (setting `stopped`) at a row when `capacity` rows are already stored.
void parse_rows(const char* begin, const char* end, long first_line, const Layout& layout,
                ChunkOutput& out);

}  // namespace rotavg::io::detail
