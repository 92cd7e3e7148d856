#include "rotavg/widgets/render_command_line.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/render/display_options.hpp"

namespace rotavg::widgets {

namespace {
QString number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);  // reads back to the same double
  return QString::fromLatin1(text);
}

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
  QStringList camera;
  for (const Vec3* v : {&r.camera.position, &r.camera.focal, &r.camera.up})
    for (int i = 0; i < 3; ++i) camera << number((*v)[i]);
  QStringList args{"render",
                   data,
                   "--format",
                   "quat-wxyz",
                   "--format",
                   render::extension(r.format),
                   "-o",
                   output,
                   "--size",
                   QString("%1x%2").arg(r.width).arg(r.height),
                   "--methods",
                   r.options.methods.empty() ? QString("none") : join(r.options.methods),
                   "--camera",
                   camera.join(','),
                   "--lens",
                   r.camera.parallel ? "parallel:" + number(r.camera.parallel_scale)
                                     : "perspective:" + number(r.camera.view_angle)};
  if (!r.options.title.empty()) args << "--title" << QString::fromStdString(r.options.title);
  if (r.options.max_points > 0) args << "--max-points" << QString::number(r.options.max_points);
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
