// Builders for the pieces of the figure: cloud, pi ball, axes, method markers
// and axis lines, legend, colour bar, text.
#include "scene_actors.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPlatonicSolidSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <filesystem>

#include "rotavg/core/angles.hpp"

namespace rotavg::render::detail {

namespace {
constexpr const char* kFontDir = "/usr/share/fonts/truetype/dejavu/";
}  // namespace

namespace {
const Rgb kText{0.15, 0.15, 0.15};

void set_color(vtkProperty* p, Rgb c) { p->SetColor(c.r, c.g, c.b); }
void set_color(vtkTextProperty* p, Rgb c) { p->SetColor(c.r, c.g, c.b); }

vtkSmartPointer<vtkActor> actor_for(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}
}  // namespace

vtkSmartPointer<vtkPolyData> make_cloud_geometry(const std::vector<Vec3>& points) {
  const auto n = static_cast<vtkIdType>(points.size());
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) pts->SetPoint(i, points[i].data());
  // One vertex cell per point, written straight into the cell array.
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(n + 1);
  conn->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) conn->SetValue(i, i);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, conn);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(pts);
  data->SetVerts(verts);
  return data;
}

vtkSmartPointer<vtkActor> make_cloud(vtkPolyData* geometry, const std::vector<double>& scalars,
                                     vtkLookupTable* lut, double point_size,
                                     const std::vector<std::size_t>* only, Rgb plain) {
  const vtkIdType n = geometry->GetNumberOfPoints();
  auto data = vtkSmartPointer<vtkPolyData>::New();  // shares the points (and cells)
  data->SetPoints(geometry->GetPoints());
  if (only) {  // a vertex per point drawn; the rest stay points, which the picker sees
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
    const auto k = static_cast<vtkIdType>(only->size());
    offsets->SetNumberOfValues(k + 1);
    conn->SetNumberOfValues(k);
    for (vtkIdType i = 0; i <= k; ++i) offsets->SetValue(i, i);
    for (vtkIdType i = 0; i < k; ++i) conn->SetValue(i, vtkIdType((*only)[std::size_t(i)]));
    auto verts = vtkSmartPointer<vtkCellArray>::New();
    verts->SetData(offsets, conn);
    data->SetVerts(verts);
  } else {
    data->SetVerts(geometry->GetVerts());
  }
  auto actor = actor_for(data);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (!scalars.empty() && lut) {
    auto values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName("value");
    values->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) values->SetValue(i, scalars[i]);
    data->GetPointData()->SetScalars(values);
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    mapper->SetLookupTable(lut);
    mapper->UseLookupTableScalarRangeOn();
  } else {
    set_color(actor->GetProperty(), plain);
  }
  actor->GetProperty()->SetPointSize(point_size);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  actor->GetProperty()->SetAmbient(0.45);  // shaded dots, colours close to the bar
  actor->GetProperty()->SetDiffuse(0.65);
  return actor;
}

vtkSmartPointer<vtkActor> make_ball(double radius) {
  // Meridians every 30 degrees and parallels every 30 degrees of latitude.
  constexpr int segments = 96;
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto add_circle = [&](auto point_at) {
    lines->InsertNextCell(segments + 1);
    for (int k = 0; k <= segments; ++k) {
      const Vec3 p = point_at(2 * kPi * k / segments);
      lines->InsertCellPoint(pts->InsertNextPoint(p.data()));
    }
  };
  for (int m = 0; m < 6; ++m) {
    const double lon = kPi * m / 6;
    add_circle([&](double t) {
      return Vec3(radius * std::cos(t) * std::cos(lon), radius * std::cos(t) * std::sin(lon),
                  radius * std::sin(t));
    });
  }
  for (int p = -2; p <= 2; ++p) {
    const double lat = kPi * p / 6, r = radius * std::cos(lat), z = radius * std::sin(lat);
    add_circle([&](double t) { return Vec3(r * std::cos(t), r * std::sin(t), z); });
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(pts);
  data->SetLines(lines);
  auto actor = actor_for(data);
  set_color(actor->GetProperty(), ball_color());
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetLineWidth(1);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> make_marker(std::string_view id, const Vec3& position, double size,
                                      int layer) {
  // A distinct shape per method, so markers differ without colour too.
  vtkSmartPointer<vtkPolyDataAlgorithm> source;
  auto solid = [&](int type) {
    auto s = vtkSmartPointer<vtkPlatonicSolidSource>::New();
    s->SetSolidType(type);
    source = s;
  };
  if (id == "eu-svd")
    solid(VTK_SOLID_CUBE);
  else if (id == "eu-pd")
    solid(VTK_SOLID_OCTAHEDRON);
  else if (id == "ri-m")
    solid(VTK_SOLID_ICOSAHEDRON);
  else if (id == "qaa")
    solid(VTK_SOLID_TETRAHEDRON);
  else if (id == "rva")
    solid(VTK_SOLID_DODECAHEDRON);
  else {
    auto s = vtkSmartPointer<vtkSphereSource>::New();
    s->SetThetaResolution(24);
    s->SetPhiResolution(16);
    s->SetRadius(0.5);
    source = s;
  }
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->Translate(position.data());
  transform->Scale(size, size, size);
  auto place = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
  place->SetInputConnection(source->GetOutputPort());
  place->SetTransform(transform);
  place->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(place->GetOutput());
  auto actor = actor_for(data);
  actor->GetMapper()->SetRelativeCoincidentTopologyPolygonOffsetParameters(0, 4.0 * layer);
  set_color(actor->GetProperty(), method_color(id));
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.75);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkActor> make_axis_line(const Vec3& axis, double half_length, Rgb color, int layer,
                                         const std::vector<std::pair<double, double>>& pieces) {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [t0, t1] : pieces) {
    const Vec3 a = t0 * half_length * axis, b = t1 * half_length * axis;
    const vtkIdType ids[2] = {pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data())};
    lines->InsertNextCell(2, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(pts);
  data->SetLines(lines);
  auto actor = actor_for(data);
  actor->GetMapper()->SetRelativeCoincidentTopologyLineOffsetParameters(0, 4.0 * layer);
  set_color(actor->GetProperty(), color);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetLineWidth(3);
  actor->PickableOff();
  return actor;
}

void set_face(vtkTextProperty* p, Face face) {
  static const char* const kFiles[] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf",
                                       "DejaVuSansMono.ttf"};
  static const bool installed = [] {
    for (const char* f : kFiles)
      if (!std::filesystem::exists(std::string(kFontDir) + f)) return false;
    return true;
  }();
  const int k = static_cast<int>(face);
  if (installed) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile((std::string(kFontDir) + kFiles[k]).c_str());
    // The file is the face; the flag still tells GL2PS which Helvetica to
    // name in vector figures.
    p->SetBold(face == Face::bold);
    return;
  }
  if (face == Face::mono)
    p->SetFontFamilyToCourier();
  else
    p->SetFontFamilyToArial();
  p->SetBold(face == Face::bold);
}

vtkSmartPointer<vtkTextActor> make_text(const std::string& text, double x, double y, int justify,
                                        int vjustify, bool bold) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->SetPosition(x, y);
  auto* p = actor->GetTextProperty();
  set_color(p, kText);
  set_face(p, bold ? Face::bold : Face::regular);
  p->SetBackgroundColor(1, 1, 1);  // readable where it overlaps the figure
  p->SetBackgroundOpacity(0.8);
  p->SetJustification(justify);
  p->SetVerticalJustification(vjustify);
  actor->PickableOff();
  return actor;
}

vtkSmartPointer<vtkTextActor> make_display_text(const std::string& text, int justify, bool bold) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  auto* p = actor->GetTextProperty();
  set_color(p, kText);
  set_face(p, bold ? Face::bold : Face::regular);
  p->SetJustification(justify);
  p->SetVerticalJustificationToCentered();
  actor->PickableOff();
  return actor;
}

}  // namespace rotavg::render::detail
