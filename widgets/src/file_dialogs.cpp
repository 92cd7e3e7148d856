#include "rotavg/widgets/file_dialogs.hpp"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeDatabase>
#include <QStyle>

namespace rotavg::widgets {

QIcon NameOnlyIconProvider::icon(IconType type) const {
  QStyle* style = QApplication::style();
  switch (type) {
    case Computer:
      return style->standardIcon(QStyle::SP_ComputerIcon);
    case Desktop:
      return style->standardIcon(QStyle::SP_DesktopIcon);
    case Trashcan:
      return style->standardIcon(QStyle::SP_TrashIcon);
    case Network:
      return style->standardIcon(QStyle::SP_DriveNetIcon);
    case Drive:
      return style->standardIcon(QStyle::SP_DriveHDIcon);
    case Folder:
      return style->standardIcon(QStyle::SP_DirIcon);
    case File:
      break;
  }
  return style->standardIcon(QStyle::SP_FileIcon);
}

QIcon NameOnlyIconProvider::icon(const QFileInfo& info) const {
  if (info.isRoot()) return icon(Drive);
  if (info.isDir()) return icon(Folder);
  return icon(File);
}

QString NameOnlyIconProvider::type(const QFileInfo& info) const {
  if (info.isRoot()) return QApplication::translate("NameOnlyIconProvider", "Drive");
  if (info.isDir()) return QApplication::translate("NameOnlyIconProvider", "Folder");
  if (!info.isFile()) return QApplication::translate("NameOnlyIconProvider", "Special file");
  // MatchExtension: the name's glob only, never the content.
  static const QMimeDatabase db;
  const QMimeType t = db.mimeTypeForFile(info.fileName(), QMimeDatabase::MatchExtension);
  return t.comment().isEmpty() ? t.name() : t.comment();
}

QFileDialog* make_file_dialog(QWidget* parent, const QString& title, const QString& start) {
  auto* dlg = new QFileDialog(parent, title, start);
  dlg->setOption(QFileDialog::DontUseNativeDialog);
  // FIFOs and devices too: the reader takes them as they arrive.
  dlg->setFilter(dlg->filter() | QDir::System);
  // One for all dialogs: it has no state, and outlives every dialog's model.
  static NameOnlyIconProvider provider;
  dlg->setIconProvider(&provider);
  return dlg;
}

}  // namespace rotavg::widgets
