#include "rotavg/widgets/export_action.hpp"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <memory>

#include "rotavg/widgets/file_dialogs.hpp"

namespace rotavg::widgets {

ExportAction::ExportAction(const QString& title, QWidget* window)
    : QObject(window), window_(window), title_(title), action_(new QAction(this)) {
  connect(action_, &QAction::triggered, this, [this] {
    if (data_)
      run();
    else
      emit failed(title_, tr("Open a data set first."), QString());
  });
}

QString ExportAction::ask_save_path(const QString& dialog_title, const QString& file_name,
                                    const std::vector<SaveFilter>& filters) const {
  QStringList texts;
  for (const SaveFilter& f : filters) texts << f.description + " (*." + f.suffix + ")";
  QSettings s;
  std::unique_ptr<QFileDialog> dlg(make_file_dialog(
      window_, dialog_title, s.value("last_export_dir", QDir::homePath()).toString()));
  dlg->setAcceptMode(QFileDialog::AcceptSave);
  dlg->setNameFilters(texts);
  dlg->selectFile(file_name);
  if (dlg->exec() != QDialog::Accepted || dlg->selectedFiles().isEmpty()) return {};
  QString path = dlg->selectedFiles().first();
  const QString selected = dlg->selectedNameFilter();
  if (path.isEmpty()) return {};
  s.setValue("last_export_dir", QFileInfo(path).path());
  if (QFileInfo(path).suffix().isEmpty() && !filters.empty()) {
    const int k = int(texts.indexOf(selected));
    path += "." + filters[std::size_t(k >= 0 ? k : 0)].suffix;
  }
  return path;
}

void ExportAction::report_failure(const QString& path, QString reason) {
  if (reason.startsWith(path + ": ")) reason = reason.mid(path.size() + 2);
  emit failed(title_, tr("Could not write %1.").arg(path), reason);
}

QString ExportAction::data_base_name() const {
  return data_ ? QFileInfo(QString::fromStdString(data_->input.path)).completeBaseName()
               : QString();
}

}  // namespace rotavg::widgets
