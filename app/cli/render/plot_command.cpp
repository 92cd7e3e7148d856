// `rotavg plot`: one value per sample against time or index (the paper's
// Fig. 3, right), headless through OSMesa, as PNG, SVG, PDF or EPS.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/input_options.hpp"
#include "cli/render/group_figures.hpp"
#include "cli/render/plot_spec.hpp"
#include "cli/render/render_args.hpp"
#include "cli/request_options.hpp"
#include "cli/selection_options.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/render/figure_request.hpp"
#include "rotavg/render/osmesa.hpp"
#include "rotavg/render/plot.hpp"

namespace rotavg::cli {
namespace {

struct PlotCommandOptions {
  InputOptions input;
  std::string output;
  std::string x = "time";
  std::string y = "angle-about:ri-rv";
  render::FigureRequest figure;  // --size and --title
  SelectionOptions selection;
};

// The samples the plot shows as selected (one flag each; empty: all): those
// `rotavg average` with the same options averages.
std::vector<std::uint8_t> selected_samples(const request::Analysis& a) {
  if (!a.selection) return {};
  std::vector<std::uint8_t> flags(a.input.set.size(), 0);
  for (const std::size_t i : a.selection->index) flags[i] = 1;
  return flags;
}

// The file and count, and how many are selected when not all are.
std::string plot_title(const std::string& path, std::size_t n,
                       const std::vector<std::uint8_t>& selected) {
  std::string title = render_args::default_title(path, n, n);
  if (selected.empty()) return title;
  std::size_t k = 0;
  for (const auto s : selected) k += s != 0;
  title.pop_back();  // the ")"
  return title + ", " + std::to_string(k) + " selected; excluded in grey)";
}

void run(const PlotCommandOptions& opt) {
  // Everything that can be checked without the data is checked first.
  const render_args::Figure figure = render_args::figure_format({}, opt.output);
  const plot_spec::XKind x = plot_spec::parse_x(opt.x);
  const plot_spec::YSpec y = plot_spec::parse_y(opt.y);
  render::PlotOptions options;
  std::tie(options.width, options.height) = render::parse_size(opt.figure.size);
  // "-": standard output, written in place like any FIFO or device.
  const std::string output = opt.output == "-" ? std::string("/dev/stdout") : opt.output;
  render_args::check_output(output);
  render::install_osmesa_backend();

  request::AnalysisRequest req;  // read and select; the series needs no averages
  req.path = opt.input.path;
  req.read = opt.input.read;
  req.selection = opt.selection;
  req.methods.methods = "none";
  const request::Analysis a = request::analyse(req);
  print_warnings(a.input);
  const io::ReadResult& data = a.input;
  render::PlotSeries series = plot_spec::plot_series(data.set, x, y);
  series.selected = selected_samples(a);
  series.title = opt.figure.title ? *opt.figure.title
                                  : plot_title(data.path, data.set.size(), series.selected);
  try {
    render::export_plot(series, figure.format, options, output);
  } catch (const render::RenderError&) {
    throw;  // VTK failed on valid options: an internal error, exit 1
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());  // unwritable output: exit 2
  }
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto opt = std::make_shared<PlotCommandOptions>();
  CLI::App* cmd = app.add_subcommand("plot", kPlotDescription);
  add_input_options(*cmd, opt->input);
  add_selection_options(*cmd, opt->selection);
  cmd->add_option("-o,--output", opt->output,
                  "Output figure, png, svg, pdf or eps by its extension (png when it has none): "
                  "a file (replaced atomically), a FIFO or a character device, or - for "
                  "standard output")
      ->required()
      ->type_name("OUT");
  cmd->add_option("--x", opt->x,
                  "time: each sample's time in seconds (the sample index when the data has "
                  "no times), or index")
      ->capture_default_str()
      ->type_name("time|index");
  cmd->add_option("--y", opt->y,
                  "angle: the rotation angle; angle-about:X,Y,Z: the signed angle about that "
                  "axis (the twist of a swing-twist decomposition); angle-about:METHOD: about "
                  "the axis of that method's average; residual:METHOD: the geodesic distance "
                  "to that method's average; all in degrees")
      ->capture_default_str()
      ->type_name("angle|angle-about:AXIS|residual:METHOD");
  opt->figure.size = "1600x1000";  // a plot is wider than it is tall
  add_table_options(*cmd, render::figure_option_table(), opt->figure, {{"size", "title"}, {}});
  cmd->footer(
      "The default, --x time --y angle-about:ri-rv, is the paper's Fig. 3 (right): the pendulum\n"
      "angle against time. More samples than the plot has pixel columns are drawn as each\n"
      "column's min-max range (no extreme is lost); fewer as a line with markers. Bad input\n"
      "or options: exit 2, no file written. The selection options mark the samples that\n"
      "`rotavg average` with the same options averages; the others are drawn in grey (the\n"
      "values, and a METHOD's average, are of every sample).");
  cmd->callback([opt]() {
    try {
      run_per_group_figure(*opt, opt->input, run);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace rotavg::cli
