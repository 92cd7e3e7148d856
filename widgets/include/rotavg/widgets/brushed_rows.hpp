// What a brushed range in the plot does for now: the samples whose x lies in
// it are highlighted in the sample table, and the status line says which.
// (The active subset for averaging is built elsewhere and will take the
// plot's range_brushed signal instead.)
#pragma once

#include <QString>
#include <vector>

class QTableView;

namespace rotavg::widgets {

// Highlights the rows whose `x` is in [x0, x1] (the current row stays) and
// returns the status text: "samples 120–480 (t 0.240–0.960 s) brushed", or
// that none is in the range. `times`: x are seconds, else indices.
QString highlight_brushed_rows(QTableView* table, const std::vector<double>& x, bool times,
                               double x0, double x1);

}  // namespace rotavg::widgets
