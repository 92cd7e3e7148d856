// The active subset in the window: its SubsetModel (mask, history, outlier
// flags), the Edit menu (Undo/Redo) and the Samples menu (Exclude Flagged
// Outliers, Exclude Selected Sample(s), Keep Only Selected, Include All,
// Invert Inclusion), and the recomputation when it changes: a SubsetJob off
// the GUI thread (with the confidence regions when the methods panel has
// them on), then the methods table, the scene (averages, dimmed excluded
// points), the sample table and the data panel's "K of N samples averaged"
// line with the equivalent command line.
#pragma once

#include <QObject>
#include <memory>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "rotavg/widgets/dataset.hpp"
#include "rotavg/widgets/subset_job.hpp"

class QMenu;
class QWidget;

namespace rotavg::widgets {

class DataPanel;
class MethodsPanel;
class SceneView;
class SubsetJob;
class SubsetModel;

class ActiveSubset : public QObject {
  Q_OBJECT
 public:
  // `window` parents the menus and the message of a refused change.
  ActiveSubset(SceneView* view, MethodsPanel* methods, DataPanel* data, QWidget* window);

  SubsetModel* model() const { return model_; }
  QMenu* edit_menu() const { return edit_; }
  QMenu* samples_menu() const { return samples_; }
  // A new data set: every sample, its own results (with regions when on).
  void set_dataset(std::shared_ptr<const Dataset> data);
  // Averages the subset again (the confidence regions were turned on, off or
  // to another level).
  void recompute();
  bool busy() const;
  // The latest results shown (those of the subset).
  const std::vector<MethodResult>& results() const { return *results_; }
  std::shared_ptr<const std::vector<MethodResult>> shared_results() const { return results_; }
  // The subset those results are of (one per sample; the mask may be newer while a job runs).
  const std::vector<bool>& shown_included() const { return shown_included_; }
  // The options of `rotavg average` that keep the subset, "all" for every sample.
  std::string selection_text() const;
  // `rotavg average FILE [read options] [subset options]`, as shown.
  QString command_line() const;
  // The direction Keep Positive/Negative Angles test about (Samples > Angle
  // Direction): "" the reference (highlighted) method's axis, "hinge-axis", or
  // "X,Y,Z", checked by the selection table's --angle-about; false (and a
  // message) when refused, the choice unchanged.
  bool set_angle_about(const std::string& about);
  // As the command gives it: the reference method's id for "".
  std::string angle_about() const;

 signals:
  // The table, scene and summary show new results: the scene wants drawing.
  void shown();
  void status_changed(const QString& text);
  void angle_about_changed();

 private:
  void build_menus(QWidget* window);
  void build_angle_menu(QWidget* window);
  void show_results(const std::shared_ptr<const SubsetOutcome>& outcome,
                    const std::vector<bool>& included);
  void update_summary();

  SceneView* view_;
  MethodsPanel* methods_;
  DataPanel* data_;
  SubsetModel* model_;
  SubsetJob* job_;
  QMenu* edit_ = nullptr;
  QMenu* samples_ = nullptr;
  std::string angle_about_;  // set_angle_about
  std::shared_ptr<const std::vector<MethodResult>> results_ =
      std::make_shared<std::vector<MethodResult>>();
  std::vector<bool> shown_included_;  // the subset the shown results are of
};

}  // namespace rotavg::widgets
