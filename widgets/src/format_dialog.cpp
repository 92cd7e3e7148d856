#include "rotavg/widgets/format_dialog.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>
#include <memory>

#include "rotavg/core/io/rotation_format.hpp"
#include "rotavg/widgets/file_dialogs.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/samples.hpp"

namespace rotavg::widgets {

namespace {
constexpr int kPreviewLines = 200;  // parsed for the verdict
constexpr int kShownLines = 14;     // shown as text
}  // namespace

QString FormatDialog::describe(const std::string& f) {
  if (f == "auto") return QObject::tr("auto-detect (header names or column count)");
  const std::optional<io::RotationFormat> format = io::parse_rotation_format(f);
  if (!format) return QString::fromStdString(f);
  QStringList columns;
  for (const std::string& c : io::column_names(*format)) columns << QString::fromStdString(c);
  const QString list = columns.join(", ");
  switch (format->kind) {
    case io::RotationKind::matrix:
      return QObject::tr("rotation matrix (9 columns, row-major)");
    case io::RotationKind::quat:
      return QObject::tr("quaternion (%1)").arg(list);
    case io::RotationKind::rotvec:
      return QObject::tr("rotation vector (%1)").arg(list);
    case io::RotationKind::axis_angle:
      return QObject::tr("axis-angle (%1)").arg(list);
    case io::RotationKind::euler:
      break;
  }
  return QObject::tr("Euler angles %1 (%2)")
      .arg(QString::fromStdString(f.substr(6)),
           format->euler.intrinsic ? QObject::tr("intrinsic") : QObject::tr("extrinsic"));
}

QStringList FormatDialog::open_filters() {
  // Four entries, not one per format: the reader takes the format from the
  // file (or the format dialog asks), so the filter only narrows the list.
  const QString rotations = "*.csv *.tsv *.txt *.dat";
  const QString markers = "*.c3d *.trc";
  const QString arrays = "*.npy *.npz *.mat";
  return {tr("Rotations, markers and arrays (%1 %2 %3)").arg(rotations, markers, arrays),
          tr("Markers (%1 *.csv)").arg(markers), tr("Arrays (%1)").arg(arrays),
          tr("All files (*)")};
}

QString FormatDialog::open_start_folder() {
  const QString last = QSettings().value("last_dir").toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  return QFileInfo(sample_path("case1")).path();  // the bundled samples
}

std::optional<std::pair<QString, io::ReadOptions>> FormatDialog::ask_open_file(QWidget* parent) {
  std::unique_ptr<QFileDialog> dlg(
      make_file_dialog(parent, tr("Open rotations"), open_start_folder()));
  dlg->setFileMode(QFileDialog::ExistingFile);
  dlg->setNameFilters(open_filters());
  if (dlg->exec() != QDialog::Accepted || dlg->selectedFiles().isEmpty()) return std::nullopt;
  const QString path = dlg->selectedFiles().first();
  if (path.isEmpty()) return std::nullopt;
  QSettings().setValue("last_dir", QFileInfo(path).path());
  return std::make_pair(path, io::ReadOptions{});  // format auto: the reader asks when unsure
}

QPushButton* FormatDialog::add_load_buttons(QDialog* dialog, QBoxLayout* layout) {
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
  QPushButton* load = buttons->button(QDialogButtonBox::Ok);
  load->setText(tr("Load"));
  connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  layout->addWidget(buttons);
  return load;
}

FormatDialog::FormatDialog(const QString& path, const io::ReadOptions& options, QWidget* parent)
    : QDialog(parent), path_(path), base_(options) {
  setWindowTitle(tr("Format of %1").arg(path));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  format_ = new QComboBox(this);
  for (const std::string& f : io::supported_formats()) {
    format_->addItem(describe(f) + "  —  " + QString::fromStdString(f), QString::fromStdString(f));
  }
  format_->setCurrentIndex(std::max(0, format_->findData(QString::fromStdString(options.format))));
  degrees_ = new QCheckBox(tr("angles in degrees (Euler, axis-angle, rotation vector)"), this);
  degrees_->setObjectName("degrees");
  degrees_->setChecked(options.degrees);
  weights_ = new QComboBox(this);
  weights_->setObjectName("weights");
  weights_->setToolTip(tr("The column of sample weights, as `rotavg average --weights`"));
  form->addRow(tr("Format"), format_);
  form->addRow(QString(), degrees_);
  form->addRow(tr("Weights"), weights_);
  try {
    // A MAT-file or .npz names its arrays; a .npy has one, nothing to choose.
    if (const auto arrays = io::list_arrays(path.toStdString());
        arrays && !(arrays->size() == 1 && arrays->front().name == "array")) {
      arrays_ = *arrays;
      variable_ = new QComboBox(this);
      variable_->setObjectName("variable");
      variable_->setToolTip(
          tr("The array of the rotations, as `rotavg average --variable`; an Nx4 one needs the "
             "quaternion order (or axis-angle) chosen in Format"));
      form->insertRow(0, tr("Variable"), variable_);
    }
  } catch (const io::InputError&) {
    // The verdict below says what is wrong with the file.
  }
  layout->addLayout(form);

  layout->addWidget(new QLabel(tr("First lines of the file:"), this));
  head_ = new QPlainTextEdit(this);
  head_->setReadOnly(true);
  head_->setLineWrapMode(QPlainTextEdit::NoWrap);
  head_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  // The head is read once: the preview shows its first lines, every verdict parses all of it.
  const std::vector<std::string> lines = read_head(path.toStdString(), kPreviewLines);
  QString text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < std::size_t(kShownLines)) text += QString::fromUtf8(lines[i].c_str()) + "\n";
    head_text_ += lines[i] + "\n";
  }
  // NumPy, MATLAB and C3D files are binary: nothing to show as lines, and a
  // verdict needs the whole file (the array's shape, the parameter section).
  binary_ = head_text_.find('\0') != std::string::npos;
  if (binary_) {
    text =
        tr("A binary file (NumPy, MATLAB or C3D): no lines to show.\n"
           "Each choice above reads the whole file; the verdict below says what it holds.");
  }
  head_->setPlainText(text);
  head_->setMinimumSize(640, 220);
  layout->addWidget(head_);

  verdict_ = new QLabel(this);
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(verdict_);

  load_ = add_load_buttons(this, layout);

  if (variable_ != nullptr) {
    fill_variables(options.variable);
    connect(variable_, &QComboBox::currentIndexChanged, this, &FormatDialog::reparse);
  }
  fill_weights(options.weights_column);
  if (!binary_) fill_group_by(options.group_by);
  if (group_by_ != nullptr) {
    form->addRow(tr("Group by"), group_by_);
    connect(group_by_, &QListWidget::itemChanged, this, &FormatDialog::reparse);
  }
  connect(format_, &QComboBox::currentIndexChanged, this, &FormatDialog::reparse);
  connect(degrees_, &QCheckBox::toggled, this, &FormatDialog::reparse);
  connect(weights_, &QComboBox::currentIndexChanged, this, &FormatDialog::reparse);
  reparse();
}

void FormatDialog::fill_variables(const std::string& current) {
  std::vector<const io::ArrayVariable*> candidates;
  for (const io::ArrayVariable& a : arrays_) {
    if (a.rotations && a.refusal.empty()) candidates.push_back(&a);
  }
  // Several candidates and none asked for: the user picks; nothing is preselected.
  if (candidates.size() != 1 || !current.empty())
    variable_->addItem(tr("choose the variable of the rotations…"), QString());
  for (const io::ArrayVariable* a : candidates) {
    variable_->addItem(
        QString::fromStdString(a->name + "  —  " + a->shape_text + ", " + a->reads_as),
        QString::fromStdString(a->name));
  }
  const int k = variable_->findData(QString::fromStdString(current));
  if (k >= 0) {
    variable_->setCurrentIndex(k);
  } else if (!current.empty()) {  // a name the file lacks: the verdict says so
    variable_->addItem(QString::fromStdString(current), QString::fromStdString(current));
    variable_->setCurrentIndex(variable_->count() - 1);
  }
}

void FormatDialog::update_load_button() {
  // Load reads the chosen variable: with none chosen among several, nothing to load.
  load_->setEnabled(variable_ == nullptr || !variable_->currentData().toString().isEmpty() ||
                    error_.isEmpty());
}

void FormatDialog::fill_weights(const std::string& current) {
  // The header's names come from a parse that uses no weights at all.
  io::ReadOptions plain = base_;
  plain.format = format_->currentData().toString().toStdString();
  plain.weights_column = "none";
  std::vector<std::string> header;
  try {
    header = parse_preview(plain).header;
  } catch (const io::InputError&) {
    // The verdict below shows the error; only the two fixed choices are offered.
  }
  weights_->addItem(tr("automatic (a column named weight)"), QString());
  weights_->addItem(tr("none (unweighted)"), QString("none"));
  for (std::size_t i = 0; i < header.size(); ++i) {
    const QString name = QString::fromStdString(header[i]);
    weights_->addItem(tr("column %1: %2").arg(i + 1).arg(name), name);
  }
  for (const io::ArrayVariable& a : arrays_) {  // the vectors of a MAT-file or .npz, by name
    if (!a.vector || !a.refusal.empty()) continue;
    const QString name = QString::fromStdString(a.name);
    weights_->addItem(tr("%1 (%2 values)").arg(name, QString::fromStdString(a.shape_text)), name);
  }
  const int k = weights_->findData(QString::fromStdString(current));
  if (k >= 0) {
    weights_->setCurrentIndex(k);
  } else if (!current.empty()) {  // a column number, or a name this head lacks
    weights_->addItem(QString::fromStdString(current), QString::fromStdString(current));
    weights_->setCurrentIndex(weights_->count() - 1);
  }
}

void FormatDialog::fill_group_by(const std::string& current) {
  // A column groups the table when the reader takes it as --group-by (not a
  // rotation or weight column) and its cells in the head are text or integers.
  // The format chosen, else the first that parses the head (a table whose
  // format is to be chosen): the header and the keys do not depend on it.
  io::ReadOptions plain = base_;
  plain.group_by.clear();
  plain.group.clear();
  std::vector<std::string> formats{format_->currentData().toString().toStdString()};
  for (const std::string& f : io::supported_formats()) formats.push_back(f);
  std::vector<std::string> header;
  for (const std::string& f : formats) {
    plain.format = f;
    try {
      header = parse_preview(plain).header;
      break;
    } catch (const io::InputError&) {
      // the verdict says why; the next format may read it
    }
  }
  const QStringList chosen = QString::fromStdString(current).split(',', Qt::SkipEmptyParts);
  for (std::size_t i = 0; i < header.size() && i < 64; ++i) {
    io::ReadOptions o = plain;
    o.group_by = header[i];
    bool groups = false;
    try {
      const io::ReadResult r = parse_preview(o);
      groups = r.groups.has_value();
      for (std::size_t g = 0; groups && g < r.groups->size(); ++g) {
        const QString cell = QString::fromStdString(r.groups->keys[g].front());
        bool integer = false, number = false;
        cell.toLongLong(&integer);
        cell.toDouble(&number);
        groups = integer || !number;  // "3" or "knee", not "0.25"
      }
    } catch (const io::InputError&) {
    }
    if (!groups) continue;
    if (group_by_ == nullptr) {
      group_by_ = new QListWidget(this);
      group_by_->setObjectName("group_by");
      group_by_->setToolTip(
          tr("Average each group of rows with the same values in the checked columns, as "
             "`rotavg average --group-by` (the Groups panel lists them)"));
      group_by_->setMaximumHeight(90);
    }
    const QString name = QString::fromStdString(header[i]);
    auto* item = new QListWidgetItem(name, group_by_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(chosen.contains(name) ? Qt::Checked : Qt::Unchecked);
  }
}

io::ReadOptions FormatDialog::options() const {
  io::ReadOptions o = base_;
  o.format = format_->currentData().toString().toStdString();
  o.degrees = degrees_->isChecked();
  o.weights_column = weights_->currentData().toString().toStdString();
  if (variable_ != nullptr) o.variable = variable_->currentData().toString().toStdString();
  if (group_by_ != nullptr) {
    QStringList checked;
    for (int i = 0; i < group_by_->count(); ++i)
      if (group_by_->item(i)->checkState() == Qt::Checked) checked << group_by_->item(i)->text();
    o.group_by = checked.join(',').toStdString();
  }
  return o;
}

io::ReadResult FormatDialog::parse_preview(const io::ReadOptions& o) const {
  // Text: only the head, so the verdict is instant even for huge files.
  return binary_ ? io::read_rotations(path_.toStdString(), o)
                 : io::parse_rotations(head_text_, path_.toStdString(), o);
}

void FormatDialog::reparse() {
  try {
    const io::ReadResult r = parse_preview(options());
    error_.clear();
    verdict_->setStyleSheet("color: #1a7f37;");
    QString msg = (binary_ ? tr("The file reads as %1: %2 rotation(s).")
                           : tr("The first rows parse as %1: %2 rotation(s) in the preview."))
                      .arg(describe(r.format))
                      .arg(r.set.size());
    msg += r.set.weighted() ? tr(" Weighted by %1.").arg(QString::fromStdString(r.weights_column))
                            : tr(" Unweighted.");
    if (!r.warnings.empty()) msg += "\n" + QString::fromStdString(r.warnings.front());
    verdict_->setText(msg);
  } catch (const io::InputError& e) {
    error_ = QString::fromStdString(e.what());
    verdict_->setStyleSheet("color: #b42318;");
    verdict_->setText(error_);
  }
  update_load_button();
}

}  // namespace rotavg::widgets
