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
#include "cli/render/image_check.hpp"
#include "cli/render/render_args.hpp"
#include "cli/selection_options.hpp"
#include "rotavg/core/confidence.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/render/display_options.hpp"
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
  std::string size = "1600x1200";
  std::string methods = "all";
  ConfidenceFlags confidence;  // regions drawn around the averages
  std::string view = "iso";
  std::string camera;
  std::string lens;
  std::string title;
  std::string backend = "osmesa";
  std::size_t max_points = 0;       // 0: every sample is drawn
  std::vector<DisplayArg> display;  // one per display option, in the table's order
  std::string reference;            // --reference REF.png: compare the figure with it
  render::CompareOptions compare;
};

// parse() with its std::invalid_argument prefixed by the option and value.
template <typename F>
auto named(const char* option, const std::string& value, F&& parse) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + " " + value + ": " + e.what());
  }
}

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

void run(const RenderOptions& opt, bool title_given, bool camera_given, bool lens_given) {
  // Everything that can be checked without the data is checked first.
  const render_args::Figure figure = render_args::figure_format(opt.formats, opt.output);
  std::optional<render::Image> reference;
  if (!opt.reference.empty()) {
    render_args::check_reference_output(opt.output, figure.format, opt.reference);
    reference = image_check::read_image(opt.reference, "--reference");
  }
  InputOptions input = opt.input;
  if (!figure.rotation_format.empty()) input.read.format = figure.rotation_format;
  const auto [width, height] = render_args::parse_size(opt.size);
  render::SceneOptions scene_options;
  scene_options.methods = render_args::parse_methods(opt.methods);
  scene_options.max_points = opt.max_points;
  const std::vector<const render::DisplayOption*> automatic =
      apply_display_args(opt, scene_options);
  if (title_given) render_args::check_title(opt.title);
  const render::Backend backend =
      named("--backend", opt.backend, [&] { return render::parse_backend(opt.backend); });
  std::optional<render_args::Camera> camera;
  if (camera_given) camera = render_args::parse_camera(opt.camera);
  std::optional<render_args::Lens> lens;
  if (lens_given) {
    if (!camera) throw UsageError("--lens " + opt.lens + ": needs --camera");
    lens = render_args::parse_lens(opt.lens);
  }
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
    throw UsageError("--backend " + opt.backend + ": " + e.what());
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
      title_given ? opt.title : render_args::default_title(a.input.path, a.set().size(), n);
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
  cmd->add_option("--size", opt->size,
                  "Image size WxH in pixels (points for vector formats): 16 to 8192 per side, "
                  "at most 4096x4096 in all")
      ->capture_default_str()
      ->type_name("WxH");
  cmd->add_option("--methods", opt->methods, "Comma-separated method ids, all, or none")
      ->capture_default_str();
  cmd->add_option("--view", opt->view, "Named view: iso, +x, -x, +y, -y, +z, -z")
      ->capture_default_str();
  auto* camera =
      cmd->add_option("--camera", opt->camera,
                      "Explicit camera px,py,pz,fx,fy,fz,ux,uy,uz (position, focal point, up); "
                      "overrides --view")
          ->type_name("P,F,U");
  auto* lens = cmd->add_option("--lens", opt->lens,
                               "With --camera: perspective:DEG, the vertical view angle "
                               "(default 30), or parallel:H, a parallel projection H high "
                               "from the centre (the GUI's exports give it)")
                   ->type_name("KIND:N");
  auto* title = cmd->add_option("--title", opt->title,
                                "Figure title, UTF-8 (default: the file name; '' for none)");
  cmd->add_option("--backend", opt->backend,
                  "osmesa (no display needed) or x11 (off-screen X window; needs DISPLAY)")
      ->capture_default_str();
  cmd->add_option("--max-points", opt->max_points,
                  "Draw at most N samples (every k-th, evenly through the file; the legend "
                  "says so): a vector figure of 10^6 dots runs to hundreds of MB. The "
                  "averages are of all the samples (default: draw them all)")
      ->type_name("N")
      ->check(CLI::Validator(
          [](std::string& text) {
            return text.find_first_not_of("0123456789") == std::string::npos &&
                           text.find_first_not_of('0') != std::string::npos
                       ? std::string()
                       : "expected a whole number of at least 1, not " + text;
          },
          ""));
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
  cmd->callback([opt, title, camera, lens]() {
    try {
      run(*opt, title->count() > 0, camera->count() > 0, lens->count() > 0);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  });
}

}  // namespace rotavg::cli
