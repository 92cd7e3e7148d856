// The active subset of the window: which samples the averages use (one flag
// per sample), its history (a QUndoStack: Edit > Undo/Redo), the outlier
// flags of the whole set (about its ri-trim mean, as `rotavg average
// --samples` flags them) and the samples picked in the view or the table.
// An empty subset is refused (refused()), never averaged.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "rotavg/core/outliers.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/widgets/dataset.hpp"

class QUndoStack;

namespace rotavg::widgets {

class SubsetModel : public QObject {
  Q_OBJECT
 public:
  explicit SubsetModel(QObject* parent = nullptr);

  // A new data set: every sample included, the history cleared, its flags.
  void set_dataset(std::shared_ptr<const Dataset> data);
  std::shared_ptr<const Dataset> dataset() const { return data_; }
  // One flag per sample of the data set.
  const std::vector<bool>& included() const { return included_; }
  std::size_t count() const { return count_; }  // included samples
  bool all() const { return count_ == included_.size(); }
  // The flags at kOutlierLevel of the samples averaged (set_flags: the subset job's),
  // one per sample of the data set; null when ri-trim failed (why: flags_note()).
  const OutlierFlags* flags() const { return flags_ ? &*flags_ : nullptr; }
  QString flags_note() const { return flags_note_; }
  // The flags of the subset now averaged (SubsetJob): those exclude_flagged() leaves out.
  void set_flags(std::optional<OutlierFlags> flags, const QString& note);
  static constexpr double kOutlierLevel = 0.01;  // `--outlier-level`'s default
  QUndoStack* history() const { return history_; }
  // The samples picked (a click, a row, a box in the view), sorted.
  const std::vector<std::size_t>& picked() const { return picked_; }
  // The selection of `rotavg average` that keeps this subset (none for all):
  // the angle test that made it, --exclude-outliers when it is the flagged
  // ones left out, else --exclude-rows LIST.
  request::SelectionRequest command_line_options() const;

 public slots:
  // Makes `included` the subset, undoably, under the name `description`
  // ("Exclude 3 samples"); false (and refused()) when it keeps no sample or
  // does not fit the data set. The plot dock's brush: one call.
  bool set_included(std::vector<bool> included, const QString& description);
  // Keeps only the rows in `keep` (e.g. a time range brushed in a plot).
  bool exclude_outside(const std::vector<std::size_t>& keep);
  bool exclude_flagged();
  // The paper's step in test case 4: keeps the samples whose twist angle about
  // `about` has the sign asked for, as `rotavg average --angle-about ABOUT
  // --positive|--negative` keeps them (request::select): ABOUT a method's id
  // (the axis of its average over the whole set), hinge-axis or X,Y,Z.
  bool keep_angle_sign(const std::string& about, bool positive);
  bool exclude_picked();
  bool keep_only_picked();
  bool include_all();
  bool invert();
  void set_picked(std::vector<std::size_t> rows);

 signals:
  // The subset changed (a change, an undo or a redo, a new data set).
  void changed();
  void picked_changed();
  void refused(const QString& message);

 private:
  class Change;
  void apply(const std::vector<bool>& included);  // from the history's commands

  std::shared_ptr<const Dataset> data_;
  std::vector<bool> included_;
  std::size_t count_ = 0;
  std::optional<OutlierFlags> flags_;
  QString flags_note_;
  std::vector<std::size_t> picked_;
  // The command-line options of a subset made by an option of its own (the
  // angle test) rather than by rows: shown while that subset is the active one.
  std::vector<bool> named_mask_;
  std::optional<request::SelectionRequest> named_;
  QUndoStack* history_;
};

}  // namespace rotavg::widgets
