// The Open and Save dialogs of the window, made safe for any folder: listing
// a folder never opens a file in it. Qt's own file icon provider asks
// QMimeDatabase for every file's type, which reads the file's head when its
// name does not decide (on the GUI thread, from QFileSystemModel); a file
// whose read blocks, such as /proc/kmsg, then hangs the window for good.
#pragma once

#include <QAbstractFileIconProvider>
#include <QString>

class QFileDialog;
class QWidget;

namespace rotavg::widgets {

// Icons and type names from the file name and stat() alone (no content).
class NameOnlyIconProvider : public QAbstractFileIconProvider {
 public:
  QIcon icon(IconType type) const override;
  QIcon icon(const QFileInfo& info) const override;
  QString type(const QFileInfo& info) const override;
};

// A file dialog of the window: Qt's widget dialog (a platform dialog would
// bring its own sniffing), with NameOnlyIconProvider. Not yet shown.
QFileDialog* make_file_dialog(QWidget* parent, const QString& title, const QString& start);

}  // namespace rotavg::widgets
