// A cross (x) over each sample flagged as an outlier (issue 11): a shape, not
// only a colour, so flagged samples stand out in any colouring and in grey
// print. The crosses face the camera and keep their size on screen as the
// view zooms, so they are rebuilt when the camera moves. They never hide the
// data (issue 29): four arms from just outside the point's rim, sized and
// stroked with the point size, behind the points in depth, so the point under a
// cross stays in sight and a dense cloud of flags is a cloud with marks around
// it, not a solid disc. Internal to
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
  // cloud's (pixels), which the crosses exceed. While the camera moves, every
  // moving_step-th of them (the cloud's preview), never fewer than
  // kAlwaysCrossed.
  OutlierCrosses(std::shared_ptr<const std::vector<Vec3>> phi, std::vector<std::size_t> flagged,
                 double point_size, std::size_t moving_step = 1);
  void set_moving(bool moving) { moving_ = moving; }
  // The crosses of the last layout.
  std::size_t drawn() const { return segments_.size() / 4; }
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override;
  void add_vector_geometry(VectorGeometry& out) const override;

 private:
  std::shared_ptr<const std::vector<Vec3>> phi_;
  std::vector<std::size_t> flagged_;
  double point_size_;
  std::size_t moving_step_;
  bool moving_ = false;
  std::vector<std::pair<Vec3, Vec3>> segments_;  // world, as of the last layout
  double line_px_ = 1.5;
  vtkNew<vtkPolyData> data_;
  vtkNew<vtkActor> actor_;
};

}  // namespace rotavg::render::detail
