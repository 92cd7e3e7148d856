#include "confidence_part.hpp"

#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg::render::detail {
namespace {

constexpr int kRings = 12, kSegments = 24;  // the surfaces' grid
constexpr double kRegionOpacity = 0.25, kConeOpacity = 0.6;

// The region's boundary point for the unit vector u: e = D diag(s) u, phi = log(R exp(e)).
Vec3 boundary_point(const Quat& rotation, const Confidence& c, const Vec3& u) {
  const Vec3 e = c.directions * c.semi_axes.cwiseProduct(u);
  return rotvec_from_quat(rotation * quat_from_rotvec(e));
}

Vec3 unit_on_sphere(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
          std::cos(polar)};
}

vtkSmartPointer<vtkActor> translucent_actor(vtkPolyData* data, Rgb color, double opacity) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(color.r, color.g, color.b);
  p->SetOpacity(opacity);
  p->SetAmbient(0.5);
  p->SetDiffuse(0.6);
  p->SetSpecular(0.0);
  p->BackfaceCullingOff();
  return actor;
}

// Quads between rows of points (row r, column k at r * columns + k), closed around.
void add_band_cells(vtkCellArray* cells, int rows, int columns) {
  for (int r = 0; r + 1 < rows; ++r)
    for (int k = 0; k < columns; ++k) {
      const vtkIdType k1 = (k + 1) % columns;
      const vtkIdType quad[4] = {r * columns + k, r * columns + k1, (r + 1) * columns + k1,
                                 (r + 1) * columns + k};
      cells->InsertNextCell(4, quad);
    }
}

vtkSmartPointer<vtkActor> region_surface(const RegionToDraw& r, Rgb color) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int i = 0; i <= kRings; ++i)
    for (int k = 0; k < kSegments; ++k) {
      const Vec3 u = unit_on_sphere(kPi * i / kRings, 2 * kPi * k / kSegments);
      points->InsertNextPoint(boundary_point(r.rotation, r.region, u).data());
    }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  add_band_cells(cells, kRings + 1, kSegments);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(cells);
  return translucent_actor(data, color, kRegionOpacity);
}

// Two unit vectors perpendicular to `a` and to each other.
std::pair<Vec3, Vec3> perpendiculars(const Vec3& a) {
  const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = a.cross(helper).normalized();
  return {u, a.cross(u)};
}

// The point at `length` along the cone's generator at azimuth t (nappe sign +-1).
Vec3 cone_point(const Vec3& axis, double half_angle, double length, double t, double sign) {
  const auto [u, v] = perpendiculars(axis);
  const Vec3 dir =
      std::cos(half_angle) * axis + std::sin(half_angle) * (std::cos(t) * u + std::sin(t) * v);
  return sign * length * dir;
}

// Polylines as one line actor (the cones: a surface would fill the figure).
vtkSmartPointer<vtkActor> line_actor(const std::vector<std::vector<Vec3>>& lines, Rgb color) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const std::vector<Vec3>& line : lines) {
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const Vec3& p : line) cells->InsertCellPoint(points->InsertNextPoint(p.data()));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(cells);
  auto actor = translucent_actor(data, color, kConeOpacity);
  actor->GetProperty()->LightingOff();
  return actor;
}

}  // namespace

ConfidenceRegions::ConfidenceRegions(const std::vector<RegionToDraw>& regions, double cone_length) {
  for (const RegionToDraw& r : regions) {
    Drawn d;
    d.color = method_color(r.id);
    d.surface = region_surface(r, d.color);
    // The principal sections: the boundary in the plane of each pair of directions.
    for (int plane = 0; plane < 3; ++plane) {
      std::vector<Vec3> ring;
      for (int k = 0; k <= 2 * kSegments; ++k) {
        const double t = 2 * kPi * k / (2 * kSegments);
        Vec3 u = Vec3::Zero();
        u((plane + 1) % 3) = std::cos(t);
        u((plane + 2) % 3) = std::sin(t);
        ring.push_back(boundary_point(r.rotation, r.region, u));
      }
      d.outlines.push_back(std::move(ring));
    }
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    if (aa.angle > 1e-12 && to_degrees(r.region.axis_cone) <= kWidestConeDeg) {
      std::vector<std::vector<Vec3>> cone;
      for (double sign : {1.0, -1.0}) {
        std::vector<Vec3> rim;
        for (int k = 0; k <= kSegments; ++k) {
          const double t = 2 * kPi * k / kSegments;
          rim.push_back(cone_point(aa.axis, r.region.axis_cone, cone_length, t, sign));
        }
        cone.push_back(rim);
        for (int k = 0; k < 4; ++k) cone.push_back({Vec3::Zero(), rim[k * kSegments / 4]});
      }
      d.cone = line_actor(cone, d.color);
      d.outlines.insert(d.outlines.end(), cone.begin(), cone.end());
    }
    drawn_.push_back(std::move(d));
  }
}

std::vector<vtkProp*> ConfidenceRegions::props() const {
  std::vector<vtkProp*> out;
  for (const Drawn& d : drawn_) {
    out.push_back(d.surface);
    if (d.cone) out.push_back(d.cone);
  }
  return out;
}

void ConfidenceRegions::layout(vtkRenderer*, const FrameMetrics& metrics) {
  line_px_ = std::max(1.0, 0.5 * metrics.line_px);
  for (const Drawn& d : drawn_)
    if (d.cone) d.cone->GetProperty()->SetLineWidth(line_px_);
}

void ConfidenceRegions::set_raster_visible(bool on) {
  for (vtkProp* p : props()) p->SetVisibility(on);
}

void ConfidenceRegions::add_vector_geometry(VectorGeometry& out) const {
  for (const Drawn& d : drawn_)
    for (const std::vector<Vec3>& line : d.outlines)
      for (std::size_t k = 0; k + 1 < line.size(); ++k)
        out.lines.push_back({line[k], line[k + 1], d.color, line_px_, false});
}

}  // namespace rotavg::render::detail
