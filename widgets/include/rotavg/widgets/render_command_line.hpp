// The `rotavg-render` command that draws the figure the view shows: its data
// (as a file), the active subset, display options, methods, title and camera. Export Figure runs
// it (FigureJob), so an exported figure is the command line's, byte for byte.
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::widgets {

struct CameraPose {
  Vec3 position, focal, up;
  bool parallel = false;
  double view_angle = 30;     // degrees, perspective
  double parallel_scale = 1;  // half-height, parallel
};
CameraPose camera_pose(const render::Scene& scene);

struct FigureRequest {
  render::FigureFormat format = render::FigureFormat::png;
  int width = 1600, height = 1200;  // pixels, or points for PDF and EPS
  render::SceneOptions options;
  CameraPose camera;
  // The selection options of the active subset (e.g. --exclude-rows 3,17):
  // the figure averages what the view averages and dims the rest.
  QStringList selection;
};

// The selection options that keep the samples `included` flags (empty: all).
QStringList subset_arguments(const std::vector<bool>& included);

// `data` holds the samples as quat-wxyz (with weight and label columns when
// the set has them); the figure goes to `output`.
QStringList render_arguments(const QString& data, const QString& output,
                             const FigureRequest& request);

// rotavg-render next to this program, in ../libexec/rotavg/, or in the build
// tree; throws std::runtime_error when there is none.
QString render_program();

}  // namespace rotavg::widgets
