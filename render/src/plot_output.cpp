// render_plot and export_plot: a PlotChart in the headless window of the 3-D
// figures, rendered once, read back or written.
#include <memory>
#include <string>

#include "offscreen_window.hpp"
#include "plot_chart.hpp"
#include "rotavg/render/plot.hpp"
#include "vtk_errors.hpp"

namespace rotavg::render {
namespace {

// The chart of `series` rendered once in a window of its own.
class PlotFrame {
 public:
  PlotFrame(const PlotSeries& series, const PlotOptions& options, detail::TextEncoding encoding)
      : window_(options.width, options.height, options.backend) {
    chart_.set_series(series, options.width, options.height, encoding);
    chart_.attach(window_.window());
    window_.window()->Render();
  }
  detail::OffscreenWindow& window() { return window_; }

 private:
  detail::OffscreenWindow window_;  // outlives the chart
  detail::PlotChart chart_;
};

detail::TextEncoding encoding_for(FigureFormat format) {
  switch (format) {
    case FigureFormat::pdf:
      return detail::TextEncoding::mac_roman;
    case FigureFormat::eps:
      return detail::TextEncoding::standard;
    default:
      return detail::TextEncoding::utf8;
  }
}

}  // namespace

Image render_plot(const PlotSeries& series, const PlotOptions& options) {
  detail::VtkErrorsThrow errors;
  PlotFrame frame(series, options, detail::TextEncoding::utf8);
  Image image = detail::to_image(frame.window().pixels(), options.width, options.height);
  errors.check();
  return image;
}

void export_plot(const PlotSeries& series, FigureFormat format, const PlotOptions& options,
                 const std::string& path) {
  detail::check_size(options.width, options.height);
  io::OutputFile out(path, std::string(".") + extension(format));  // removes its file on error
  {
    detail::VtkErrorsThrow errors;
    PlotFrame frame(series, options, encoding_for(format));
    if (format == FigureFormat::png)
      detail::write_window_png(frame.window(), out);
    else
      detail::write_window_vector(frame.window(), format, out);
    errors.check();
  }
  detail::commit(out);
}

}  // namespace rotavg::render
