#include "world_parts.hpp"

#include <vtkCellArray.h>
#include <vtkMapper.h>
#include <vtkProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "box_axes.hpp"
#include "rotavg/core/angles.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {

Ball::Ball(double radius) : actor_(make_ball(radius)) {}

void Ball::layout(vtkRenderer*, const FrameMetrics& metrics) {
  width_px_ = std::max(1.0, std::round(metrics.unit / 1200));
  actor_->GetProperty()->SetLineWidth(width_px_);
}

void Ball::add_vector_geometry(VectorGeometry& out) const {  // the circles as segments
  auto* data = vtkPolyData::SafeDownCast(actor_->GetMapper()->GetInput());
  auto* cells = data->GetLines();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  cells->InitTraversal();
  while (cells->GetNextCell(n, ids))
    for (vtkIdType k = 0; k + 1 < n; ++k) {
      Vec3 a, b;
      data->GetPoint(ids[k], a.data());
      data->GetPoint(ids[k + 1], b.data());
      out.lines.push_back({a, b, ball_color(), width_px_, false});
    }
}

CloudColours cloud_colours(const RotationSet& set, const std::vector<Vec3>& phi, ColorBy by,
                           const MethodResult* residual_to, const std::vector<bool>& included) {
  // Angles in degrees, as the tables and the paper's figures give them.
  CloudColours c;
  switch (by) {
    case ColorBy::angle:
      c.title = "angle (°)";
      c.values.reserve(set.size());
      for (const auto& p : phi) c.values.push_back(to_degrees(p.norm()));
      break;
    case ColorBy::index:
      c.title = "sample index";
      c.values.reserve(set.size());
      for (std::size_t i = 0; i < set.size(); ++i) c.values.push_back(double(i));
      break;
    case ColorBy::residual: {
      const auto* m = residual_to;
      if (!m || m->status == Status::failed || set.size() == 0) break;
      c.title = "residual to\n" + m->id + " (°)";
      // An axis fit's residual: the angle by which each sample moves its axis.
      c.values = m->axis_only ? axis_residual_angles(set, *m->axis_only)
                              : residual_angles(set, m->rotation);
      for (double& v : c.values) v = to_degrees(v);
      break;
    }
    case ColorBy::none:
      break;
  }
  if (c.values.empty()) return c;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < c.values.size(); ++i)
    if (included.empty() || included[i])
      lo = std::min(lo, c.values[i]), hi = std::max(hi, c.values[i]);
  if (!(lo <= hi)) lo = hi = 0;  // nothing included: any range
  if (hi - lo < 1e-9) {          // one value: centre it on a readable range
    const double pad = by == ColorBy::index ? 0.5 : std::max(0.05, 0.05 * lo);
    lo -= pad;
    hi += pad;
  }
  c.ticks = range_ticks(lo, hi, 6, by == ColorBy::index);
  c.lut = make_colormap(c.ticks.front(), c.ticks.back());
  return c;
}

Cloud::Cloud(vtkPolyData* geometry, std::shared_ptr<const std::vector<Vec3>> points,
             std::vector<double> values, vtkSmartPointer<vtkLookupTable> lut, double point_size,
             std::shared_ptr<const std::vector<std::size_t>> only, Rgb plain)
    : points_(std::move(points)),
      only_(std::move(only)),
      plain_(plain),
      values_(std::move(values)),
      lut_(std::move(lut)),
      point_size_(point_size),
      actor_(make_cloud(geometry, values_, lut_, point_size, only_.get(), plain)) {
  const std::size_t n = only_ ? only_->size() : points_->size();
  if (n <= 2 * kPreviewPoints) return;
  const std::size_t step = (n + kPreviewPoints - 1) / kPreviewPoints;
  std::vector<Vec3> some;
  std::vector<double> some_values;
  for (std::size_t k = 0; k < n; k += step) {
    const std::size_t i = only_ ? (*only_)[k] : k;
    some.push_back((*points_)[i]);
    if (!values_.empty()) some_values.push_back(values_[i]);
  }
  preview_ = make_cloud(make_cloud_geometry(some), some_values, lut_, point_size, nullptr, plain);
  preview_->PickableOff();
  show();
}

void Cloud::set_behind() {
  // Points pushed back in depth: where a left-out sample and an averaged one
  // meet, the averaged one is on top.
  for (vtkActor* a : {actor_.Get(), preview_.Get()})
    if (a) a->GetMapper()->SetRelativeCoincidentTopologyPointOffsetParameter(40);
  actor_->PickableOff();
}

std::vector<vtkProp*> Cloud::props() const {
  if (preview_) return {actor_, preview_};
  return {actor_};
}

void Cloud::show() {
  actor_->SetVisibility(raster_ && !(moving_ && preview_));
  if (preview_) preview_->SetVisibility(raster_ && moving_);
}

void Cloud::set_raster_visible(bool on) {
  raster_ = on;
  show();
}

void Cloud::set_moving(bool moving) {
  moving_ = moving;
  show();
}

void Cloud::layout(vtkRenderer*, const FrameMetrics& metrics) {
  point_scale_ = metrics.point_scale;
  actor_->GetProperty()->SetPointSize(point_size_ * point_scale_);
  if (preview_) preview_->GetProperty()->SetPointSize(point_size_ * point_scale_);
}

void Cloud::add_vector_geometry(VectorGeometry& out) const {
  const std::size_t n = only_ ? only_->size() : points_->size();
  out.dots.reserve(out.dots.size() + n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = only_ ? (*only_)[k] : k;
    Rgb c = plain_;
    if (lut_) lut_->GetColor(values_[i], &c.r);
    out.dots.push_back({(*points_)[i], c, point_size_ / 2 * point_scale_, 0.0, false});
  }
}

std::vector<int> groups_within(std::size_t n, double within,
                               const std::function<double(std::size_t, std::size_t)>& distance) {
  std::vector<std::size_t> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = i;
  auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (distance(i, j) <= within) root[std::max(find(i), find(j))] = std::min(find(i), find(j));
  std::vector<int> group(n, -1), number(n, -1);
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = find(i);
    if (number[r] < 0) number[r] = next++;
    group[i] = number[r];
  }
  return group;
}

std::vector<std::pair<double, double>> line_pieces(int slot, int share) {
  if (share <= 1) return {{-1.0, 1.0}};
  constexpr int kDashCycles = 10;  // per half line
  const int n = 2 * kDashCycles * share;
  std::vector<std::pair<double, double>> out;
  for (int i = slot; i < n; i += share) out.push_back({-1 + 2.0 * i / n, -1 + 2.0 * (i + 1) / n});
  return out;
}

Averages::Averages(const std::vector<Average>& averages, double half_length, double marker_size)
    : half_length_(half_length), marker_size_(marker_size) {
  for (const auto& a : averages) {
    if (a.axis_only) {  // a line through the origin, no marker: there is no rotation to mark
      Drawn d{a.id, Vec3::Zero(), *a.axis_only, line_pieces(a.slot, a.share), nullptr, nullptr};
      d.line = make_axis_line(d.axis, half_length, method_color(a.id), a.layer, d.pieces);
      drawn_.push_back(std::move(d));
      continue;
    }
    const AxisAngle aa = axis_angle_from_quat(a.rotation);
    Drawn d{a.id,   rotvec_from_quat(a.rotation), aa.axis, line_pieces(a.slot, a.share), nullptr,
            nullptr};
    d.marker = make_marker(a.id, d.position, marker_size, a.layer);
    if (aa.angle > 1e-12 && !a.axis_undefined)
      d.line = make_axis_line(aa.axis, half_length, method_color(a.id), a.layer, d.pieces);
    drawn_.push_back(std::move(d));
  }
}

std::vector<vtkProp*> Averages::props() const {
  std::vector<vtkProp*> out;
  for (const auto& d : drawn_) {
    if (d.marker) out.push_back(d.marker);
    if (d.line) out.push_back(d.line);
  }
  return out;
}

void Averages::layout(vtkRenderer* renderer, const FrameMetrics& metrics) {
  line_px_ = metrics.line_px;
  // Zoomed in on the averages (their confidence regions), a marker of the
  // figure's size would cover the regions: it stays at most kMostMarkerPx.
  const double most_px = kMostMarkerPx * metrics.point_scale;
  for (auto& d : drawn_) {
    if (d.line) d.line->GetProperty()->SetLineWidth(line_px_);
    if (!d.marker) continue;
    const double px = marker_size_ / world_per_pixel(renderer, metrics, d.position);
    d.scale = px > most_px ? most_px / px : 1.0;
    d.marker->SetOrigin(d.position.data());
    d.marker->SetScale(d.scale);
  }
}

void Averages::set_raster_visible(bool on) {
  for (vtkProp* p : props()) p->SetVisibility(on);
}

void Averages::add_vector_geometry(VectorGeometry& out) const {
  for (const auto& d : drawn_) {
    const Rgb color = method_color(d.id);
    if (d.marker) out.dots.push_back({d.position, color, 0.0, 0.5 * d.scale * marker_size_, true});
    if (!d.line) continue;
    // Short pieces sort well against the points: a whole line in 24.
    constexpr int kSplit = 12;
    for (const auto& [t0, t1] : d.pieces) {
      const int split = d.pieces.size() == 1 ? 2 * kSplit : 1;
      for (int k = 0; k < split; ++k) {
        const Vec3 a = (t0 + (t1 - t0) * k / split) * half_length_ * d.axis;
        const Vec3 b = (t0 + (t1 - t0) * (k + 1) / split) * half_length_ * d.axis;
        out.lines.push_back({a, b, color, line_px_, false});
      }
    }
  }
}

}  // namespace rotavg::render::detail
