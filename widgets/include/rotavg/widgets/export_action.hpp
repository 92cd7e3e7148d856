// What Export Figure and Export Results share: a menu action that needs a
// data set, one save dialog, and the outcome as signals (a status line, or an
// error for the window to show).
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "rotavg/widgets/dataset.hpp"

class QAction;
class QWidget;

namespace rotavg::widgets {

struct SaveFilter {
  QString description;  // e.g. "PNG image"
  QString suffix;       // e.g. "png"
};

class ExportAction : public QObject {
  Q_OBJECT
 public:
  QAction* action() const { return action_; }
  void set_dataset(std::shared_ptr<const Dataset> data) { data_ = std::move(data); }

 signals:
  void done(const QString& status);
  // `message` says what failed ("Could not write PATH."), `reason` why.
  void failed(const QString& title, const QString& message, const QString& reason);

 protected:
  // `title` names the errors (e.g. "Export Figure"); `window` parents the dialogs.
  ExportAction(const QString& title, QWidget* window);

  // Asks where to save, starting at `file_name` in the folder of the last
  // export ("last_export_dir"), with one filter per entry. A name without a
  // suffix gets the chosen filter's; the folder is remembered. "" when cancelled.
  QString ask_save_path(const QString& dialog_title, const QString& file_name,
                        const std::vector<SaveFilter>& filters) const;
  // The base name of the data set's file (for the suggested file name).
  QString data_base_name() const;
  const QString& title() const { return title_; }
  // Emits failed() for `path`, with `reason` (an exception's text; the path
  // it starts with is not repeated).
  void report_failure(const QString& path, QString reason);
  // Triggered with a data set loaded: ask, write, emit done or failed.
  virtual void run() = 0;

  QWidget* const window_;
  std::shared_ptr<const Dataset> data_;

 private:
  const QString title_;
  QAction* const action_;
};

}  // namespace rotavg::widgets
