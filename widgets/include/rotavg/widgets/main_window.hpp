// The rotavg-gui window: the interactive view in the middle, the methods and
// display panels on the right, the samples below. Loading and the averaging
// methods run off the GUI thread with progress and Cancel; bad input shows a
// dialog and keeps the previous data set.
#pragma once

#include <QMainWindow>
#include <QPointer>
#include <atomic>
#include <memory>
#include <optional>

#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/dataset.hpp"

class QLabel;
class QMenu;
class QMessageBox;
class QProgressBar;
class QPushButton;
class QTableView;
class QTimer;

namespace rotavg::widgets {

class DisplayPanel;
class MethodsPanel;
class SampleModel;
class SceneView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The one path every way of opening goes through (File > Open, recent,
  // samples, drag and drop, the command line). Asynchronous: see busy() and
  // the dataset_loaded / load_failed signals.
  void open_file(const QString& path, const io::ReadOptions& options = {});
  // Path of a bundled sample ("case1", "case2", "case3", "pendulum"),
  // generated into the cache directory when the data folder lacks it.
  static QString sample_path(const QString& name);

  bool busy() const { return job_ != nullptr; }
  void cancel();
  std::shared_ptr<const Dataset> dataset() const { return data_; }
  QString last_error() const { return last_error_; }

  SceneView* view() const { return view_; }
  MethodsPanel* methods_panel() const { return methods_; }
  DisplayPanel* display_panel() const { return display_; }
  QTableView* sample_table() const { return table_; }
  SampleModel* sample_model() const { return model_; }

  // Export Figure without dialogs: format from the extension; size for PNG.
  // Throws std::exception with the reason.
  void export_figure(const QString& path, int width, int height);
  // Export Results without dialogs: ".json" or ".csv". Throws on failure.
  void export_results(const QString& path);
  // Selects a sample in the table, the view and the status bar.
  void select_sample(std::optional<std::size_t> index);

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
  struct Job;

  void build_actions();
  void build_docks();
  void apply_dataset(std::shared_ptr<Dataset> data, std::shared_ptr<render::Scene> scene);
  void update_scene_options();
  void update_status_selection();
  void add_recent(const QString& path, const io::ReadOptions& options);
  void rebuild_recent_menu();
  void show_error(const QString& title, const QString& message);
  void finish_job();
  void poll_job();
  void load_settings();
  void save_settings() const;

  void on_open();
  void on_change_format();
  void on_export_figure();
  void on_export_results();
  void on_help_methods();
  void on_about();

  SceneView* view_ = nullptr;
  MethodsPanel* methods_ = nullptr;
  DisplayPanel* display_ = nullptr;
  SampleModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* data_summary_ = nullptr;
  QLabel* status_text_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QTimer* poll_timer_ = nullptr;
  QPointer<QMessageBox> error_box_;

  std::shared_ptr<const Dataset> data_;
  std::unique_ptr<Job> job_;
  std::optional<std::pair<QString, io::ReadOptions>> queued_;
  QString last_error_;
  bool waiting_frame_ = false;
  // The pi ball follows each data set (render::ball_suits) until the user sets it.
  bool ball_auto_ = true;
  bool syncing_selection_ = false;
};

}  // namespace rotavg::widgets
