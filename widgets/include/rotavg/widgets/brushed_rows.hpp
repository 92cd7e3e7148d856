// A brushed range in the plot, in the sample table: the samples whose x lies
// in it are highlighted, and the status line says which (MainWindow makes
// them the active subset too).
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
