// The interactive view of a rotavg::render::Scene: the same figure as
// `rotavg render`, turned with the mouse. Adds a highlight of the selected
// sample (not part of exported figures) and picking by click.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/vtk_view.hpp"

class vtkActor;
class vtkPolyData;

namespace rotavg::widgets {

class SceneView : public VtkView {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  render::Scene& scene() { return *scene_; }
  const render::Scene& scene() const { return *scene_; }

  // Shows a scene whose data was set elsewhere (on a worker thread, where
  // Scene::set_data of 10^6 samples does not stall the window). `set` is the
  // data it was given, kept for the highlight and screen positions.
  void adopt_scene(std::shared_ptr<render::Scene> scene, std::shared_ptr<const RotationSet> set);
  // The points of a large data set being opened, drawn while its averages
  // are computed: the view shows `scene` (no averages yet, `options`, the
  // automatic camera, the cloud thinned as while the camera moves: at most
  // 3*10^4 points) and picks nothing, until adopt_scene shows the whole
  // data set or drop_points_first goes back to the scene shown before (the
  // open was cancelled or failed), with its camera and selection.
  void show_points_first(std::shared_ptr<render::Scene> scene,
                         std::shared_ptr<const RotationSet> set,
                         const render::SceneOptions& options);
  void drop_points_first();
  bool showing_points_first() const { return held_ != nullptr; }
  // Throws std::invalid_argument as render::Scene::set_options does.
  void set_options(const render::SceneOptions& options);
  void reset_camera();
  void apply_view(const std::string& name);

  // Highlights one sample (or none) without changing the camera.
  void set_selected(std::optional<std::size_t> index);
  std::optional<std::size_t> selected() const { return selected_; }
  // Marks a set of samples (a box selection) with the same highlight; an
  // index past the data set is dropped.
  void set_marked(std::vector<std::size_t> rows);
  const std::vector<std::size_t>& marked() const { return marked_; }
  // The data set shown (empty before the first).
  const RotationSet& set() const { return *set_; }

  // The sample under a display position (VTK coordinates), as a click picks it.
  std::optional<std::size_t> pick(QPoint display);
  // Display position (VTK coordinates) of a sample's point, if in front of the camera.
  std::optional<QPoint> display_position(std::size_t index);

 signals:
  void sample_picked(std::size_t index);

 private:
  void on_clicked(QPoint display);
  void update_highlight();
  void swap_scene(std::shared_ptr<render::Scene> scene, std::shared_ptr<const RotationSet> set);
  struct Held {  // what show_points_first replaced
    std::shared_ptr<render::Scene> scene;
    std::shared_ptr<const RotationSet> set;
    std::optional<std::size_t> selected;
  };
  std::unique_ptr<Held> held_;

  std::shared_ptr<render::Scene> scene_;
  std::shared_ptr<const RotationSet> set_ = std::make_shared<RotationSet>();
  std::optional<std::size_t> selected_;
  std::vector<std::size_t> marked_;
  vtkActor* highlight_ = nullptr;
  vtkPolyData* marker_ = nullptr;
  vtkRenderer* overlay_ = nullptr;  // layer 1: the selection marker
};

}  // namespace rotavg::widgets
