// `rotavg render`: the figure of a data set and its averages, headless
// (OSMesa) or through an off-screen X window, as PNG, SVG, PDF or EPS.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/input_options.hpp"
#include "cli/render/render_args.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/render/osmesa.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::cli {
namespace {

struct RenderOptions {
  InputOptions input;
  std::string output;
  std::vector<std::string> formats;  // figure and/or rotation format, see --format
  std::string size = "1600x1200";
  std::string methods = "all";
  std::string color_by = "angle";
  std::string view = "iso";
  std::string camera;
  double point_size = 4;
  double axis_length = 1.3;
  std::string title;
  std::string backend = "osmesa";
  std::string ball = "auto";
  bool results = false, no_ball = false, no_axes = false, no_grid = false, no_legend = false;
};

std::string basename_of(const std::string& path) {
  if (path == "-") return "standard input";
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// parse() with its std::invalid_argument prefixed by the option and value.
template <typename F>
auto named(const char* option, const std::string& value, F&& parse) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + " " + value + ": " + e.what());
  }
}

void run(const RenderOptions& opt, bool title_given, bool camera_given) {
  // Everything that can be checked without the data is checked first.
  const render_args::Figure figure = render_args::figure_format(opt.formats, opt.output);
  InputOptions input = opt.input;
  if (!figure.rotation_format.empty()) input.read.format = figure.rotation_format;
  const auto [width, height] = render_args::parse_size(opt.size);
  render::SceneOptions scene_options;
  scene_options.methods = render_args::parse_methods(opt.methods);
  scene_options.color_by = named("--color-by", opt.color_by, [&] {
    return render::parse_color_by(opt.color_by, &scene_options.residual_method);
  });
  scene_options.point_size =
      render_args::check_number("--point-size", opt.point_size, render::max_point_size, "pixels");
  scene_options.axis_length = render_args::check_number(
      "--axis-length", opt.axis_length, render::max_axis_length, "multiples of the cloud radius");
  if (title_given) render_args::check_title(opt.title);
  if (opt.ball != "auto" && opt.ball != "show" && opt.ball != "hide")
    throw UsageError("--ball " + opt.ball + ": expected auto, show or hide");
  const std::string ball = opt.no_ball ? "hide" : opt.ball;
  scene_options.show_ball = ball == "show";
  scene_options.show_axes = !opt.no_axes;
  scene_options.show_grid = !opt.no_grid;
  scene_options.show_legend = !opt.no_legend;
  scene_options.show_results_text = opt.results;
  const render::Backend backend =
      named("--backend", opt.backend, [&] { return render::parse_backend(opt.backend); });
  std::optional<render_args::Camera> camera;
  if (camera_given) camera = render_args::parse_camera(opt.camera);
  render::Scene scene;
  scene.set_options(scene_options);  // validates point size and axis length
  try {
    if (camera)
      scene.set_camera(camera->position, camera->focal, camera->up);
    else
      scene.apply_view(opt.view);
  } catch (const std::invalid_argument& e) {
    throw UsageError((camera ? "--camera " + opt.camera : "--view " + opt.view) + ": " + e.what());
  }
  // "-": standard output, written in place like any FIFO or device.
  const std::string output = opt.output == "-" ? std::string("/dev/stdout") : opt.output;
  render_args::check_output(output);
  render_args::check_not_input(output, input.path);
  if (backend == render::Backend::osmesa) render::install_osmesa_backend();
  try {
    render::check_backend(backend);
  } catch (const std::runtime_error& e) {
    throw UsageError("--backend " + opt.backend + ": " + e.what());
  }

  const io::ReadResult data = load_input(input);
  const std::size_t n = data.set.size();
  if (n == 0) throw UsageError(data.path + ": no rotations");
  scene_options.title = title_given ? opt.title
                                    : basename_of(data.path) + " (" + std::to_string(n) +
                                          (n == 1 ? " rotation)" : " rotations)");
  scene.set_options(scene_options);

  std::vector<std::string> ids = scene_options.methods;
  if (scene_options.color_by == render::ColorBy::residual &&
      std::find(ids.begin(), ids.end(), scene_options.residual_method) == ids.end())
    ids.push_back(scene_options.residual_method);
  const std::vector<MethodResult> results =
      ids.empty() ? std::vector<MethodResult>{} : average_all(ids, data.set);
  scene.set_data(data.set, results);
  if (ball == "auto" && render::ball_suits(scene.cloud_radius())) {
    scene_options.show_ball = true;
    scene.set_options(scene_options);
  }
  try {
    render::export_figure(scene, figure.format, width, height, output, backend);
  } catch (const render::RenderError&) {
    throw;  // VTK failed on valid options: an internal error, exit 1
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());  // unwritable output or unavailable backend: exit 2
  }
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render FILE (or - for stdin) and its averages to a figure: the rotation-vector cloud in "
      "the ball of radius pi, each method's average and axis, legend and colour bar.");
  add_input_options(*cmd, opt->input);
  // --format names the figure format, the rotation format, or both (given twice).
  cmd->remove_option(cmd->get_option("--format"));
  cmd->add_option(
         "--format", opt->formats,
         "Figure format png|svg|pdf|eps (default: from OUT's extension; png when it has none) "
         "and/or the rotation format of FILE as in `rotavg average` (auto, matrix, "
         "quat-wxyz, ...); give --format twice for both")
      ->type_name("FORMAT")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option(
         "-o,--output", opt->output,
         "Output figure: a file (replaced atomically; a symbolic link is written through), a "
         "FIFO or a character device, or - for standard output")
      ->required()
      ->type_name("OUT");
  cmd->add_option("--size", opt->size,
                  "Image size WxH in pixels (points for vector formats): 16 to 8192 per side, "
                  "at most 4096x4096 in all")
      ->capture_default_str()
      ->type_name("WxH");
  cmd->add_option("--methods", opt->methods, "Comma-separated method ids, all, or none")
      ->capture_default_str();
  cmd->add_option("--color-by", opt->color_by, "Point colours: angle, residual:ID, index, none")
      ->capture_default_str();
  cmd->add_option("--view", opt->view, "Named view: iso, +x, -x, +y, -y, +z, -z")
      ->capture_default_str();
  auto* camera =
      cmd->add_option("--camera", opt->camera,
                      "Explicit camera px,py,pz,fx,fy,fz,ux,uy,uz (position, focal point, up); "
                      "overrides --view")
          ->type_name("P,F,U");
  cmd->add_option("--point-size", opt->point_size, "Point size in pixels (above 0, at most 100)")
      ->capture_default_str();
  cmd->add_option("--axis-length", opt->axis_length,
                  "Method axis lines' half-length as a multiple of the cloud radius (above 0, at "
                  "most 100)")
      ->capture_default_str();
  auto* title = cmd->add_option("--title", opt->title,
                                "Figure title, UTF-8 (default: the file name; '' for none)");
  cmd->add_option("--backend", opt->backend,
                  "osmesa (no display needed) or x11 (off-screen X window; needs DISPLAY)")
      ->capture_default_str();
  cmd->add_flag("--results", opt->results, "Print each method's angle and axis in the figure");
  cmd->add_option("--ball", opt->ball,
                  "The ball of radius pi: show, hide, or auto (shown when the cloud reaches "
                  "|phi| >= pi/2; else the view frames the data, as the paper's Fig. 4)")
      ->type_name("auto|show|hide")
      ->capture_default_str();
  cmd->add_flag("--no-ball", opt->no_ball, "Same as --ball hide");
  cmd->add_flag("--no-axes", opt->no_axes, "Hide the axes and their tick labels");
  cmd->add_flag("--no-grid", opt->no_grid, "Hide the grid");
  cmd->add_flag("--no-legend", opt->no_legend, "Hide the legend, colour bar and note");
  cmd->footer(
      "Points are rotation vectors phi = angle * axis (|phi| <= pi). Near |phi| = pi, phi and\n"
      "-phi (2 pi - |phi|)/|phi| are the same rotation: such samples sit on the antipodal\n"
      "shell and are drawn where their phi is. Bad input or options: exit 2, no file written.");
  cmd->callback([opt, title, camera]() {
    try {
      run(*opt, title->count() > 0, camera->count() > 0);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace rotavg::cli
