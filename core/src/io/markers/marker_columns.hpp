// Recognising a CSV header of marker columns: NAME_x, NAME_y, NAME_z (or
// NAME:X, NAME.X, any case) in that order, a time column (time, t, time_s,
// "time (s)") and a frame column; nothing else.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/markers/marker_text.hpp"

namespace rotavg::io::detail {

struct MarkerColumns {
  std::vector<std::string> names;  // the markers
  std::vector<std::size_t> first;  // each marker's x column (0-based)
  int time = -1;                   // the time column, -1: none
};

char marker_csv_separator(std::string_view header);
std::optional<MarkerColumns> marker_columns(const std::vector<Field>& header);

}  // namespace rotavg::io::detail
