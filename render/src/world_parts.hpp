// The parts of the figure drawn in world coordinates: the ball of radius pi,
// the cloud of rotation vectors, and each method's average (a marker and its
// axis line). Internal to rotavg::render.
#pragma once

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/rotation_set.hpp"
#include "rotavg/render/scene.hpp"
#include "scene_part.hpp"

namespace rotavg::render::detail {

// A faint wire sphere: meridians and parallels.
class Ball : public ScenePart {
 public:
  explicit Ball(double radius);
  std::vector<vtkProp*> props() const override { return {actor_}; }
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override { actor_->SetVisibility(on); }
  void add_vector_geometry(VectorGeometry& out) const override;

 private:
  vtkSmartPointer<vtkActor> actor_;
  double width_px_ = 1;
};

// The cloud's colours: one value a sample, their map, and the colour bar's
// title and label format; no values and no map for a plain cloud.
struct CloudColours {
  std::vector<double> values;
  vtkSmartPointer<vtkLookupTable> lut;
  std::string title;
  std::vector<double> ticks;  // round values; the colour map spans the first to the last
};
// phi: the samples' rotation vectors; residual_to: for ColorBy::residual (a
// missing or failed result gives a plain cloud); included: empty, or the
// samples whose values the colour map spans (those averaged).
CloudColours cloud_colours(const RotationSet& set, const std::vector<Vec3>& phi, ColorBy by,
                           const MethodResult* residual_to, const std::vector<bool>& included = {});

// One dot per rotation vector (or per point in `only`), coloured through
// `lut` by `values` (one per point) when there is a lut, else plain `plain`.
class Cloud : public ScenePart {
 public:
  // `geometry` holds `points` as vertices (make_cloud_geometry); both are shared.
  Cloud(vtkPolyData* geometry, std::shared_ptr<const std::vector<Vec3>> points,
        std::vector<double> values, vtkSmartPointer<vtkLookupTable> lut, double point_size,
        std::shared_ptr<const std::vector<std::size_t>> only = nullptr, Rgb plain = cloud_color());
  // Drawn behind the other clouds where they overlap (the samples left out).
  void set_behind();
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override;
  // While the camera moves, a cloud of more than 2 kPreviewPoints samples
  // draws every k-th of them (at most kPreviewPoints), so that turning a 10^6
  // cloud stays fluid; the whole cloud again once it stops. llvmpipe draws
  // about 10^6 points a second (tests/bench_gui): 3*10^4 leave a drag of a
  // 10^6 cloud above 10 frames a second.
  void set_moving(bool moving);
  static constexpr std::size_t kPreviewPoints = 30000;
  // A dot a point (10^6 cost ~0.1 s): the scene asks only in the export's capture pass.
  void add_vector_geometry(VectorGeometry& out) const override;
  vtkActor* actor() const { return actor_; }  // for picking

 private:
  std::shared_ptr<const std::vector<Vec3>> points_;
  std::shared_ptr<const std::vector<std::size_t>> only_;  // null: every point
  Rgb plain_;
  std::vector<double> values_;
  vtkSmartPointer<vtkLookupTable> lut_;
  double point_size_;
  double point_scale_ = 1;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkActor> preview_;  // null for a small cloud
  bool raster_ = true, moving_ = false;
  void show();
};

struct Average {
  std::string id;
  Quat rotation;
  int layer;  // breaks depth ties between coinciding averages (make_marker)
  // Lines that lie on one another (axes within kSameAxisDeg) are drawn as
  // dashes in turn: this one is dash `slot` of every `share`.
  int slot = 0, share = 1;
  // An axis-only result (hinge-axis): its line through the origin, no marker.
  std::optional<Vec3> axis_only = std::nullopt;
  // The angle cannot be told from 0 (axis_trust.hpp): a marker, no axis line.
  bool axis_undefined = false;
};

// Axes closer than this are one line on screen at any figure size (0.5 deg
// at the line's end is about one line width at 1600 px).
constexpr double kSameAxisDeg = 0.5;
// Averages closer than this are one marker.
constexpr double kSameAverageDeg = 0.01;

// Groups of items at most `within` apart, transitively (single link):
// group[i] is the index of i's group, numbered in order of first members.
// `distance(i, j)` for i < j.
std::vector<int> groups_within(std::size_t n, double within,
                               const std::function<double(std::size_t, std::size_t)>& distance);

// The pieces of [-1, 1] that a line of `share` coinciding ones draws: the
// whole, or its dashes in turn (kDashCycles each, so every colour shows along
// the length).
std::vector<std::pair<double, double>> line_pieces(int slot, int share);

// Each average's marker at its rotation vector and its axis as a line
// through the origin (the paper's Figs. 1 and 4); an axis-only result's line
// and no marker.
class Averages : public ScenePart {
 public:
  // half_length: the lines'; marker_size: the markers' diameter (world).
  Averages(const std::vector<Average>& averages, double half_length, double marker_size);
  std::vector<vtkProp*> props() const override;
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  void set_raster_visible(bool on) override;
  void add_vector_geometry(VectorGeometry& out) const override;
  bool in_front() const override { return true; }

 private:
  struct Drawn {
    std::string id;
    Vec3 position;                                  // the rotation vector
    Vec3 axis;                                      // unit
    std::vector<std::pair<double, double>> pieces;  // of the line (line_pieces)
    vtkSmartPointer<vtkActor> marker, line;  // no line for the identity, no marker for an axis
    double scale = 1;                        // of the marker in this frame (layout)
  };
  static constexpr double kMostMarkerPx = 20;  // about twice a full view's marker
  std::vector<Drawn> drawn_;
  double half_length_, marker_size_;
  double line_px_ = 2;
};

}  // namespace rotavg::render::detail
