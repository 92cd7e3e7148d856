// A brushed range in the plot, in the sample table: the samples whose x lies
// in it are highlighted, and the status line says which (MainWindow makes
// them the active subset too).
#pragma once

#include <QString>
#include <cstddef>
#include <vector>

class QTableView;

namespace rotavg::widgets {

// Highlights the rows whose `x` is in [x0, x1] (the current row stays) and
// returns the status text: "samples 120–480 (t 0.240–0.960 s) brushed", or
// that none is in the range. `times`: x are seconds, else indices.
QString highlight_brushed_rows(QTableView* table, const std::vector<double>& x, bool times,
                               double x0, double x1);

// The subset a brush over [x0, x1] makes of `now` (one flag per sample): the
// samples of `now` in the range, or with `add` (Shift) `now` and the range;
// `in_range` counts the samples in the range.
std::vector<bool> brushed_subset(const std::vector<bool>& now, const std::vector<double>& x,
                                 double x0, double x1, bool add, std::size_t& in_range);
// The status after such a brush kept `kept` samples.
QString brushed_status(bool add, std::size_t kept);

}  // namespace rotavg::widgets
