#include "box_axes.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "number_text.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {
namespace {

constexpr std::size_t kMaxTicks = 7;

struct Screen {
  double x, y;
};

Screen project(vtkRenderer* ren, const Vec3& p) {
  ren->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  return {d[0], d[1]};
}

Vec3 unit(int axis, double sign) {
  Vec3 v = Vec3::Zero();
  v[axis] = sign;
  return v;
}

vtkSmartPointer<vtkActor> line_actor(Rgb color) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.r, color.g, color.b);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

void set_lines(vtkActor* actor, const std::vector<AxesSegment>& segments, bool grid) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& s : segments) {
    if (s.grid != grid) continue;
    const vtkIdType a = points->InsertNextPoint(s.a.data());
    const vtkIdType b = points->InsertNextPoint(s.b.data());
    const vtkIdType ids[2] = {a, b};
    cells->InsertNextCell(2, ids);
  }
  auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  data->SetPoints(points);
  data->SetLines(cells);
  data->Modified();
}

}  // namespace

std::vector<double> axis_ticks(double half) {
  double step = 1;
  for (double decade = std::pow(10.0, std::floor(std::log10(half)) - 1);; decade *= 10) {
    bool found = false;
    for (double m : {1.0, 2.0, 2.5, 5.0})
      if (2 * std::floor(half / (m * decade) + 1e-9) + 1 <= kMaxTicks) {
        step = m * decade;
        found = true;
        break;
      }
    if (found) break;
  }
  const int n = int(std::floor(half / step + 1e-9));
  std::vector<double> ticks;
  for (int k = -n; k <= n; ++k) ticks.push_back(k * step);
  return ticks;
}

std::vector<double> range_ticks(double lo, double hi, std::size_t max_ticks, bool whole) {
  const double span = std::max(hi - lo, 1e-300);
  // step = m * 10^e; a tick k * m / 10^-e for e < 0 is the double nearest the decimal.
  auto tick = [](long k, double m, int e) {
    return e < 0 ? double(k) * m / std::pow(10.0, -e) : double(k) * m * std::pow(10.0, e);
  };
  for (int e = int(std::floor(std::log10(span))) - 1;; ++e) {
    for (double m : {1.0, 2.0, 2.5, 5.0}) {
      const double step = tick(1, m, e);
      if (whole && step < 1) continue;
      const long first = long(std::floor(lo / step + 1e-9));
      const long last = long(std::ceil(hi / step - 1e-9));
      if (last - first + 1 > long(max_ticks)) continue;
      std::vector<double> ticks;
      for (long k = first; k <= last; ++k) ticks.push_back(tick(k, m, e));
      return ticks;
    }
  }
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  while (decimals < 6 && std::abs(step * std::pow(10.0, decimals) -
                                  std::round(step * std::pow(10.0, decimals))) > 1e-9)
    ++decimals;
  if (std::abs(value) < 0.5 * step) value = 0;  // no "-0"
  return fixed(value, decimals);
}

BoxAxes::BoxAxes(double half, bool labels, bool grid)
    : half_(half),
      labels_(labels),
      grid_(grid),
      ticks_(axis_ticks(half)),
      axis_lines_(line_actor(axis_color())),
      grid_lines_(line_actor(grid_color())) {
  step_ = ticks_.size() > 1 ? ticks_[1] - ticks_[0] : half;
  for (std::size_t i = 0; i < 3 * (ticks_.size() + 1); ++i) {
    auto t = make_display_text("", 1, false);
    t->VisibilityOff();
    texts_.push_back(t);
  }
}

std::vector<vtkProp*> BoxAxes::props() const {
  std::vector<vtkProp*> out = {grid_lines_, axis_lines_};
  for (const auto& t : texts_) out.push_back(t);
  return out;
}

void BoxAxes::set_raster_visible(bool on) {
  axis_lines_->SetVisibility(on);
  grid_lines_->SetVisibility(on);
}

void BoxAxes::add_vector_geometry(VectorGeometry& out) const {
  for (const auto& s : segments_)
    out.axes.push_back(
        {s.a, s.b, s.grid ? grid_color() : axis_color(), s.grid ? 1.0 : edge_px_, s.grid});
}

void BoxAxes::place_text(std::size_t index, const std::string& text, int font_size, double x,
                         double y) {
  if (index >= texts_.size()) return;
  vtkTextActor* t = texts_[index];
  t->SetInput(text.c_str());
  t->GetTextProperty()->SetFontSize(font_size);
  t->SetDisplayPosition(int(std::lround(x)), int(std::lround(y)));
  t->VisibilityOn();
}

void BoxAxes::keep_clear(vtkRenderer* renderer, const std::vector<ScreenBox>& keys) {
  for (auto& t : texts_) {
    if (!t->GetVisibility()) continue;
    const ScreenBox label = text_box(t, renderer);
    if (std::any_of(keys.begin(), keys.end(),
                    [&](const ScreenBox& k) { return k.overlaps(label); }))
      t->VisibilityOff();
  }
}

void BoxAxes::layout(vtkRenderer* ren, const FrameMetrics& metrics) {
  const int font_px = metrics.font_px(0.019);
  const int font_size = metrics.font_size(font_px);  // VTK draws it font_px tall
  edge_px_ = std::max(1.0, 0.5 * metrics.line_px);
  segments_.clear();
  for (auto& t : texts_) t->VisibilityOff();
  auto* camera = ren->GetActiveCamera();
  Vec3 eye, dir;
  camera->GetPosition(eye.data());
  camera->GetDirectionOfProjection(dir.data());
  const bool parallel = camera->GetParallelProjection() != 0;
  const double h = half_;
  // Face (axis, sign) turns to the camera when its outward normal points at the eye.
  auto facing = [&](int axis, double sign) {
    const Vec3 n = unit(axis, sign);
    return parallel ? n.dot(-dir) > 0 : n.dot(eye - h * n) > 0;
  };

  std::size_t next_text = 0;
  if (labels_) {
    const double text_h = font_px;
    const double char_w = 0.58 * font_px;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(dir[a]) > 0.995) continue;  // seen end-on: a clutter of ticks in one spot
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      const Screen lo = project(ren, -h * unit(a, 1)), hi = project(ren, h * unit(a, 1));
      const bool runs_up = std::abs(hi.y - lo.y) > std::abs(hi.x - lo.x);
      // Candidate edges: the silhouette of the box (one adjacent face turned to
      // the camera, the other away); any edge if the view is edge-on.
      struct Edge {
        double sb, sc, key;
      };
      std::vector<Edge> edges, silhouette;
      for (double sb : {-1.0, 1.0})
        for (double sc : {-1.0, 1.0}) {
          const Screen m = project(ren, h * (sb * unit(b, 1) + sc * unit(c, 1)));
          Edge e{sb, sc, runs_up ? m.x : m.y};
          edges.push_back(e);
          if (facing(b, sb) != facing(c, sc)) silhouette.push_back(e);
        }
      const auto& pool = silhouette.empty() ? edges : silhouette;
      const Edge e = *std::min_element(pool.begin(), pool.end(),
                                       [](const Edge& l, const Edge& r) { return l.key < r.key; });
      const Vec3 offset = h * (e.sb * unit(b, 1) + e.sc * unit(c, 1));
      const Vec3 out = (e.sb * unit(b, 1) + e.sc * unit(c, 1)).normalized();
      segments_.push_back({offset - h * unit(a, 1), offset + h * unit(a, 1), false});
      // Where labels go on screen: away from the box, measured at the edge's middle.
      const Screen m0 = project(ren, offset), m1 = project(ren, offset + 0.1 * h * out);
      double ox = m1.x - m0.x, oy = m1.y - m0.y;
      const double len = std::hypot(ox, oy);
      if (len < 1e-6) {
        ox = 0;
        oy = -1;
      } else {
        ox /= len;
        oy /= len;
      }
      const double tick_world = 0.035 * h;
      const double tick_px = len * tick_world / (0.1 * h);
      double widest = 0;
      for (double t : ticks_) {
        const Vec3 p = offset + t * unit(a, 1);
        segments_.push_back({p, p + tick_world * out, false});
        const std::string label = tick_label(t, step_);
        const double w = char_w * double(label.size());
        widest = std::max(widest, w);
        const double reach =
            tick_px + 0.4 * text_h + 0.5 * (std::abs(ox) * w + std::abs(oy) * text_h);
        const Screen s = project(ren, p);
        place_text(next_text++, label, font_size, s.x + reach * ox, s.y + reach * oy);
      }
      // The title beyond the labels, at the middle of the edge.
      const std::string title = std::string(1, char('x' + a)) + " (rad)";
      const double tw = char_w * double(title.size());
      const double reach = tick_px + 0.9 * text_h + std::abs(ox) * widest + std::abs(oy) * text_h +
                           0.5 * (std::abs(ox) * tw + std::abs(oy) * text_h);
      const Screen s = project(ren, offset);
      place_text(next_text++, title, font_size, s.x + reach * ox, s.y + reach * oy);
    }
  }
  if (grid_) {
    const std::size_t labelled = segments_.size();
    // A grid line on a labelled edge would z-fight with it: the edge wins.
    auto on_edge = [&](const Vec3& p, const Vec3& q) {
      for (std::size_t i = 0; i < labelled; ++i) {
        const auto& e = segments_[i];
        if (((e.a - p).norm() < 1e-9 * h && (e.b - q).norm() < 1e-9 * h) ||
            ((e.a - q).norm() < 1e-9 * h && (e.b - p).norm() < 1e-9 * h))
          return true;
      }
      return false;
    };
    auto add = [&](const Vec3& p, const Vec3& q) {
      if (!on_edge(p, q)) segments_.push_back({p, q, true});
    };
    for (int a = 0; a < 3; ++a)
      for (double s : {-1.0, 1.0}) {
        // Faces turned well away; not the sides an axis-aligned view sees edge-on.
        if (facing(a, s) || unit(a, s).dot(dir) < 0.05) continue;
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const Vec3 base = h * unit(a, s);
        for (double t : ticks_) {
          add(base + t * unit(b, 1) - h * unit(c, 1), base + t * unit(b, 1) + h * unit(c, 1));
          add(base + t * unit(c, 1) - h * unit(b, 1), base + t * unit(c, 1) + h * unit(b, 1));
        }
        for (double e : {-1.0, 1.0}) {  // the face's border
          add(base + e * h * unit(b, 1) - h * unit(c, 1),
              base + e * h * unit(b, 1) + h * unit(c, 1));
          add(base + e * h * unit(c, 1) - h * unit(b, 1),
              base + e * h * unit(c, 1) + h * unit(b, 1));
        }
      }
  }

  set_lines(axis_lines_, segments_, false);
  set_lines(grid_lines_, segments_, true);
  axis_lines_->GetProperty()->SetLineWidth(float(edge_px_));
  grid_lines_->GetProperty()->SetLineWidth(1.0f);
}

}  // namespace rotavg::render::detail
