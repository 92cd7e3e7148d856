// One selected sample in three places: the highlight in the 3-D view, the row
// of the sample table and the status bar's line about it (angle, axis and the
// residual to every method). A click in the view or a row chosen in the table
// selects; select() does it from code; selected_changed tells the rest (the
// plot panel's marker).
#pragma once

#include <QObject>
#include <QString>
#include <optional>

class QTableView;

namespace rotavg::widgets {

class SampleModel;
class SceneView;

class SelectionSync : public QObject {
  Q_OBJECT
 public:
  SelectionSync(SceneView* view, QTableView* table, SampleModel* model, QObject* parent = nullptr);

  // An index past the data set (or none) clears the selection.
  void select(std::optional<std::size_t> index);
  // Says the status line again (e.g. after the residual method changed).
  void update_status();

 signals:
  void status_changed(const QString& text);
  // After every select(): the sample now selected, or none (the plot follows).
  void selected_changed(std::optional<std::size_t> index);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;  // Escape clears

 private:
  SceneView* view_;
  QTableView* table_;
  SampleModel* model_;
  bool syncing_ = false;
};

}  // namespace rotavg::widgets
