#include "rotavg/widgets/methods_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QScrollArea>
#include <QScrollBar>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/frozen_column.hpp"
#include "rotavg/widgets/table_copy.hpp"

namespace rotavg::widgets {

namespace {

QIcon swatch(const std::string& id) {
  const render::Rgb c = render::method_color(id);
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(60, 60, 60), 1));
  p.setBrush(QColor::fromRgbF(float(c.r), float(c.g), float(c.b)));
  p.drawRoundedRect(QRectF(0.5, 0.5, 13, 13), 3, 3);
  return QIcon(pm);
}

// Fixed decimals without "-0.0000" for values that round to zero.
QString fixed(double v, int decimals) {
  const QString t = QString::number(v, 'f', decimals);
  bool nonzero = false;
  for (QChar c : t) nonzero = nonzero || (c >= '1' && c <= '9');
  return nonzero ? t : QString::number(0.0, 'f', decimals);
}

// Sorts by its number (kSortRole), not its text; a cell without one (text, "—")
// after every number, and such cells by their text.
class NumberItem : public QTableWidgetItem {
 public:
  using QTableWidgetItem::QTableWidgetItem;
  bool operator<(const QTableWidgetItem& other) const override {
    const QVariant a = data(kSortRole), b = other.data(kSortRole);
    // Qt reverses the order for a descending sort: no number stays last either way.
    const bool up = !tableWidget() ||
                    tableWidget()->horizontalHeader()->sortIndicatorOrder() == Qt::AscendingOrder;
    if (a.isValid() != b.isValid()) return a.isValid() == up;
    if (!a.isValid()) return text() < other.text();
    return a.toDouble() < b.toDouble();
  }
};

QTableWidgetItem* number_item(const QString& text) {
  auto* it = new NumberItem(text);
  bool number = false;
  const double v = text.toDouble(&number);
  if (number) it->setData(kSortRole, v);
  it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return it;
}

// `shown`, copied (Edit > Copy) as `full` at 17 significant digits.
QTableWidgetItem* number_item(const QString& shown, std::initializer_list<double> full) {
  QTableWidgetItem* it = number_item(shown);
  QStringList parts;
  for (double v : full) parts << QString::number(v, 'g', 17);
  it->setData(kFullPrecisionRole, parts.join(' '));
  if (full.size() > 0) it->setData(kSortRole, *full.begin());
  return it;
}

// Columns that fit their contents re-measure every cell at each setItem: filling
// the table so took 40 ms (0.3 s under ASan, twice per data set) on the GUI
// thread. They are measured once, when the guard ends; guards nest.
class FitColumnsOnce {
 public:
  explicit FitColumnsOnce(QHeaderView* h)
      : h_(h), fitting_(h->sectionResizeMode(0) == QHeaderView::ResizeToContents) {
    if (fitting_) h_->setSectionResizeMode(QHeaderView::Fixed);
  }
  ~FitColumnsOnce() {
    if (fitting_) h_->setSectionResizeMode(QHeaderView::ResizeToContents);
  }
  FitColumnsOnce(const FitColumnsOnce&) = delete;
  FitColumnsOnce& operator=(const FitColumnsOnce&) = delete;

 private:
  QHeaderView* h_;
  bool fitting_;
};

// setItem in a sorted QTableWidget moves rows while they are filled: sorting
// is off while the guard lives, and sorts again (by the header's column) after.
class PauseSorting {
 public:
  explicit PauseSorting(QTableWidget* t) : t_(t), on_(t->isSortingEnabled()) {
    t_->setSortingEnabled(false);
  }
  ~PauseSorting() { t_->setSortingEnabled(on_); }
  PauseSorting(const PauseSorting&) = delete;
  PauseSorting& operator=(const PauseSorting&) = delete;

 private:
  QTableWidget* t_;
  bool on_;
};

// A failed method's reason spans the number columns (kFailedRole on its cell).
constexpr int kFailedRole = Qt::UserRole + 1;
}  // namespace

int MethodsPanel::row_of(const std::string& id) {
  const auto& cat = method_catalog();
  for (std::size_t i = 0; i < cat.size(); ++i)
    if (cat[i].id == id) return int(i);
  return -1;
}

int MethodsPanel::row_now(const std::string& id) const {
  for (int r = 0; r < table_->rowCount(); ++r)
    if (table_->item(r, Method)->data(Qt::UserRole).toString().toStdString() == id) return r;
  return -1;
}

void MethodsPanel::place_spans() {
  table_->clearSpans();
  for (int r = 0; r < table_->rowCount(); ++r)
    if (const QTableWidgetItem* it = table_->item(r, AngleDeg);
        it && it->data(kFailedRole).toBool())
      table_->setSpan(r, AngleDeg, 1, Count - AngleDeg);
}

MethodsPanel::MethodsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  table_ = new QTableWidget(int(method_catalog().size()), Count, this);
  table_->setHorizontalHeaderLabels({tr("method"), tr("status"), tr("angle (°)"), tr("± (°)"),
                                     tr("angle (rad)"), tr("axis"), tr("axis ± (°)"), tr("RMS (°)"),
                                     tr("max (°)"), tr("iter."), tr("ms"), tr("to hinge (°)")});
  table_->horizontalHeaderItem(ConfidenceDeg)
      ->setToolTip(tr("Largest semi-axis of the average's confidence region (the error in the "
                      "tangent space at the average), degrees"));
  table_->horizontalHeaderItem(AxisConeDeg)
      ->setToolTip(tr("Half-angle of the cone of the axis direction at the confidence level "
                      "(180: the region holds the identity, no axis is excluded)"));
  table_->horizontalHeaderItem(HingeDeg)->setToolTip(
      tr("Angle between the lines of the method's axis and the hinge-axis fit (tick hinge-axis "
         "to draw it)"));
  table_->horizontalHeaderItem(RmsDeg)->setToolTip(
      tr("Residual RMS: geodesic angles to the samples"));
  table_->horizontalHeaderItem(MaxDeg)->setToolTip(tr("Largest residual (geodesic angle)"));
  table_->horizontalHeaderItem(Iterations)->setToolTip(tr("Iterations of the solver"));
  table_->horizontalHeaderItem(TimeMs)->setToolTip(
      tr("Time of the algorithm proper, milliseconds"));
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 5);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  const auto& cat = method_catalog();
  for (std::size_t i = 0; i < cat.size(); ++i) {
    auto* it = new QTableWidgetItem(swatch(cat[i].id), QString::fromStdString(cat[i].id));
    it->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
    // An axis fit is drawn when asked for, as the command line's "all" leaves it out.
    it->setCheckState(cat[i].axis_only ? Qt::Unchecked : Qt::Checked);
    it->setData(Qt::UserRole, QString::fromStdString(cat[i].id));
    it->setToolTip(
        QString::fromStdString(cat[i].name + " (" + cat[i].equation + ")\n" + cat[i].summary));
    table_->setItem(int(i), Method, it);
  }
  add_copy_action(table_, "copy_methods");
  // A click on a number column's header sorts by its numbers (the catalogue
  // order until then); the frozen method column stays where it is.
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->setSortIndicatorClearable(true);
  connect(table_->model(), &QAbstractItemModel::layoutChanged, this, &MethodsPanel::place_spans);
  new FrozenColumn(table_);  // the names stay in view while the numbers scroll
  // Three rows at least; every row where there is room (sizeHint); the caveats
  // scroll below it.
  table_->setMinimumHeight(rows_height(3));
  table_->installEventFilter(this);  // the note follows the table's height
  layout->addWidget(table_, 1);
  caveats_ = new QLabel;
  caveats_->setObjectName("caveats");
  caveats_->setWordWrap(true);
  caveats_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  caveats_->setStyleSheet("color: rgb(150, 80, 0);");
  caveats_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  caveat_area_ = new QScrollArea(this);
  caveat_area_->setWidget(caveats_);
  caveat_area_->setWidgetResizable(true);
  caveat_area_->setFrameShape(QFrame::NoFrame);
  caveat_area_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  caveat_area_->setFixedHeight(caveats_->fontMetrics().lineSpacing() * 3 + 4);  // it scrolls
  caveat_area_->hide();
  layout->addWidget(caveat_area_);
  auto* regions_row = new QHBoxLayout;
  regions_ = new QCheckBox(tr("Confidence regions at"), this);
  regions_->setObjectName("confidence_regions");
  regions_->setToolTip(
      tr("Each average's asymptotic confidence region, drawn around its "
         "marker, and the cone of its axis (rotavg average --confidence)"));
  level_ = new QDoubleSpinBox(this);
  level_->setObjectName("confidence_level");
  level_->setRange(0.5, 0.999);
  level_->setDecimals(3);
  level_->setSingleStep(0.01);
  level_->setValue(0.95);
  level_->setEnabled(false);
  regions_row->addWidget(regions_);
  regions_row->addWidget(level_);
  regions_row->addStretch(1);
  layout->addLayout(regions_row);
  connect(regions_, &QCheckBox::toggled, this, [this](bool on) {
    level_->setEnabled(on);
    emit confidence_changed();
  });
  connect(level_, &QDoubleSpinBox::editingFinished, this, [this] {
    if (regions_->isChecked()) emit confidence_changed();
  });
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setStyleSheet("color: palette(mid);");
  layout->addWidget(note_);
  clear_results(tr("No data set loaded."));
  table_->setColumnHidden(ConfidenceDeg, true);
  table_->setColumnHidden(AxisConeDeg, true);

  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* it) {
    if (!updating_ && it->column() == Method) emit shown_changed();
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this,
          [this] { emit current_changed(current()); });
}

void MethodsPanel::clear_results(const QString& why) {
  const FitColumnsOnce fit(table_->horizontalHeader());
  const PauseSorting pause(table_);
  updating_ = true;
  table_->clearSpans();
  for (int r = 0; r < table_->rowCount(); ++r)
    for (int c = Status; c < Count; ++c) table_->setItem(r, c, number_item("—"));
  updating_ = false;
  caveats_->clear();
  caveat_area_->hide();
  note_->setText(why);
}

int MethodsPanel::rows_height(int rows) const {
  const QHeaderView* v = table_->verticalHeader();
  const int body = rows < 0 ? v->length() : rows * v->defaultSectionSize();
  // With room for a horizontal scroll bar: a narrow panel scrolls sideways.
  return table_->horizontalHeader()->sizeHint().height() + body + 2 * table_->frameWidth() +
         table_->horizontalScrollBar()->sizeHint().height() + 2;
}

QSize MethodsPanel::sizeHint() const {
  QSize s = QWidget::sizeHint();
  s.rheight() += std::max(0, rows_height() - table_->sizeHint().height());
  if (note_->isHidden()) s.rheight() += note_->sizeHint().height() + layout()->spacing();
  // Room for the caveats, which come with a data set.
  if (caveat_area_->isHidden()) s.rheight() += caveat_area_->maximumHeight() + layout()->spacing();
  return s;
}

bool MethodsPanel::eventFilter(QObject* watched, QEvent* e) {
  if (watched == table_ && e->type() == QEvent::Resize) fit_note();
  return QWidget::eventFilter(watched, e);
}

void MethodsPanel::fit_note() {
  // The note is help text: in a short panel the rows matter more. Hysteresis (it
  // shows again only when the rows fit with it) keeps it from flickering.
  const int spare = table_->height() - rows_height();
  const int note = note_->heightForWidth(width()) + layout()->spacing();
  if (!note_->isHidden() && spare < 0)
    note_->hide();
  else if (note_->isHidden() && spare >= note)
    note_->show();
}

QString MethodsPanel::caveats_text() const { return caveats_->text(); }

namespace {
// Each caveat once, with the methods it applies to: "rva, qaa: the mean is ...".
QString caveat_lines(const std::vector<MethodResult>& results) {
  std::vector<std::pair<std::string, std::string>> grouped;  // (caveat, ids)
  for (const MethodResult& m : results) {
    for (const std::string& w : m.warnings) {
      auto it =
          std::find_if(grouped.begin(), grouped.end(), [&](const auto& g) { return g.first == w; });
      if (it == grouped.end()) {
        grouped.emplace_back(w, m.id);
      } else {
        it->second += ", " + m.id;
      }
    }
  }
  QStringList lines;
  for (const auto& [caveat, ids] : grouped)
    lines << QString::fromUtf8("\u26A0 %1: %2")
                 .arg(QString::fromStdString(ids), QString::fromStdString(caveat));
  return lines.join('\n');
}
}  // namespace

void MethodsPanel::set_results(const std::vector<MethodResult>& results) {
  const FitColumnsOnce fit(table_->horizontalHeader());
  const PauseSorting pause(table_);
  updating_ = true;
  clear_results({});
  updating_ = true;
  for (const MethodResult& m : results) {
    const int r = row_now(m.id);
    if (r < 0) continue;
    const bool caveat = m.status != rotavg::Status::failed && !m.warnings.empty();
    auto* status =
        number_item(QString::fromUtf8(to_string(m.status)) + (caveat ? tr(", caveat") : QString()));
    status->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    if (m.status != rotavg::Status::ok) {
      status->setForeground(QColor(180, 40, 20));
    } else if (caveat) {
      status->setForeground(QColor(150, 80, 0));
    }
    if (caveat) status->setIcon(table_->style()->standardIcon(QStyle::SP_MessageBoxWarning));
    if (!m.message.empty()) status->setToolTip(QString::fromStdString(m.message));
    table_->setItem(r, Status, status);
    if (m.status == rotavg::Status::failed) {
      // The reason instead of numbers.
      auto* why = new NumberItem(QString::fromStdString(m.message));
      why->setData(kFailedRole, true);
      why->setToolTip(QString::fromStdString(m.message));
      why->setForeground(QColor(180, 40, 20));
      why->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
      table_->setItem(r, AngleDeg, why);
      table_->setSpan(r, AngleDeg, 1, Count - AngleDeg);
      continue;
    }
    // An axis-only result (hinge-axis) has an axis and no angle.
    const AxisAngle aa =
        m.axis_only ? AxisAngle{*m.axis_only, 0.0} : axis_angle_from_quat(m.rotation);
    table_->setItem(
        r, AngleDeg,
        (m.axis_only ? number_item("—")
                     : number_item(fixed(aa.angle * kDegPerRad, 4), {aa.angle * kDegPerRad})));
    table_->setItem(r, AngleRad,
                    (m.axis_only ? number_item("—") : number_item(fixed(aa.angle, 6), {aa.angle})));
    table_->setItem(r, Axis,
                    m.axis_undefined
                        ? number_item(QString("—"))
                        : number_item(QString("[%1, %2, %3]")
                                          .arg(fixed(aa.axis.x(), 4), fixed(aa.axis.y(), 4),
                                               fixed(aa.axis.z(), 4)),
                                      {aa.axis.x(), aa.axis.y(), aa.axis.z()}));
    if (m.confidence) {
      table_->setItem(r, ConfidenceDeg,
                      number_item(fixed(m.confidence->semi_axes(0) * kDegPerRad, 3)));
      table_->setItem(r, AxisConeDeg, number_item(fixed(m.confidence->axis_cone * kDegPerRad, 3)));
    }
    const std::optional<double> to_hinge = angle_to_hinge_axis(results, m);
    table_->setItem(
        r, HingeDeg,
        (to_hinge ? number_item(fixed(*to_hinge * kDegPerRad, 4), {*to_hinge * kDegPerRad})
                  : number_item("—")));
    table_->setItem(r, RmsDeg,
                    number_item(QString::number(m.residual.rms * kDegPerRad, 'f', 3),
                                {m.residual.rms * kDegPerRad}));
    table_->setItem(r, MaxDeg,
                    number_item(QString::number(m.residual.max * kDegPerRad, 'f', 3),
                                {m.residual.max * kDegPerRad}));
    table_->setItem(r, Iterations, number_item(QString::number(m.iterations)));
    table_->setItem(r, TimeMs, number_item(QString::number(m.time_ms, 'f', 2)));
    if (m.status == rotavg::Status::not_converged) {
      for (int c = AngleDeg; c < Count; ++c) table_->item(r, c)->setForeground(QColor(150, 110, 0));
    }
    if (!m.message.empty()) {
      for (int c = AngleDeg; c < Count; ++c)
        table_->item(r, c)->setToolTip(QString::fromStdString(m.message));
    }
  }
  updating_ = false;
  const bool regions = regions_->isChecked();
  table_->setColumnHidden(ConfidenceDeg, !regions);
  table_->setColumnHidden(AxisConeDeg, !regions);
  const QString caveats = caveat_lines(results);
  caveats_->setText(caveats);
  caveat_area_->setVisible(!caveats.isEmpty());
  note_->setText(
      tr("Angles and axes of the average rotations; residuals are geodesic angles "
         "to the samples (for hinge-axis, how far each sample moves the axis). Tick a method "
         "to draw its average and axis."));
}

std::optional<double> MethodsPanel::confidence_level() const {
  if (!regions_->isChecked()) return std::nullopt;
  return level_->value();
}

void MethodsPanel::set_confidence_level(std::optional<double> level) {
  if (level) level_->setValue(*level);
  if (regions_->isChecked() != level.has_value()) regions_->setChecked(level.has_value());
}

std::vector<std::string> MethodsPanel::shown() const {
  std::vector<std::string> ids;  // in the catalogue's order, however the table is sorted
  for (const MethodInfo& m : method_catalog())
    if (table_->item(row_now(m.id), Method)->checkState() == Qt::Checked) ids.push_back(m.id);
  return ids;
}

void MethodsPanel::set_shown(const std::vector<std::string>& ids) {
  updating_ = true;
  for (int r = 0; r < table_->rowCount(); ++r) {
    auto* it = table_->item(r, Method);
    const std::string id = it->data(Qt::UserRole).toString().toStdString();
    const bool on = std::find(ids.begin(), ids.end(), id) != ids.end();
    it->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
  updating_ = false;
  emit shown_changed();
}

std::string MethodsPanel::current() const {
  const auto rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return {};
  return table_->item(rows.first().row(), Method)->data(Qt::UserRole).toString().toStdString();
}

void MethodsPanel::set_current(const std::string& id) {
  const int r = row_now(id);
  if (r >= 0) table_->selectRow(r);
}

}  // namespace rotavg::widgets
