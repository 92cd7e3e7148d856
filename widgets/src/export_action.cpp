#include "rotavg/widgets/export_action.hpp"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>

namespace rotavg::widgets {

ExportAction::ExportAction(const QString& title, QWidget* window)
    : QObject(window), window_(window), title_(title), action_(new QAction(this)) {
  connect(action_, &QAction::triggered, this, [this] {
    if (data_)
      run();
    else
      emit failed(title_, tr("Open a data set first."));
  });
}

QString ExportAction::ask_save_path(const QString& dialog_title, const QString& file_name,
                                    const std::vector<SaveFilter>& filters) const {
  QStringList texts;
  for (const SaveFilter& f : filters) texts << f.description + " (*." + f.suffix + ")";
  QSettings s;
  QString selected;
  QString path = QFileDialog::getSaveFileName(
      window_, dialog_title,
      QDir(s.value("last_export_dir", QDir::homePath()).toString()).filePath(file_name),
      texts.join(";;"), &selected);
  if (path.isEmpty()) return {};
  s.setValue("last_export_dir", QFileInfo(path).path());
  if (QFileInfo(path).suffix().isEmpty() && !filters.empty()) {
    const int k = int(texts.indexOf(selected));
    path += "." + filters[std::size_t(k >= 0 ? k : 0)].suffix;
  }
  return path;
}

QString ExportAction::data_base_name() const {
  return data_ ? QFileInfo(QString::fromStdString(data_->input.path)).completeBaseName()
               : QString();
}

}  // namespace rotavg::widgets
