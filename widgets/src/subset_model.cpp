#include "rotavg/widgets/subset_model.hpp"

#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>
#include <stdexcept>

#include "rotavg/core/request/select.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::widgets {

// One change of the subset: the flags before and after.
class SubsetModel::Change : public QUndoCommand {
 public:
  Change(SubsetModel* model, std::vector<bool> before, std::vector<bool> after, const QString& text)
      : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
  void redo() override { model_->apply(after_); }
  void undo() override { model_->apply(before_); }

 private:
  SubsetModel* model_;
  std::vector<bool> before_, after_;
};

SubsetModel::SubsetModel(QObject* parent) : QObject(parent), history_(new QUndoStack(this)) {
  setObjectName("subset_model");
}

void SubsetModel::set_dataset(std::shared_ptr<const Dataset> data) {
  data_ = std::move(data);
  history_->clear();
  picked_.clear();
  flags_.reset();
  flags_note_.clear();
  const std::size_t n = data_ ? data_->input.set.size() : 0;
  included_.assign(n, true);
  count_ = n;
  if (data_) {
    // About ri-trim's mean, flagged with the data set off the GUI thread (LoadJob);
    // a data set made elsewhere is flagged here.
    std::string note = data_->outliers_note;
    flags_ = data_->flagged
                 ? data_->outliers
                 : outlier_flags_of(data_->input.set, data_->results, kOutlierLevel, note);
    flags_note_ = QString::fromStdString(note);
  }
  emit picked_changed();
  emit changed();
}

void SubsetModel::set_flags(std::optional<OutlierFlags> flags, const QString& note) {
  flags_ = std::move(flags);
  flags_note_ = note;
}

void SubsetModel::apply(const std::vector<bool>& included) {
  included_ = included;
  count_ = std::size_t(std::count(included_.begin(), included_.end(), true));
  emit changed();
}

bool SubsetModel::set_included(std::vector<bool> included, const QString& description) {
  if (!data_ || included.size() != included_.size()) {
    emit refused(tr("The subset does not fit the data set (%1 flags for %2 samples).")
                     .arg(included.size())
                     .arg(included_.size()));
    return false;
  }
  if (std::none_of(included.begin(), included.end(), [](bool b) { return b; })) {
    emit refused(
        tr("%1: no sample would be left to average; the subset is unchanged.").arg(description));
    return false;
  }
  if (included == included_) return true;  // nothing to undo
  history_->push(new Change(this, included_, std::move(included), description));
  return true;
}

bool SubsetModel::exclude_outside(const std::vector<std::size_t>& keep) {
  std::vector<bool> mask(included_.size(), false);
  for (std::size_t i : keep)
    if (i < mask.size()) mask[i] = true;
  return set_included(std::move(mask), tr("Keep %1 samples").arg(keep.size()));
}

bool SubsetModel::keep_angle_sign(const std::string& about, bool positive) {
  if (!data_) return false;
  request::SelectionRequest named;
  named.angle_about = about;
  (positive ? named.positive : named.negative) = true;
  const QString sign = positive ? tr("positive") : tr("negative");
  std::vector<bool> mask(data_->input.set.size(), false);
  try {  // the command's own selection, so the subset is the command's
    for (const std::size_t i : request::select(named, data_->input.set).index) mask[i] = true;
  } catch (const std::invalid_argument& e) {
    emit refused(tr("Keep the %1 angles about %2: %3")
                     .arg(sign, QString::fromStdString(about), QString::fromUtf8(e.what())));
    return false;
  }
  named_mask_ = mask;
  named_ = named;
  return set_included(std::move(mask),
                      tr("Keep the %1 angles about %2").arg(sign, QString::fromStdString(about)));
}

bool SubsetModel::exclude_flagged() {
  if (!flags_) {
    emit refused(tr("Exclude Flagged Outliers: %1.").arg(flags_note_));
    return false;
  }
  std::vector<bool> mask = included_;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (flags_->flagged[i]) mask[i] = false;
  // The flags are those of the samples averaged: `--exclude-outliers` beside the options that
  // chose them (all, or the angle test that made this subset) keeps the same samples.
  std::optional<request::SelectionRequest> named;
  if (all())
    named = request::SelectionRequest{};
  else if (named_ && included_ == named_mask_)
    named = *named_;
  if (named) {
    named->exclude_outliers = true;
    named_ = named;
    named_mask_ = mask;
  }
  return set_included(std::move(mask), tr("Exclude %1 flagged outliers").arg(flags_->count));
}

bool SubsetModel::exclude_picked() {
  std::vector<bool> mask = included_;
  for (std::size_t i : picked_) mask[i] = false;
  return set_included(std::move(mask),
                      tr("Exclude %n selected sample(s)", "", int(picked_.size())));
}

bool SubsetModel::keep_only_picked() {
  std::vector<bool> mask(included_.size(), false);
  for (std::size_t i : picked_) mask[i] = included_[i];
  return set_included(std::move(mask),
                      tr("Keep only %n selected sample(s)", "", int(picked_.size())));
}

bool SubsetModel::include_all() {
  return set_included(std::vector<bool>(included_.size(), true), tr("Include all samples"));
}

bool SubsetModel::invert() {
  std::vector<bool> mask = included_;
  mask.flip();
  return set_included(std::move(mask), tr("Invert the subset"));
}

void SubsetModel::set_picked(std::vector<std::size_t> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [this](std::size_t i) { return i >= included_.size(); }),
             rows.end());
  if (rows == picked_) return;
  picked_ = std::move(rows);
  emit picked_changed();
}

request::SelectionRequest SubsetModel::command_line_options() const {
  if (all()) return {};
  if (named_ && included_ == named_mask_) return *named_;
  if (flags_) {
    bool only_flags = true;
    for (std::size_t i = 0; i < included_.size() && only_flags; ++i)
      only_flags = included_[i] != bool(flags_->flagged[i]);
    if (only_flags) {
      request::SelectionRequest s;
      s.exclude_outliers = true;
      return s;
    }
  }
  return request::selection_keeping(included_);
}

}  // namespace rotavg::widgets
