#include "rotavg/widgets/frozen_column.hpp"

#include <QEvent>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>

namespace rotavg::widgets {

FrozenColumn::FrozenColumn(QTableView* table)
    : QObject(table), table_(table), frozen_(new QTableView(table)) {
  frozen_->setObjectName("frozen_column");
  frozen_->setModel(table->model());
  frozen_->setSelectionModel(table->selectionModel());
  frozen_->setFocusPolicy(Qt::NoFocus);
  frozen_->verticalHeader()->hide();
  frozen_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  frozen_->setSelectionBehavior(table->selectionBehavior());
  frozen_->setSelectionMode(table->selectionMode());
  frozen_->setEditTriggers(table->editTriggers());
  frozen_->setAlternatingRowColors(table->alternatingRowColors());
  frozen_->setWordWrap(false);
  frozen_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  frozen_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  frozen_->setVerticalScrollMode(table->verticalScrollMode());
  frozen_->verticalHeader()->setDefaultSectionSize(table->verticalHeader()->defaultSectionSize());
  frozen_->setStyleSheet("QTableView { border: none; }");
  for (int c = 1; c < table->model()->columnCount(); ++c) frozen_->setColumnHidden(c, true);
  table->viewport()->stackUnder(frozen_);
  connect(table->horizontalHeader(), &QHeaderView::sectionResized, this,
          [this](int section, int, int size) {
            if (section != 0) return;
            frozen_->setColumnWidth(0, size);
            place();
          });
  connect(table->verticalHeader(), &QHeaderView::sectionResized, frozen_,
          [this](int row, int, int size) { frozen_->setRowHeight(row, size); });
  connect(frozen_->verticalScrollBar(), &QAbstractSlider::valueChanged, table->verticalScrollBar(),
          &QAbstractSlider::setValue);
  connect(table->verticalScrollBar(), &QAbstractSlider::valueChanged, frozen_->verticalScrollBar(),
          &QAbstractSlider::setValue);
  table->installEventFilter(this);
  frozen_->setColumnWidth(0, table->columnWidth(0));
  place();
  frozen_->show();
}

bool FrozenColumn::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
    place();
  return QObject::eventFilter(watched, event);
}

void FrozenColumn::place() {
  const int f = table_->frameWidth();
  const int left = table_->verticalHeader()->isVisible() ? table_->verticalHeader()->width() : 0;
  frozen_->setGeometry(left + f, f, table_->columnWidth(0),
                       table_->viewport()->height() + table_->horizontalHeader()->height());
}

}  // namespace rotavg::widgets
