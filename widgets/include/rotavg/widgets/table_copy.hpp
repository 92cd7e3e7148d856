// Edit > Copy for the window's tables: the selected rows or cells as TSV (a
// header line, then one line per row), each number at full precision (the
// model's kFullPrecisionRole, 17 significant digits) rather than as shown.
// The table's context menu has it too.
#pragma once

#include <QString>
#include <Qt>

class QAbstractItemView;
class QAction;

namespace rotavg::widgets {

// A cell's value for copying ("%.17g"), where the shown text is rounded.
constexpr int kFullPrecisionRole = Qt::UserRole + 100;
// A cell's value for sorting (a double: "10" after "9"; none: after every number).
constexpr int kSortRole = Qt::UserRole + 101;

// The selected cells of `view` as TSV: the columns any selected cell is in
// (hidden ones left out), their headers first.
QString selection_tsv(const QAbstractItemView& view);

// Adds "Copy" (Ctrl+C while the table has focus) to `view` and to its context
// menu; the action's object name is `name`.
QAction* add_copy_action(QAbstractItemView* view, const char* name);

}  // namespace rotavg::widgets
