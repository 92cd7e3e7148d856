// File > Save Session / Open Session: a `.rotavg.json` that gives back the
// same view and numbers. It holds the analysis request (the data file, its
// reading options, the active subset as selection options and the confidence
// level, each written and read through core's request tables), the figure
// request (render::figure_option_table(): the methods drawn, the camera and
// lens) and the window's layout. A file that is not such a session, or a
// value a table refuses, is reported with the file's name and nothing changes.
#pragma once

#include <memory>

#include "rotavg/widgets/export_action.hpp"

namespace rotavg::widgets {

class ActiveSubset;
class MainWindow;
class MethodsPanel;
class SceneView;

class Session : public ExportAction {
  Q_OBJECT
 public:
  // action() is Save Session (with a data set loaded), open_action() Open Session.
  Session(MainWindow* window, SceneView* view, MethodsPanel* methods, ActiveSubset* subset);

  QAction* open_action() const { return open_; }
  // Without dialogs. save() throws std::runtime_error (io::OutputError naming
  // the path). open() throws std::runtime_error naming the file and what is
  // wrong, before anything changes; else it opens the data file and restores
  // the subset and the camera once that has loaded.
  void save(const QString& path) const;
  void open(const QString& path);

 private:
  struct Pending;  // what is restored when the data set has loaded
  void run() override;
  void ask_open();
  void restore_after_load();

  MainWindow* main_;
  SceneView* view_;
  MethodsPanel* methods_;
  ActiveSubset* subset_;
  QAction* open_;
  std::shared_ptr<Pending> pending_;
};

}  // namespace rotavg::widgets
