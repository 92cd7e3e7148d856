#include "rotavg/widgets/brushed_rows.hpp"

#include <QAbstractItemModel>
#include <QItemSelection>
#include <QItemSelectionModel>
#include <QTableView>
#include <algorithm>
#include <cstddef>

#include "rotavg/widgets/sample_model.hpp"

namespace rotavg::widgets {

QString highlight_brushed_rows(QTableView* table, const std::vector<double>& x, bool times,
                               double x0, double x1) {
  QAbstractItemModel* model = table->model();
  const auto* samples = qobject_cast<const SampleModel*>(model);  // maybe sorted
  const int columns = model->columnCount();
  std::size_t count = 0, first = 0, last = 0;
  double t0 = 0, t1 = 0;
  std::vector<int> in_rows;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= x0 && x[i] <= x1)) continue;
    in_rows.push_back(samples ? samples->row_of(i) : int(i));
    if (count++ == 0) {
      first = i;
      t0 = t1 = x[i];
    }
    last = i;
    t0 = std::min(t0, x[i]);
    t1 = std::max(t1, x[i]);
  }
  // One selection range per run of consecutive rows (one for a time series in its order).
  std::sort(in_rows.begin(), in_rows.end());
  QItemSelection rows;
  for (std::size_t k = 0; k < in_rows.size();) {
    std::size_t end = k + 1;
    while (end < in_rows.size() && in_rows[end] == in_rows[end - 1] + 1) ++end;
    rows.select(model->index(in_rows[k], 0), model->index(in_rows[end - 1], columns - 1));
    k = end;
  }
  table->selectionModel()->select(rows, QItemSelectionModel::ClearAndSelect);
  if (count == 0)
    return QObject::tr("No sample in the brushed range (Escape in the plot clears it).");
  QString text = QObject::tr("samples %1–%2").arg(first).arg(last);
  if (count != last - first + 1) text += QObject::tr(" (%1 of them)").arg(count);
  if (times) text += QObject::tr(" (t %1–%2 s)").arg(t0, 0, 'f', 3).arg(t1, 0, 'f', 3);
  return text + QObject::tr(" brushed; Escape in the plot clears it.");
}

std::vector<bool> brushed_subset(const std::vector<bool>& now, const std::vector<double>& x,
                                 double x0, double x1, bool add, std::size_t& in_range) {
  std::vector<bool> mask(now.size());
  in_range = 0;
  for (std::size_t i = 0; i < x.size() && i < now.size(); ++i) {
    const bool in = x[i] >= x0 && x[i] <= x1;
    in_range += in;
    mask[i] = add ? now[i] || in : now[i] && in;
  }
  return mask;
}

QString brushed_status(bool add, std::size_t kept) {
  return add ? QObject::tr(" Added to the subset: %1 averaged (Edit ▸ Undo to go back).").arg(kept)
             : QObject::tr(
                   " Averaging the %1 of them in the subset (a drag narrows the subset, "
                   "Shift-drag adds to it; Edit ▸ Undo to go back).")
                   .arg(kept);
}

}  // namespace rotavg::widgets
