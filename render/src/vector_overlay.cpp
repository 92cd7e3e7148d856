// Projects the figure's points, lines and markers and draws them as GL2PS
// paths during the capture pass (see vector_overlay.hpp for why).
#include "vector_overlay.hpp"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLGL2PSHelper.h>
#include <vtkPath.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rotavg::render::detail {

vtkStandardNewMacro(VectorOverlay);

namespace {

struct Projected {
  double x, y, depth;
};

Projected project(vtkRenderer* ren, const Vec3& p) {
  ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  return {d[0], d[1], d[2]};
}

void rgba(Rgb c, unsigned char out[4]) {
  out[0] = static_cast<unsigned char>(std::lround(255 * c.r));
  out[1] = static_cast<unsigned char>(std::lround(255 * c.g));
  out[2] = static_cast<unsigned char>(std::lround(255 * c.b));
  out[3] = 255;
}

// A circle as four cubic Bezier quadrants.
void circle(vtkPath* path, double cx, double cy, double r) {
  const double k = 0.5522847498 * r;
  path->InsertNextPoint(cx + r, cy, 0, vtkPath::MOVE_TO);
  const double q[4][6] = {
      {r, k, k, r, 0, r}, {-k, r, -r, k, -r, 0}, {-r, -k, -k, -r, 0, -r}, {k, -r, r, -k, r, 0}};
  for (const auto& s : q) {
    path->InsertNextPoint(cx + s[0], cy + s[1], 0, vtkPath::CUBIC_CURVE);
    path->InsertNextPoint(cx + s[2], cy + s[3], 0, vtkPath::CUBIC_CURVE);
    path->InsertNextPoint(cx + s[4], cy + s[5], 0, vtkPath::CUBIC_CURVE);
  }
}

}  // namespace

bool VectorOverlay::exporting() {
  vtkOpenGLGL2PSHelper* gl2ps = vtkOpenGLGL2PSHelper::GetInstance();
  return gl2ps && gl2ps->GetActiveState() != vtkOpenGLGL2PSHelper::Inactive;
}

bool VectorOverlay::capturing() {
  vtkOpenGLGL2PSHelper* gl2ps = vtkOpenGLGL2PSHelper::GetInstance();
  return gl2ps && gl2ps->GetActiveState() == vtkOpenGLGL2PSHelper::Capture;
}

int VectorOverlay::RenderOverlay(vtkViewport* viewport) {
  vtkOpenGLGL2PSHelper* gl2ps = vtkOpenGLGL2PSHelper::GetInstance();
  auto* ren = vtkRenderer::SafeDownCast(viewport);
  if (!capturing() || !ren) return 0;

  // Every primitive with its depth; drawn far to near (painter's algorithm).
  enum class Kind { dot, line, axes };
  struct Item {
    double depth;
    Kind kind;
    std::size_t index;
    Projected a, b;
  };
  std::vector<Item> items;
  items.reserve(geometry.dots.size() + geometry.lines.size() + geometry.axes.size());
  double focal[3];
  ren->GetActiveCamera()->GetFocalPoint(focal);
  for (std::size_t i = 0; i < geometry.dots.size(); ++i) {
    const Projected p = project(ren, geometry.dots[i].at);
    items.push_back({p.depth, Kind::dot, i, p, p});
  }
  auto add_lines = [&](const std::vector<VectorGeometry::Line>& lines, Kind kind) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const Projected a = project(ren, lines[i].a);
      const Projected b = project(ren, lines[i].b);
      items.push_back({lines[i].behind ? 2.0 : 0.5 * (a.depth + b.depth), kind, i, a, b});
    }
  };
  add_lines(geometry.lines, Kind::line);
  add_lines(geometry.axes, Kind::axes);
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& l, const Item& r) { return l.depth > r.depth; });

  double raster[3] = {focal[0], focal[1], focal[2]};  // inside the view: never clipped
  double origin[2] = {0, 0};
  unsigned char color[4];
  for (const Item& it : items) {
    vtkNew<vtkPath> path;
    if (it.kind == Kind::dot) {
      const auto& d = geometry.dots[it.index];
      double r = d.radius_px;
      if (d.radius_world > 0) {
        const Vec3 side = d.at + d.radius_world * Vec3(ren->GetActiveCamera()->GetViewUp());
        const Projected s = project(ren, side);
        r = std::hypot(s.x - it.a.x, s.y - it.a.y);
      }
      circle(path, it.a.x, it.a.y, r);
      rgba(d.color, color);
      gl2ps->DrawPath(path, raster, origin, color, nullptr, 0.0, -1.f, "rotavg point");
      if (d.outline) {
        const unsigned char edge[4] = {26, 26, 26, 255};
        gl2ps->DrawPath(path, raster, origin, const_cast<unsigned char*>(edge), nullptr, 0.0, 1.f,
                        "rotavg marker edge");
      }
    } else {
      const bool axes = it.kind == Kind::axes;
      const auto& s = axes ? geometry.axes[it.index] : geometry.lines[it.index];
      path->InsertNextPoint(it.a.x, it.a.y, 0, vtkPath::MOVE_TO);
      path->InsertNextPoint(it.b.x, it.b.y, 0, vtkPath::LINE_TO);
      rgba(s.color, color);
      gl2ps->DrawPath(path, raster, origin, color, nullptr, 0.0, float(s.width_px),
                      axes ? "rotavg axes" : "rotavg line");
    }
  }
  // The keys last: they sit over the figure.
  for (const auto& k : geometry.rects) {
    vtkNew<vtkPath> path;
    path->InsertNextPoint(k.x0, k.y0, 0, vtkPath::MOVE_TO);
    path->InsertNextPoint(k.x1, k.y0, 0, vtkPath::LINE_TO);
    path->InsertNextPoint(k.x1, k.y1, 0, vtkPath::LINE_TO);
    path->InsertNextPoint(k.x0, k.y1, 0, vtkPath::LINE_TO);
    path->InsertNextPoint(k.x0, k.y0, 0, vtkPath::LINE_TO);
    if (k.fill_opacity > 0) {
      // Opaque: a translucent fill reaches PDF as an undeclared graphics state.
      rgba(k.fill, color);
      gl2ps->DrawPath(path, raster, origin, color, nullptr, 0.0, -1.f, "rotavg key");
    }
    if (k.edge_px > 0) {
      rgba(k.edge, color);
      gl2ps->DrawPath(path, raster, origin, color, nullptr, 0.0, float(k.edge_px),
                      "rotavg key edge");
    }
  }
  return 1;
}

}  // namespace rotavg::render::detail
