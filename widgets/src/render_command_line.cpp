#include "rotavg/widgets/render_command_line.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <algorithm>
#include <stdexcept>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/render/display_options.hpp"
#include "rotavg/render/figure_request.hpp"

namespace rotavg::widgets {

namespace {
QString join(const std::vector<std::string>& ids) {
  QStringList l;
  for (const std::string& id : ids) l << QString::fromStdString(id);
  return l.join(',');
}

// One flag per display option, from the table, as `rotavg render` reads them.
QStringList display_arguments(const render::SceneOptions& o) {
  QStringList args;
  for (const render::DisplayOption& d : render::display_options()) {
    if (d.cli.empty()) continue;  // residual_method: part of --color-by
    const QString cli = QString::fromStdString(d.cli);
    const std::string text = d.get(o);
    if (d.kind == render::OptionKind::flag && !d.auto_value) {
      if (text != d.default_text()) args << cli;  // a switch away from the default
    } else if (d.kind == render::OptionKind::flag) {
      args << cli << (text == "true" ? "show" : "hide");  // never auto: the view has decided
    } else if (d.key == "color_by" && o.color_by == render::ColorBy::residual) {
      args << cli << QString::fromStdString("residual:" + o.residual_method);
    } else {
      args << cli << QString::fromStdString(text);
    }
  }
  return args;
}
}  // namespace

CameraPose camera_pose(const render::Scene& scene) {
  vtkCamera* c = scene.renderer()->GetActiveCamera();
  CameraPose p;
  c->GetPosition(p.position.data());
  c->GetFocalPoint(p.focal.data());
  c->GetViewUp(p.up.data());
  p.parallel = c->GetParallelProjection() != 0;
  p.view_angle = c->GetViewAngle();
  p.parallel_scale = c->GetParallelScale();
  return p;
}

QStringList render_arguments(const QString& data, const QString& output, const FigureRequest& r) {
  render::FigureRequest figure;  // written down by the table rotavg-render reads it with
  figure.size = std::to_string(r.width) + "x" + std::to_string(r.height);
  figure.methods = r.options.methods.empty() ? "none" : join(r.options.methods).toStdString();
  figure.camera = render::camera_text({r.camera.position, r.camera.focal, r.camera.up});
  figure.lens = render::lens_text(
      {r.camera.parallel, r.camera.parallel ? r.camera.parallel_scale : r.camera.view_angle});
  if (!r.options.title.empty()) figure.title = r.options.title;
  figure.max_points = r.options.max_points;
  QStringList args{"render",    data,       "--format",
                   "quat-wxyz", "--format", render::extension(r.format),
                   "-o",        output};
  for (const std::string& a : request::arguments(render::figure_option_table(), figure))
    args << QString::fromStdString(a);
  return args + r.selection + display_arguments(r.options);
}

QStringList subset_arguments(const std::vector<bool>& included) {
  if (included.empty() || std::all_of(included.begin(), included.end(), [](bool b) { return b; }))
    return {};
  QStringList args;
  for (const std::string& a :
       request::arguments(request::selection_option_table(), request::selection_keeping(included)))
    args << QString::fromStdString(a);
  return args;
}

QString render_program() {
  // ROTAVG_RENDER_PROGRAM first (the tests, whose executables live elsewhere);
  // then the build tree's app/ (next to app/gui/) and an install's libexec.
  const QString dir = QCoreApplication::applicationDirPath();
  for (const QString& p : {qEnvironmentVariable("ROTAVG_RENDER_PROGRAM"), dir + "/rotavg-render",
                           dir + "/../rotavg-render", dir + "/../libexec/rotavg/rotavg-render"}) {
    if (!p.isEmpty() && QFileInfo(p).isExecutable()) return QFileInfo(p).canonicalFilePath();
  }
  throw std::runtime_error("rotavg-render, which draws the figures, is not installed next to " +
                           QCoreApplication::applicationFilePath().toStdString());
}

}  // namespace rotavg::widgets
