// Builders for the pieces of the figure. Internal to rotavg::render.
#pragma once

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::render::detail {

vtkSmartPointer<vtkLookupTable> make_colormap(double lo, double hi);

// One vertex per rotation vector: the cloud's points and cells.
vtkSmartPointer<vtkPolyData> make_cloud_geometry(const std::vector<Vec3>& points);

// The cloud's actor over `geometry` (shared, not copied): all its vertices,
// or those of the points in `only`; coloured through `lut` when `scalars`
// (one per point of `geometry`) is non-empty, else plain `plain`.
vtkSmartPointer<vtkActor> make_cloud(vtkPolyData* geometry, const std::vector<double>& scalars,
                                     vtkLookupTable* lut, double point_size,
                                     const std::vector<std::size_t>* only = nullptr,
                                     Rgb plain = cloud_color());

// Faint wire sphere (meridians and parallels) of the given radius, in ball_color().
vtkSmartPointer<vtkActor> make_ball(double radius);
inline Rgb ball_color() { return {0.80, 0.82, 0.86}; }

// A method's average: a solid marker (shape by method) at its rotation vector.
// `layer` (0 = front) breaks depth ties between methods that coincide, so the
// same one is on top in every rendering path.
vtkSmartPointer<vtkActor> make_marker(std::string_view id, const Vec3& position, double size,
                                      int layer);
// The average's axis as a line through the origin along `axis` (unit): the
// pieces [t0, t1] of [-1, 1] given, times half_length (one piece, or dashes).
vtkSmartPointer<vtkActor> make_axis_line(const Vec3& axis, double half_length, Rgb color, int layer,
                                         const std::vector<std::pair<double, double>>& pieces);

// The figure's typeface, DejaVu Sans (its Greek and maths signs: φ, π, ≤),
// from Debian's fonts-dejavu-core; VTK's built-in Arial and Courier, which
// have Latin-1 only, where that is not installed.
enum class Face { regular, bold, mono };
void set_face(vtkTextProperty* p, Face face);

// Text placed in display pixels (SetDisplayPosition), vertically centred;
// justification 0 left, 1 centre, 2 right.
vtkSmartPointer<vtkTextActor> make_display_text(const std::string& text, int justify, bool bold);

// Text in normalized viewport coordinates; justification 0 left, 1 centre,
// 2 right; vertical 0 bottom, 2 top.
vtkSmartPointer<vtkTextActor> make_text(const std::string& text, double x, double y, int justify,
                                        int vjustify, bool bold);

}  // namespace rotavg::render::detail
