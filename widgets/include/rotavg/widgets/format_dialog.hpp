// Choose how a file is parsed: format, degrees and weights, with a preview of the
// file's first lines and of what the parser makes of them (or its error). For a
// MAT-file or .npz, also the variable of the rotations (io::list_arrays: name,
// shape, what it reads as), none chosen when several could be, and the weights
// by the name of a vector. For a text table, the columns that can group it
// (text or integer cells, not rotation columns: `--group-by`), any number checked.
#pragma once

#include <QDialog>
#include <QStringList>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"

class QBoxLayout;
class QComboBox;
class QCheckBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QPushButton;

namespace rotavg::widgets {

class FormatDialog : public QDialog {
  Q_OBJECT
 public:
  FormatDialog(const QString& path, const io::ReadOptions& options, QWidget* parent = nullptr);

  io::ReadOptions options() const;
  // The preview's verdict: empty when the first rows parse.
  QString preview_error() const { return error_; }

  // Human-readable name of a format id (e.g. "quaternion (w, x, y, z)").
  static QString describe(const std::string& format);
  // File > Open: a file dialog with open_filters(), starting in
  // open_start_folder(). The path (format auto); nothing when cancelled.
  static std::optional<std::pair<QString, io::ReadOptions>> ask_open_file(QWidget* parent);
  // The Open dialog's filters: everything readable (the first, the default),
  // markers, arrays, all files.
  static QStringList open_filters();
  // The last folder opened ("last_dir"), else the bundled samples' folder.
  static QString open_start_folder();
  // Load and Cancel at the foot of `layout` (accept, reject): the Load button.
  static QPushButton* add_load_buttons(QDialog* dialog, QBoxLayout* layout);

 private:
  void reparse();
  // What `o` makes of the file: its head for text, the whole file for binary ones.
  io::ReadResult parse_preview(const io::ReadOptions& o) const;
  void fill_weights(const std::string& current);
  void fill_variables(const std::string& current);
  void fill_group_by(const std::string& current);
  void update_load_button();

  QString path_;
  io::ReadOptions base_;
  std::string head_text_;  // the file's first lines, read once
  bool binary_ = false;    // a NUL in them: an array or C3D file
  QComboBox* format_;
  QCheckBox* degrees_;
  QComboBox* weights_;
  QComboBox* variable_ = nullptr;    // MAT-files and .npz only
  QListWidget* group_by_ = nullptr;  // text tables with a column that can group them
  std::vector<io::ArrayVariable> arrays_;
  QPushButton* load_ = nullptr;
  QPlainTextEdit* head_;
  QLabel* verdict_;
  QString error_;
};

}  // namespace rotavg::widgets
