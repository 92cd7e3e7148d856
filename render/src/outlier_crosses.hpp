// A cross (x) over each sample flagged as an outlier (issue 11): a shape, not
// only a colour, so flagged samples stand out in any colouring and in grey
// print. The crosses face the camera and keep their size on screen as the
// view zooms, so they are rebuilt when the camera moves. Internal to
// rotavg::render.
#pragma once

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstddef>
#include <memory>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "scene_part.hpp"

namespace rotavg::render::detail {

// The crosses' colour: crimson, apart from every method's and the colour maps.
inline Rgb outlier_color() { return {0.80, 0.0, 0.20}; }

class OutlierCrosses : public ScenePart {
 public:
  // The crosses over points (*phi)[i] for i in `flagged`; point_size: the
  // cloud's (pixels), which the crosses exceed.
  OutlierCrosses(std::shared_ptr<const std::vector<Vec3>> phi, std::vector<std::size_t> flagged,
                 double point_size);
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override;
  void add_vector_geometry(VectorGeometry& out) const override;
  bool in_front() const override { return true; }

 private:
  std::shared_ptr<const std::vector<Vec3>> phi_;
  std::vector<std::size_t> flagged_;
  double point_size_;
  std::vector<std::pair<Vec3, Vec3>> segments_;  // world, as of the last layout
  double line_px_ = 1.5;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkActor> actor_;
};

}  // namespace rotavg::render::detail
