// The plot panel's chart on screen: a render::LivePlot in a VtkView (the
// same GL embedding as the 3-D view). The mouse does not pan or zoom: a
// click picks the nearest sample, a drag across the plot brushes an x range
// (a band), Escape clears the band. Resizing lays the plot out again before
// the next frame; a marker or band change only redraws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "rotavg/render/live_plot.hpp"
#include "rotavg/widgets/vtk_view.hpp"

namespace rotavg::widgets {

class PlotView : public VtkView {
  Q_OBJECT
 public:
  explicit PlotView(QWidget* parent = nullptr);

  const render::LivePlot& plot() const { return plot_; }
  // Shows `series`, or an empty chart; throws std::invalid_argument as
  // render_plot (the chart is then empty). Clears the band.
  void set_series(std::optional<render::PlotSeries> series);
  void set_marker(std::optional<std::size_t> sample);
  // Which samples are averaged (one flag each; empty: all): the others are
  // drawn grey, as `rotavg plot` draws a selection. Keeps the band.
  void set_selected(std::vector<std::uint8_t> selected);
  std::optional<std::pair<double, double>> brush() const { return brush_; }
  // Removes the band (and says so, when there was one).
  void clear_brush();
  // Removes the band without a word (the subset it made was undone).
  void drop_brush();

  // Widget (logical) position of a sample's drawn point, for tests and tools.
  std::optional<QPointF> sample_position(std::size_t index) const;
  // Widget (logical) x of a value on the x axis.
  double position_of_x(double x) const;

 signals:
  void sample_clicked(std::size_t index);
  // x0 <= x1, in the x axis's unit; `add`: Shift was held (add the range to the subset).
  void range_brushed(double x0, double x1, bool add);
  void brush_cleared();

 protected:
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  QSize device_pixels() const;
  void set_band(std::optional<std::pair<double, double>> range);

  render::LivePlot plot_;
  bool stale_layout_ = false;
  std::optional<QPoint> press_;  // display position of a left press in the plot area
  bool dragging_ = false;
  std::optional<std::pair<double, double>> brush_;
};

}  // namespace rotavg::widgets
