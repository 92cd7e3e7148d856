// Where the scene's camera stands: shifted clear of the keys and text before
// every frame, fitted to a named view once the window's size is known, or
// placed by the caller (checked first). Internal to rotavg::render.
#pragma once

#include <string>

#include "rotavg/core/rotation.hpp"
#include "scene_data.hpp"
#include "scene_part.hpp"
#include "text_lines.hpp"

class vtkCamera;
class vtkRenderer;

namespace rotavg::render::detail {

// Before every frame: the figure's centre clear of the legend, the note and
// `results_text` (null: none), then data.pending_view fitted and cleared.
void place_camera(vtkRenderer* renderer, SceneData& data, const TextLines* results_text,
                  const FrameMetrics& metrics);

// The named view (views.hpp) framing the ball, the axes box, the method lines
// and the cloud of `data`.
void fit_camera(vtkRenderer* renderer, const SceneData& data, const std::string& view);

// Scene::set_camera: throws std::invalid_argument for coordinates that are not
// finite or beyond max_camera_coordinate, a position at the focal point, or an
// up vector that is zero or along the view.
void set_camera(vtkCamera* camera, const Vec3& position, const Vec3& focal, const Vec3& up);

}  // namespace rotavg::render::detail
