// What a Scene holds besides its VTK objects: the data set and its results,
// the flags on its samples, the options and the view still to fit. Copyable on
// purpose: Scene::clone() is one copy of it, and the set, results and point
// data behind the shared pointers stay shared, not copied. The extents the
// parts and the camera are sized by are derived here. Internal to
// rotavg::render.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation_set.hpp"
#include "rotavg/render/scene.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {

// At most this many samples flagged as outliers are crossed (every k-th of more).
constexpr std::size_t kMostCrosses = 5000;
// Up to this many flagged samples are all crossed, however thinned the cloud.
constexpr std::size_t kAlwaysCrossed = 100;

struct SceneData {
  std::shared_ptr<const RotationSet> set = std::make_shared<RotationSet>();
  std::shared_ptr<const std::vector<MethodResult>> results =
      std::make_shared<std::vector<MethodResult>>();
  std::shared_ptr<const std::vector<Vec3>> phi = std::make_shared<std::vector<Vec3>>();
  // One vertex per rotation vector, built with the data (off the GUI thread
  // when the GUI loads); every rebuild and every clone shares it.
  vtkSmartPointer<vtkPolyData> cloud_geometry = make_cloud_geometry({});
  double radius = 0.0;                // max |phi|
  std::vector<bool> included;         // empty: every sample is averaged (set_included)
  std::vector<std::size_t> outliers;  // flagged samples (set_outliers)
  std::string outliers_test;          // how they were flagged, for the legend
  SceneOptions options;
  // The named view the camera fits at the next frame, once the window's size is known.
  std::optional<std::string> pending_view = std::string("iso");

  const MethodResult* result(std::string_view id) const { return find_result(*results, id); }

  // A figure of at most options.max_points samples draws every k-th (1: all).
  std::size_t thinning_step() const;
  // The flagged samples crossed: all up to kAlwaysCrossed; more are thinned with
  // the cloud (every thinning_step()-th) and to at most kMostCrosses (they would
  // be a smear, rebuilt at each camera move); none while show_outliers is off.
  std::size_t crossing_step() const;
  std::vector<std::size_t> crossed_samples() const;

  // Half-length of the method axis lines.
  double line_half_length() const;
  // Half-size of the axes box: the pi ball when it is shown, else the content.
  double axes_half() const;
  // A cube around everything drawn (the camera's clipping range).
  std::array<double, 6> bounds() const;
  // A cube whose circumscribed sphere just holds the figure (the axes box's
  // corners, the method lines, the cloud): ResetCamera frames that sphere.
  std::array<double, 6> fit_bounds() const;
};

}  // namespace rotavg::render::detail
