// The Plot dock: one value per sample against time (the paper's Fig. 3,
// right: the pendulum angle about the reference method's axis), the series
// `rotavg plot` draws (render::sample_series), linked to the window's
// selection: the selected sample is marked, a click picks the nearest
// sample, a drag brushes a time range. Under it a time slider and Play move
// the current sample (the selection) through the set at the data's pace.
#pragma once

#include <QWidget>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/widgets/dataset.hpp"

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace rotavg::widgets {

class Playback;
class PlotView;

class PlotPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotPanel(QWidget* parent = nullptr);

  void set_dataset(std::shared_ptr<const Dataset> data);
  // The reference method (the highlighted methods row): the axis and the
  // residual the y choices name.
  void set_reference(const std::string& id);
  // The selected sample: the marker and the slider follow, nothing is emitted.
  void set_current(std::optional<std::size_t> index);
  // The samples averaged (one flag per sample; empty: all): the others are
  // drawn grey, as the view dims them and `rotavg plot --positive` greys them.
  void set_included(const std::vector<bool>& included);
  // While another file loads: the plot is hidden behind `text` ("" shows the
  // current set's plot again), so no old series stands beside a new cloud.
  void set_waiting(const QString& text);

  PlotView* view() const { return view_; }
  Playback* playback() const { return playback_; }
  QComboBox* y_choice() const { return y_; }  // objectName plot_y
  QComboBox* x_choice() const { return x_; }  // objectName plot_x
  QToolButton* play_button() const { return play_; }
  QSlider* slider() const { return slider_; }

  enum YChoice { Angle, AngleAbout, Residual };

 signals:
  // The user chose a sample here: a click in the plot, the slider, Play.
  void sample_chosen(std::size_t index);
  // A drag across the plot (x0 <= x1, in the x axis's unit: seconds or
  // index); `add`: with Shift (the range is added to the subset, not kept alone).
  void range_brushed(double x0, double x1, bool add);
  void brush_cleared();

 private:
  void rebuild();                    // the series of the current choices
  void update_y_labels();            // they name the reference method
  void show_rank(std::size_t rank);  // slider and label
  QWidget* build_player();

  std::shared_ptr<const Dataset> data_;
  std::vector<std::uint8_t> selected_;  // of the samples averaged; empty: all
  bool waiting_ = false;                // set_waiting: hidden while a file loads
  QString note_before_;                 // the note it covers
  std::string reference_ = "ri-rv";
  std::optional<std::size_t> current_;
  PlotView* view_;
  Playback* playback_;
  QComboBox *y_, *x_, *speed_;
  QLabel *note_, *time_label_;
  QSlider* slider_;
  QToolButton* play_;
};

}  // namespace rotavg::widgets
