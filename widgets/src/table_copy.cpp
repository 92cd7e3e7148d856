#include "rotavg/widgets/table_copy.hpp"

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QKeyEvent>
#include <QTableView>
#include <map>
#include <set>

namespace rotavg::widgets {

QString selection_tsv(const QAbstractItemView& view) {
  const QAbstractItemModel* model = view.model();
  if (!model || !view.selectionModel()) return {};
  const auto* table = qobject_cast<const QTableView*>(&view);
  std::set<int> columns;
  std::map<int, std::map<int, QModelIndex>> rows;  // row -> column -> cell
  for (const QModelIndex& i : view.selectionModel()->selectedIndexes()) {
    if (table && table->isColumnHidden(i.column())) continue;
    columns.insert(i.column());
    rows[i.row()][i.column()] = i;
  }
  if (rows.empty()) return {};
  const auto clean = [](QString s) { return s.replace('\t', ' ').replace('\n', ' '); };
  QStringList lines, header;
  for (int c : columns) header << clean(model->headerData(c, Qt::Horizontal).toString());
  lines << header.join('\t');
  for (const auto& [row, cells] : rows) {
    QStringList line;
    for (int c : columns) {
      const auto it = cells.find(c);
      if (it == cells.end()) {
        line << QString();
        continue;
      }
      const QVariant full = it->second.data(kFullPrecisionRole);
      line << clean(full.isValid() ? full.toString() : it->second.data().toString());
    }
    lines << line.join('\t');
  }
  return lines.join('\n') + '\n';
}

namespace {
// Qt's item views take Ctrl+C themselves (the current cell's text, rounded):
// the key goes to the action instead.
class CopyKey : public QObject {
 public:
  CopyKey(QObject* parent, QAction* copy) : QObject(parent), copy_(copy) {}

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::KeyPress && event->type() != QEvent::ShortcutOverride)
      return QObject::eventFilter(watched, event);
    if (!static_cast<QKeyEvent*>(event)->matches(QKeySequence::Copy)) return false;
    if (event->type() == QEvent::KeyPress) copy_->trigger();
    event->accept();
    return true;
  }

 private:
  QAction* copy_;
};
}  // namespace

QAction* add_copy_action(QAbstractItemView* view, const char* name) {
  auto* copy = new QAction(QAbstractItemView::tr("&Copy"), view);
  copy->setObjectName(name);
  copy->setShortcut(QKeySequence::Copy);
  copy->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  copy->setToolTip(
      QAbstractItemView::tr("The selected rows as tab-separated text, full precision"));
  QObject::connect(copy, &QAction::triggered, view, [view] {
    const QString tsv = selection_tsv(*view);
    if (!tsv.isEmpty()) QApplication::clipboard()->setText(tsv);
  });
  view->addAction(copy);
  view->installEventFilter(new CopyKey(view, copy));
  view->setContextMenuPolicy(Qt::ActionsContextMenu);
  return copy;
}

}  // namespace rotavg::widgets
