// The rotavg-gui window: the interactive view in the middle, the methods and
// display panels on the right, the samples and the plot below. It lays out the pieces and
// wires their signals; each piece owns its actions and state: LoadJob (the
// background read and averaging), ActiveSubset (the samples averaged, the
// Edit and Samples menus, the recomputation), RecentFilesMenu, SamplesMenu, FigureExport,
// ResultsExport, SelectionSync, HelpMenu, the panels. Bad input shows a dialog
// and keeps the previous data set.
#pragma once

#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/dataset.hpp"

class QLabel;
class QMessageBox;

namespace rotavg::widgets {

class ActiveSubset;
class DataPanel;
class DisplayPanel;
class DockLayout;
class ExportAction;
class FigureExport;
class GroupsPanel;
class LoadJob;
class MarkerChoice;
class MethodsPanel;
class PlotPanel;
class RecentFilesMenu;
class ResultsExport;
class SamplesExport;
class Session;
class SceneView;
class SelectionSync;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The one path every way of opening goes through (File > Open, recent,
  // samples, drag and drop, the command line). Asynchronous: see the
  // dataset_loaded / load_failed signals.
  void open_file(const QString& path, const io::ReadOptions& options = {});
  // Selects a sample in the table, the view and the status bar (--select).
  void select_sample(std::optional<std::size_t> index);
  // Looks from a named view (render::view_names(); --view).
  void apply_view(const std::string& name);
  // The panels where a new window of this size has them (View > Reset Layout).
  void reset_layout();

 signals:
  void dataset_loaded();
  void load_failed(const QString& message);
  void progress_changed(int percent);
  // The view has drawn a complete frame of the current data set.
  void frame_ready();

 protected:
  void closeEvent(QCloseEvent* e) override;
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

 private:
  void build_docks();
  void build_menus();
  void build_status_bar();
  void wire_load_job();
  void wire_plot();
  void apply_dataset(std::shared_ptr<Dataset> data, std::shared_ptr<render::Scene> scene);
  void update_scene_options();
  void show_error(const QString& title, const QString& message, const QString& informative);
  void load_settings();
  void save_settings() const;
  void on_open();
  void on_change_format();
  void ask_format(const QString& path, const io::ReadOptions& options);
  std::vector<ExportAction*> exports() const;

  SceneView* view_ = nullptr;
  MethodsPanel* methods_ = nullptr;
  DisplayPanel* display_ = nullptr;
  DataPanel* data_panel_ = nullptr;
  PlotPanel* plot_ = nullptr;
  DockLayout* docks_ = nullptr;
  GroupsPanel* groups_ = nullptr;
  LoadJob* job_ = nullptr;
  SelectionSync* selection_ = nullptr;
  ActiveSubset* subset_ = nullptr;
  FigureExport* figure_export_ = nullptr;
  ResultsExport* results_export_ = nullptr;
  SamplesExport* samples_export_ = nullptr;
  Session* session_ = nullptr;
  RecentFilesMenu* recent_ = nullptr;
  MarkerChoice* markers_ = nullptr;
  QLabel* status_text_ = nullptr;
  QPointer<QMessageBox> error_box_;

  std::shared_ptr<const Dataset> data_;
  std::vector<bool> brushed_;  // the subset the last brush made (its band stays while it holds)
  bool waiting_frame_ = false;
  // The pi ball follows each data set (render::ball_suits) until the user sets it.
  bool ball_auto_ = true;
};

}  // namespace rotavg::widgets
