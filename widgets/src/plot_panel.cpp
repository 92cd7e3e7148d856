#include "rotavg/widgets/plot_panel.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotavg/render/sample_series.hpp"
#include "rotavg/widgets/playback.hpp"
#include "rotavg/widgets/plot_view.hpp"

namespace rotavg::widgets {
namespace {

constexpr double kSpeeds[] = {0.1, 0.25, 0.5, 1, 2, 5, 10};

}  // namespace

PlotPanel::PlotPanel(QWidget* parent)
    : QWidget(parent), view_(new PlotView(this)), playback_(new Playback(this)) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  v->setSpacing(3);
  y_ = new QComboBox(this);
  y_->setObjectName("plot_y");
  y_->addItems({tr("rotation angle"), QString(), QString()});
  y_->setCurrentIndex(AngleAbout);  // the paper's Fig. 3 (right)
  y_->setToolTip(tr("What is plotted for each sample, in degrees (rotavg plot --y)"));
  x_ = new QComboBox(this);
  x_->setObjectName("plot_x");
  x_->addItems({tr("time"), tr("index")});
  x_->setToolTip(tr("Against each sample's time, or its index (rotavg plot --x)"));
  // Narrow when the dock is: the window's minimum width is not the choices'.
  y_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  y_->setMinimumWidth(fontMetrics().horizontalAdvance("angle about") + 30);
  x_->setMinimumWidth(fontMetrics().horizontalAdvance("index") + 30);
  note_ = new QLabel(this);
  note_->setObjectName("plot_note");
  // A long file name wraps or is cut, never widens the window.
  note_->setWordWrap(true);
  note_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  note_->setMinimumWidth(1);
  note_->setStyleSheet("color:#9a6700");
  note_->hide();
  v->addWidget(note_);
  v->addWidget(view_, 1);
  // One row of controls under the chart: a short dock keeps its height for the plot.
  QWidget* row = build_player();
  auto* h = static_cast<QHBoxLayout*>(row->layout());
  h->addSpacing(8);
  h->addWidget(y_);
  h->addWidget(new QLabel(tr("vs"), this));
  h->addWidget(x_);
  v->addWidget(row);
  update_y_labels();
  setMinimumHeight(180);

  connect(y_, &QComboBox::currentIndexChanged, this, &PlotPanel::rebuild);
  connect(x_, &QComboBox::currentIndexChanged, this, &PlotPanel::rebuild);
  connect(view_, &PlotView::sample_clicked, this, &PlotPanel::sample_chosen);
  connect(view_, &PlotView::range_brushed, this, &PlotPanel::range_brushed);
  connect(view_, &PlotView::brush_cleared, this, &PlotPanel::brush_cleared);
}

QWidget* PlotPanel::build_player() {
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  play_ = new QToolButton(row);
  play_->setObjectName("plot_play");
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play: the current sample moves through the set at the data's pace"));
  slider_ = new QSlider(Qt::Horizontal, row);
  slider_->setObjectName("plot_slider");
  slider_->setRange(0, 0);
  slider_->setToolTip(tr("The current sample, in time order"));
  speed_ = new QComboBox(row);
  for (const double s : kSpeeds) speed_->addItem(QString("×%1").arg(s), s);
  speed_->setMinimumWidth(fontMetrics().horizontalAdvance("×10") + 30);
  speed_->setCurrentIndex(3);  // x1: real time
  speed_->setToolTip(tr("Playing speed: ×1 is real time (a set without times plays in %1 s)")
                         .arg(Playback::kIndexSeconds));
  time_label_ = new QLabel(row);
  h->addWidget(play_);
  h->addWidget(slider_, 1);
  h->addWidget(time_label_);
  h->addWidget(speed_);

  connect(play_, &QToolButton::clicked, this,
          [this] { playback_->playing() ? playback_->pause() : playback_->play(); });
  connect(playback_, &Playback::playing_changed, this, [this](bool playing) {
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  connect(playback_, &Playback::rank_changed, this, [this](std::size_t rank) {
    show_rank(rank);
    emit sample_chosen(playback_->sample_at(rank));
  });
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int i) { playback_->set_speed(speed_->itemData(i).toDouble()); });
  // The slider only moves the marker: the plotted data stays.
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (playback_->size() == 0) return;
    playback_->set_rank(std::size_t(value));
    show_rank(std::size_t(value));
    emit sample_chosen(playback_->sample_at(std::size_t(value)));
  });
  return row;
}

void PlotPanel::update_y_labels() {
  const QString id = QString::fromStdString(reference_);
  y_->setItemText(AngleAbout, tr("angle about the %1 axis").arg(id));
  y_->setItemText(Residual, tr("distance to the %1 average").arg(id));
}

void PlotPanel::set_dataset(std::shared_ptr<const Dataset> data) {
  data_ = std::move(data);
  current_.reset();   // a new set: nothing selected yet
  selected_.clear();  // and all of it averaged
  const bool times = data_ && !data_->input.set.times.empty();
  // A narrow dock cuts the label rather than widening the window.
  const std::size_t n = data_ ? data_->input.set.size() : 0;
  const int label = fontMetrics().horizontalAdvance(
      times ? QString("t %1 s · #%2").arg(data_->input.set.time(n - 1), 0, 'f', 3).arg(n)
            : QString("#%1").arg(n));
  time_label_->setMinimumWidth(std::min(label, 60));  // digits are of equal width
  {
    QSignalBlocker quiet(x_);
    // Time when the set has times (else index, and "time" says it is absent).
    x_->setItemText(0, times ? tr("time") : tr("time (none: index)"));
    x_->setCurrentIndex(times ? 0 : 1);
  }
  rebuild();
}

void PlotPanel::set_reference(const std::string& id) {
  if (id.empty() || id == reference_) return;
  reference_ = id;
  update_y_labels();
  if (y_->currentIndex() != Angle) rebuild();
}

void PlotPanel::rebuild() {
  note_->clear();
  note_->hide();
  if (!data_ || data_->input.set.size() == 0) {
    view_->set_series(std::nullopt);
    playback_->set_samples({}, false);
    slider_->setRange(0, 0);
    return;
  }
  const RotationSet& set = data_->input.set;
  render::SeriesY y;
  const MethodResult* m = data_->result(reference_);
  if (y_->currentIndex() != Angle) {
    y.kind = y_->currentIndex() == AngleAbout ? render::SeriesY::Kind::angle_about
                                              : render::SeriesY::Kind::residual;
    y.method = m && m->status != Status::failed ? m : nullptr;
  }
  const bool times = x_->currentIndex() == 0 && !set.times.empty();
  std::optional<render::PlotSeries> series;
  try {
    if (y.kind != render::SeriesY::Kind::angle && !y.method)
      throw std::invalid_argument("the " + reference_ + " average failed");
    series = render::sample_series(set, times ? render::SeriesX::time : render::SeriesX::index, y);
    // The choice above names the quantity in full; the axis title is short
    // enough for a dock's height.
    series->y_label = y.kind == render::SeriesY::Kind::residual ? "distance (°)" : "angle (°)";
    series->selected = selected_;
    view_->set_series(series);
  } catch (const std::invalid_argument& e) {
    note_->setText(tr("Nothing to plot: %1").arg(QString::fromStdString(e.what())));
    note_->show();
    view_->set_series(std::nullopt);
    series = render::sample_series(set, times ? render::SeriesX::time : render::SeriesX::index,
                                   render::SeriesY{});
  }
  playback_->set_samples(std::move(series->x), times);
  {
    QSignalBlocker quiet(slider_);
    slider_->setRange(0, int(set.size()) - 1);
  }
  set_current(current_);
}

void PlotPanel::set_included(const std::vector<bool>& included) {
  const bool all = std::all_of(included.begin(), included.end(), [](bool b) { return b; });
  std::vector<std::uint8_t> selected;
  if (!all) selected.assign(included.begin(), included.end());
  if (data_ && !selected.empty() && selected.size() != data_->input.set.size()) return;
  selected_ = std::move(selected);
  view_->set_selected(selected_);
}

void PlotPanel::set_waiting(const QString& text) {
  if (text.isEmpty()) {  // the series the view still holds, and its note
    if (!waiting_) return;
    waiting_ = false;
    note_->setText(note_before_);
    note_->setVisible(!note_before_.isEmpty());
    view_->show();
    return;
  }
  if (!waiting_) note_before_ = note_->isVisibleTo(this) ? note_->text() : QString();
  waiting_ = true;
  note_->setText(text);
  note_->show();
  view_->hide();
}

void PlotPanel::set_current(std::optional<std::size_t> index) {
  if (index && *index >= playback_->size()) index.reset();
  current_ = index;
  view_->set_marker(index);
  if (index) playback_->set_rank(playback_->rank_of(*index));
  show_rank(playback_->rank());
}

void PlotPanel::show_rank(std::size_t rank) {
  if (playback_->size() == 0) {
    time_label_->clear();
    return;
  }
  {
    QSignalBlocker quiet(slider_);
    slider_->setValue(int(rank));
  }
  const std::size_t i = playback_->sample_at(rank);
  const bool times = x_->currentIndex() == 0 && data_ && !data_->input.set.times.empty();
  time_label_->setText(times ? tr("t %1 s · #%2").arg(playback_->x_at(rank), 0, 'f', 3).arg(i)
                             : tr("#%1").arg(i));
}

}  // namespace rotavg::widgets
