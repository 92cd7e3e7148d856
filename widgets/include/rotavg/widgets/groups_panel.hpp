// The Groups dock: a table read with --group-by (ReadOptions::group_by) is
// averaged group by group off the GUI thread (request::analyse_groups on a
// Job), one row per group, sortable, with a filter box over the keys.
// Choosing a row opens that group alone (ReadOptions::group, the reader keeps
// only its rows): the window's cloud, averages, plot and regions are the group's.
#pragma once

#include <QDockWidget>
#include <QSize>
#include <QString>
#include <memory>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/widgets/job.hpp"

class QLabel;
class QMainWindow;
class QSpinBox;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace rotavg::request {
struct GroupedAnalysis;
}

namespace rotavg::widgets {

class GroupFigures;
class GroupsModel;
class LoadJob;

class GroupsPanel : public QDockWidget {
  Q_OBJECT
 public:
  // Docked on the left of `window`, hidden until a table with groups is opened.
  explicit GroupsPanel(QMainWindow* window);
  ~GroupsPanel() override;

  // With options.group_by and no options.group: shows the dock, averages
  // every group and then opens the first (group_chosen); true. Otherwise
  // hides the dock (another data set) and returns false.
  bool browse(const QString& path, const io::ReadOptions& options);
  void cancel_and_wait();
  // A chosen group is opened by `job`, and a failure (or a file that needs
  // its format chosen) is reported as `job` reports its own.
  void open_with(LoadJob* job);

  GroupsModel* model() const { return model_; }
  QSortFilterProxyModel* proxy() const { return proxy_; }
  QTableView* table() const { return table_; }
  QLineEdit* filter() const { return filter_; }
  // Small multiples: a figure of each of the first `count` groups shown (the
  // filter and sort as they are), to `pattern` with {key} (group_figures.hpp),
  // off the GUI thread; figures_done() when written. The Figures… button asks
  // for the name, `count` from the spin box beside it.
  void export_figures(const QString& pattern, int count, QSize size = {800, 600});
  // Shown only while browsing (a restored layout does not show it empty).
  void setVisible(bool visible) override;

 signals:
  // Open `path` read with `options`: one group (group set, group_by cleared).
  void group_chosen(const QString& path, const rotavg::io::ReadOptions& options);
  void groups_ready(int groups);
  void figures_done(int written, const QString& first);
  void failed(const QString& path, const QString& message);
  void format_needed(const QString& path, const rotavg::io::ReadOptions& options,
                     const QString& message);

 private:
  void on_done(JobOutcome<std::shared_ptr<const request::GroupedAnalysis>> out);
  void choose(const QModelIndex& proxy_index);

  GroupsModel* model_ = nullptr;
  QSortFilterProxyModel* proxy_ = nullptr;
  QTableView* table_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QLabel* status_ = nullptr;
  QSpinBox* figures_count_ = nullptr;
  GroupFigures* figures_ = nullptr;
  bool active_ = false;
  QString path_;
  QString chosen_;  // the key last opened (a sort keeps it current: no reload)
  io::ReadOptions options_;
  std::unique_ptr<Job<std::shared_ptr<const request::GroupedAnalysis>>> job_;
};

}  // namespace rotavg::widgets
