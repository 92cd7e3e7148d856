// `rotavg render`: the figure of a data set and its averages, headless
// (OSMesa) or through an off-screen X window, as PNG, SVG, PDF or EPS.
#include <unistd.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/confidence_options.hpp"
#include "cli/input_options.hpp"
#include "cli/render/group_figures.hpp"
#include "cli/render/image_check.hpp"
#include "cli/render/render_args.hpp"
#include "cli/request_options.hpp"
#include "cli/selection_options.hpp"
#include "rotavg/core/confidence.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/render/display_options.hpp"
#include "rotavg/render/figure_request.hpp"
#include "rotavg/render/osmesa.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::cli {
namespace {

// The value given for one display option (render::display_options()).
struct DisplayArg {
  std::string value;           // a number, choice or auto flag: as given, else its default
  CLI::Option* off = nullptr;  // a flag's switch; an auto flag's --no-<key>
};

struct RenderOptions {
  InputOptions input;
  SelectionOptions selection;
  std::string output;
  std::vector<std::string> formats;  // figure and/or rotation format, see --format
  render::FigureRequest figure;      // size, methods, view, camera, lens, title, ...
  ConfidenceFlags confidence;        // regions drawn around the averages
  std::vector<DisplayArg> display;   // one per display option, in the table's order
  std::string reference;             // --reference REF.png: compare the figure with it
  render::CompareOptions compare;
};

// Puts the display flags in `options`; returns the options left to decide
// from the data (auto).
std::vector<const render::DisplayOption*> apply_display_args(const RenderOptions& opt,
                                                             render::SceneOptions& options) {
  std::vector<const render::DisplayOption*> automatic;
  const auto& table = render::display_options();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const render::DisplayOption& d = table[i];
    const DisplayArg& arg = opt.display[i];
    const bool off = arg.off && arg.off->count() > 0;
    if (d.cli.empty()) continue;
    if (d.kind == render::OptionKind::flag && !d.auto_value) {  // a switch
      if (off) d.set(options, d.default_text() == "true" ? "false" : "true");
      continue;
    }
    const bool decided = d.set_cli(options, arg.value);  // checked even when --no-<key> is given
    if (off)
      d.set(options, "false");
    else if (!decided)
      automatic.push_back(&d);
  }
  return automatic;
}

// The crosses over the samples flagged as outliers of the samples averaged (the
// selection's, as `rotavg average` prints them and the window draws them). Without flags
// (ri-trim failed) the figure has none, and stderr says why.
void cross_outliers(render::Scene& scene, const request::Analysis& a) {
  if (!a.outliers) {
    std::fprintf(stderr, "rotavg render: no outlier crosses: %s\n", a.no_outliers.c_str());
    return;
  }
  scene.set_outliers(a.selection
                         ? flags_of_whole_set(*a.outliers, a.selection->index, a.input.set.size())
                         : *a.outliers);
}

void run(const RenderOptions& opt) {
  // Everything that can be checked without the data is checked first.
  const render_args::Figure figure = render_args::figure_format(opt.formats, opt.output);
  std::optional<render::Image> reference;
  if (!opt.reference.empty()) {
    render_args::check_reference_output(opt.output, figure.format, opt.reference);
    reference = image_check::read_image(opt.reference, "--reference");
  }
  InputOptions input = opt.input;
  if (!figure.rotation_format.empty()) input.read.format = figure.rotation_format;
  const render::FigureRequest& fig = opt.figure;  // each value checked as it was parsed
  const auto [width, height] = render::parse_size(fig.size);
  render::SceneOptions scene_options;
  scene_options.methods = render::parse_methods(fig.methods);
  scene_options.max_points = fig.max_points;
  const std::vector<const render::DisplayOption*> automatic =
      apply_display_args(opt, scene_options);
  const render::Backend backend = render::parse_backend(fig.backend);
  std::optional<render::Camera> camera;
  if (!fig.camera.empty()) camera = render::parse_camera(fig.camera);
  std::optional<render::Lens> lens;
  if (!fig.lens.empty()) {
    if (!camera) throw UsageError("--lens " + fig.lens + ": needs --camera");
    lens = render::parse_lens(fig.lens);
  }
  render::Scene scene;
  scene.set_options(scene_options);  // validates point size and axis length
  try {
    if (camera)
      scene.set_camera(camera->position, camera->focal, camera->up);
    else
      scene.apply_view(fig.view);
  } catch (const std::invalid_argument& e) {
    throw UsageError((camera ? "--camera " + fig.camera : "--view " + fig.view) + ": " + e.what());
  }
  if (lens) {  // after set_camera, which makes the camera a perspective one
    vtkCamera* c = scene.renderer()->GetActiveCamera();
    c->SetParallelProjection(lens->parallel);
    if (lens->parallel)
      c->SetParallelScale(lens->value);
    else
      c->SetViewAngle(lens->value);
  }
  // "-": standard output, written in place like any FIFO or device.
  const std::string output = opt.output == "-" ? std::string("/dev/stdout") : opt.output;
  render_args::check_output(output);
  if (backend == render::Backend::osmesa) render::install_osmesa_backend();
  try {
    render::check_backend(backend);
  } catch (const std::runtime_error& e) {
    throw UsageError("--backend " + fig.backend + ": " + e.what());
  }

  // The chosen samples are averaged and coloured; the rest are drawn dimmed.
  request::AnalysisRequest req;
  req.path = input.path;
  req.read = input.read;
  req.selection = opt.selection;
  req.confidence = opt.confidence;
  std::vector<std::string> ids = scene_options.methods;
  if (scene_options.color_by == render::ColorBy::residual &&
      std::find(ids.begin(), ids.end(), scene_options.residual_method) == ids.end())
    ids.push_back(scene_options.residual_method);
  req.methods.methods = ids.empty() ? "none" : ids.front();
  for (std::size_t i = 1; i < ids.size(); ++i) req.methods.methods += "," + ids[i];
  request::AnalysisControl control;
  control.flag_outliers = scene_options.show_outliers;
  const request::Analysis a = request::analyse(req, control);
  print_warnings(a.input);
  const std::size_t n = a.input.set.size();
  scene_options.title =
      fig.title ? *fig.title : render_args::default_title(a.input.path, a.set().size(), n);
  scene.set_options(scene_options);
  scene.set_data(a.input.set, a.results);
  if (scene_options.show_outliers) cross_outliers(scene, a);
  if (a.selection) {
    std::vector<bool> included(n, false);
    for (const std::size_t i : a.selection->index) included[i] = true;
    scene.set_included(std::move(included));
  }
  if (!automatic.empty()) {
    for (const render::DisplayOption* d : automatic)
      d->set(scene_options, d->auto_value(scene.cloud_radius()) ? "true" : "false");
    scene.set_options(scene_options);
  }
  try {
    render::export_figure(scene, figure.format, width, height, output, backend);
  } catch (const render::RenderError&) {
    throw;  // VTK failed on valid options: an internal error, exit 1
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());  // unwritable output or unavailable backend: exit 2
  }
  // The file as written, read back: what is checked is what is kept.
  if (reference)
    image_check::check(*reference, opt.reference, image_check::read_image(opt.output, "-o"),
                       opt.output, image_check::diff_path_for(opt.output), opt.compare);
}

// One flag per display option with one, from the table: its help, default and
// value syntax.
void add_display_flags(CLI::App& cmd, std::vector<DisplayArg>& args) {
  const auto& table = render::display_options();
  args.resize(table.size());  // not resized again: the options below keep references
  for (std::size_t i = 0; i < table.size(); ++i) {
    const render::DisplayOption& d = table[i];
    DisplayArg& arg = args[i];
    if (d.cli.empty()) continue;
    if (d.kind == render::OptionKind::flag && !d.auto_value) {
      arg.off = cmd.add_flag(d.cli)->description(d.cli_help());
      continue;
    }
    arg.value = d.auto_value ? "auto" : d.default_text();
    CLI::Option* o = cmd.add_option(d.cli, arg.value, d.cli_help())->capture_default_str();
    if (d.kind == render::OptionKind::number) o->type_name("FLOAT");
    if (d.auto_value) {
      o->type_name("auto|show|hide");
      std::string off = "--no-" + d.key;
      std::replace(off.begin(), off.end(), '_', '-');
      arg.off = cmd.add_flag(off)->description("Same as " + d.cli + " hide");
    }
  }
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", kRenderDescription);
  add_input_options(*cmd, opt->input);
  add_selection_options(*cmd, opt->selection);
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
  add_table_options(*cmd, render::figure_option_table(), opt->figure);
  add_confidence_options(*cmd, opt->confidence);
  add_display_flags(*cmd, opt->display);
  CLI::Option* reference =
      read_as_data(cmd->add_option("--reference", opt->reference,
                                   "Compare the PNG figure with REF.png (the perceptual metric "
                                   "of the test suite): on a difference write OUT.diff.png and "
                                   "exit 1"),
                   "the reference figure")
          ->type_name("REF.png");
  image_check::add_threshold_options(*cmd, opt->compare, reference);
  cmd->footer(
      "Points are rotation vectors phi = angle * axis (|phi| <= pi). Near |phi| = pi, phi and\n"
      "-phi (2 pi - |phi|)/|phi| are the same rotation: such samples sit on the antipodal\n"
      "shell and are drawn where their phi is. Bad input or options: exit 2, no file written.\n"
      "With --reference: 0 the figure matches, 1 it differs (OUT is kept, OUT.diff.png shows\n"
      "where), 2 bad input, options or reference file.");
  cmd->callback([opt]() {
    try {
      InputOptions table = opt->input;  // --format may name the rotations' format too
      const std::string rotations =
          render_args::figure_format(opt->formats, opt->output).rotation_format;
      if (!rotations.empty()) table.read.format = rotations;
      run_per_group_figure(*opt, table, run);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace rotavg::cli
