// The exact per-pixel-column envelope of a large series: each column's min
// and max of y over the samples whose x falls in it, so a plot of 10^6
// samples draws a few thousand segments and still shows every extreme.
// Internal to rotavg::render.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rotavg::render::detail {

// Column c of `columns` covers x in [x0 + c w, x0 + (c + 1) w), w = (x1 - x0)
// / columns; the last one also holds x1. Samples outside [x0, x1] or with a
// non-finite x or y are left out.
struct Envelope {
  std::vector<double> lo, hi;        // per column; meaningful where count > 0
  std::vector<std::uint32_t> count;  // samples in the column
  // The column's first and last samples in data order (their index and y):
  // the line through a time series enters and leaves the column there.
  std::vector<std::size_t> first, last;
  std::vector<double> first_y, last_y;
};

// The column of `x` (which must be in [x0, x1], x1 > x0).
int envelope_column(double x, double x0, double x1, int columns);

// The envelopes of the selected and of the excluded samples, in one pass.
// `selected` empty: all selected (the excluded envelope is then empty).
struct SelectionEnvelopes {
  Envelope selected, excluded;
};
SelectionEnvelopes column_envelopes(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<std::uint8_t>& selected, double x0, double x1,
                                    int columns);

}  // namespace rotavg::render::detail
