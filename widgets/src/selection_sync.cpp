#include "rotavg/widgets/selection_sync.hpp"

#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QTableView>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/sample_residual.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/scene_view.hpp"

namespace rotavg::widgets {

SelectionSync::SelectionSync(SceneView* view, QTableView* table, SampleModel* model,
                             QObject* parent)
    : QObject(parent), view_(view), table_(table), model_(model) {
  setObjectName("selection_sync");
  connect(view_, &SceneView::sample_picked, this, [this](std::size_t i) { select(i); });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& cur) {
            if (syncing_) return;
            if (cur.isValid()) select(model_->sample_of(cur.row()));
          });
  // Escape in the view or the table clears the selection.
  view_->installEventFilter(this);
  table_->installEventFilter(this);
}

bool SelectionSync::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape && view_->selected()) {
    select(std::nullopt);
    return true;
  }
  return QObject::eventFilter(watched, event);
}

void SelectionSync::select(std::optional<std::size_t> index) {
  const auto data = model_->dataset();
  if (!data || (index && *index >= data->input.set.size())) index.reset();
  view_->set_selected(index);
  syncing_ = true;
  if (index) {
    const QModelIndex mi = model_->index(model_->row_of(*index), 0);
    table_->selectionModel()->setCurrentIndex(
        mi, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->scrollTo(mi);
  } else {
    table_->clearSelection();
  }
  syncing_ = false;
  emit selected_changed(index);
  if (index)
    update_status();
  else if (data)  // said once, when it is cleared; other status text stays
    emit status_changed(tr("No sample selected: click a point or a row (Escape clears)."));
}

void SelectionSync::update_status() {
  const auto data = model_->dataset();
  const auto sel = view_->selected();
  if (!data || !sel) return;
  const auto& set = data->input.set;
  const std::size_t i = *sel;
  const AxisAngle aa = axis_angle_from_quat(set.rotations[i]);
  QString text = tr("Sample %1").arg(i);
  if (i < set.labels.size()) text += tr(" (%1)").arg(QString::fromStdString(set.labels[i]));
  text += tr(" · angle %1° · axis [%2, %3, %4] · residual:")
              .arg(aa.angle * kDegPerRad, 0, 'f', 3)
              .arg(aa.axis.x(), 0, 'f', 4)
              .arg(aa.axis.y(), 0, 'f', 4)
              .arg(aa.axis.z(), 0, 'f', 4);
  for (const MethodResult& m : model_->results()) {  // the active subset's averages
    if (m.status == rotavg::Status::failed) continue;
    text += QString(" %1 %2°")
                .arg(QString::fromStdString(m.id))
                .arg(sample_residual(m, set.rotations[i]) * kDegPerRad, 0, 'f', 3);
  }
  emit status_changed(text);
}

}  // namespace rotavg::widgets
