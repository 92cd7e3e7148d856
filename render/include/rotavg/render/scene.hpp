// The VTK figure of a rotation set and its averages: the rotation-vector point
// cloud inside the ball of radius pi, labelled axes, each method's average as a
// marker and an axis line, legend, colour bar, title. Owns a vtkRenderer only:
// no window, no Qt, so `rotavg render` and the GUI show the same scene.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/rotation_set.hpp"

class vtkRenderWindow;
class vtkRenderer;

namespace rotavg::render {

enum class ColorBy { angle, residual, index, none };

// Parses "angle", "residual:ID", "index", "none"; sets residual_method for
// "residual:ID". Throws std::invalid_argument naming the bad value.
ColorBy parse_color_by(std::string_view text, std::string* residual_method);

// Bounds of SceneOptions::point_size and axis_length (Scene::set_options
// refuses values outside (0, max]).
inline constexpr double max_point_size = 100;   // pixels
inline constexpr double max_axis_length = 100;  // multiples of the cloud radius
// Scene::set_camera refuses a position or focal point farther out on any axis.
inline constexpr double max_camera_coordinate = 1e6;

struct SceneOptions {
  std::vector<std::string> methods;  // ids whose averages are drawn, in this order
  ColorBy color_by = ColorBy::angle;
  std::string residual_method = "ri-rv";  // for ColorBy::residual
  double point_size = 4;                  // pixels; grows in proportion in images over 900 px
  bool show_ball = true, show_axes = true, show_grid = true, show_legend = true;
  bool show_note = true;  // what the points are, at the top left
  bool show_results_text = false;
  bool show_outliers = true;  // a cross over each flagged sample (Scene::set_outliers)
  double axis_length = 1.3;   // method axis lines, as a multiple of the cloud radius
  // > 0: a larger cloud is drawn as every k-th sample, at most this many (a vector
  // figure of 10^6 dots runs to hundreds of MB); the averages stay those of all
  // samples, and the legend says so.
  std::size_t max_points = 0;
  std::string title;  // invalid UTF-8 and XML-forbidden controls become U+FFFD
};

struct Rgb {
  double r, g, b;  // 0..1
};

// One fixed colour-blind-safe colour per method id (Okabe-Ito palette), used
// by the scene, the GUI's swatches and the legend. Unknown ids get grey.
Rgb method_color(std::string_view id);
// Colour of the plain point cloud (ColorBy::none).
Rgb cloud_color();
// Colour of the samples left out of the averages (Scene::set_included).
Rgb excluded_color();

// The named views: "iso", "+x", "-x", "+y", "-y", "+z", "-z".
const std::vector<std::string>& view_names();

// Whether the ball of radius pi helps a figure of a cloud of this radius: it
// does once the cloud reaches half-way to it; a smaller cloud drawn inside it
// is lost, so figures of it frame the data instead (as the paper's Fig. 4).
bool ball_suits(double cloud_radius);

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // `results` may hold any methods; those named in SceneOptions::methods are
  // drawn. A method with status failed is named in the legend as failed and
  // not drawn. The data is shared with clones, not copied again.
  void set_data(const RotationSet& set, const std::vector<MethodResult>& results);
  // New results for the same data: the cloud's geometry is kept (a large
  // set's points are not converted again).
  void set_results(const std::vector<MethodResult>& results);
  // Which samples the averages use: empty (all), or one flag per sample of
  // the data. The others stay in the figure, dimmed (excluded_color(),
  // smaller, under the rest), and the legend says "K of N samples averaged".
  // The results are the caller's: those of the included subset. Throws
  // std::invalid_argument for a mask of another size; set_data clears it.
  void set_included(std::vector<bool> included);
  const std::vector<bool>& included() const;
  // The samples flagged as outliers (of the whole data set), crossed while
  // SceneOptions::show_outliers holds; the legend says how many and by which
  // test. Throws std::invalid_argument for flags of another size; set_data
  // clears them.
  void set_outliers(const OutlierFlags& flags);
  std::size_t outliers_crossed() const;  // with the current options
  // Throws std::invalid_argument for a non-positive point size or axis length;
  // a residual colouring whose method has no result (or failed) is drawn as
  // ColorBy::none.
  void set_options(const SceneOptions& options);
  const SceneOptions& options() const;

  // The figure's renderer (layer 0: its camera, picking, display coordinates).
  vtkRenderer* renderer() const;
  // Puts the scene's renderers into `window` (layer 0 and the front layer 1,
  // which draws the averages over the cloud), or takes them out.
  void add_to(vtkRenderWindow* window) const;
  void remove_from(vtkRenderWindow* window) const;

  // Automatic camera: iso direction, the cloud, the pi ball and every axis
  // line in view.
  void reset_camera();
  // Throws std::invalid_argument for a name not in view_names().
  void apply_view(std::string_view name);
  void set_camera(const Vec3& position, const Vec3& focal, const Vec3& up);

  // The sample under display coordinates (VTK convention: origin bottom-left)
  // of the window the renderer is in, if any.
  std::optional<std::size_t> pick_sample(int x, int y);

  // While the camera moves (a drag in the window), a large cloud is drawn
  // thinned, every k-th sample up to 3*10^4; whole again when it stops.
  // Figures and snapshots (clone()) are always of the whole cloud.
  void set_moving(bool moving);

  // Radius of the cloud (max |phi| over the samples; 0 for no data), radians.
  double cloud_radius() const;

  // A new scene with the same data (shared, not copied), options and camera,
  // for rendering into another window (snapshots) without touching this one.
  std::unique_ptr<Scene> clone() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotavg::render
