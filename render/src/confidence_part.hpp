// The confidence regions of the averages (issue 11): each region of the
// error e (truth = average * exp(e)) mapped into rotation-vector coordinates,
// phi = log(R exp(e)), as a translucent surface around the average's marker
// (not a sphere: the map bends it), and the cone of the average's axis
// direction around its line. Internal to rotavg::render.
#pragma once

#include <vtkActor.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "rotavg/core/confidence_region.hpp"
#include "scene_part.hpp"

namespace rotavg::render::detail {

struct RegionToDraw {
  std::string id;  // the method, for its colour
  Quat rotation;   // the average
  Confidence region;
};

// Cones wider than this say little and would fill the figure: not drawn.
constexpr double kWidestConeDeg = 60;

class ConfidenceRegions : public ScenePart {
 public:
  // cone_length: how far the cones reach along the axis lines (their half length).
  ConfidenceRegions(const std::vector<RegionToDraw>& regions, double cone_length);
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override;
  // The regions as paths (their three principal sections) and the cones' lines.
  void add_vector_geometry(VectorGeometry& out) const override;

 private:
  struct Drawn {
    Rgb color;
    std::vector<std::vector<Vec3>> outlines;  // closed or open polylines, world
    vtkSmartPointer<vtkActor> surface;        // the region
    vtkSmartPointer<vtkActor> cone;           // rims and four lines; null when too wide
  };
  std::vector<Drawn> drawn_;
  double line_px_ = 1;
};

}  // namespace rotavg::render::detail
