// The first column of a table kept in view while the others scroll sideways
// (the methods table: the method names stay beside the "to hinge" column).
// A second view of the same model and selection, showing only column 0, over
// the table's left edge (as Qt's "Frozen Column" example).
#pragma once

#include <QObject>

class QTableView;

namespace rotavg::widgets {

class FrozenColumn : public QObject {
  Q_OBJECT
 public:
  // Freezes column 0 of `table`; owned by it.
  explicit FrozenColumn(QTableView* table);
  QTableView* view() const { return frozen_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void place();
  QTableView* table_;
  QTableView* frozen_;
};

}  // namespace rotavg::widgets
