// The samples of a data set as a table model: index, whether the active
// subset averages it (excluded rows greyed, "excluded"), its outlier flag and
// score, label/time, the input representation, rotation vector, angle,
// weight and the residual to one method's average of the subset. Every value is computed when a row
// is drawn, so 10^6 rows cost no more than the data itself and switching the residual method is
// instant.
#pragma once

#include <QAbstractTableModel>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rotavg/widgets/dataset.hpp"

namespace rotavg::widgets {

class SubsetModel;

class SampleModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column {
    Index,
    Subset,   // "excluded" when the active subset leaves the sample out
    Outlier,  // the outlier score, with a flag icon and "outlier" when flagged
    Label,
    Input,
    PhiX,
    PhiY,
    PhiZ,
    AngleDeg,
    Weight,
    ResidualDeg,
    Count
  };

  explicit SampleModel(QObject* parent = nullptr);

  void set_dataset(std::shared_ptr<const Dataset> data);
  // The active subset (its flags and outlier flags) and the averages of it,
  // whose residuals the last column shows; null: every sample, the data
  // set's own results.
  void set_subset(const SubsetModel* subset);
  void set_results(std::shared_ptr<const std::vector<MethodResult>> results);
  // The averages shown: the subset's, else the data set's own.
  const std::vector<MethodResult>& results() const;
  std::shared_ptr<const Dataset> dataset() const { return data_; }
  // The method whose residuals fill the last column ("" for none).
  void set_residual_method(const std::string& id);
  const std::string& residual_method() const { return residual_method_; }
  // Residual of one sample to the residual method, radians (NaN when none).
  double residual(std::size_t i) const;
  // A click on a column's header sorts the rows by its numbers (labels as
  // numbers when they all are; no value last), stably; the sample of a row
  // and the row of a sample (the same until sorted; a new data set: unsorted).
  std::size_t sample_of(int row) const { return order_.empty() ? std::size_t(row) : order_[row]; }
  int row_of(std::size_t sample) const { return rank_.empty() ? int(sample) : int(rank_[sample]); }
  void sort(int column, Qt::SortOrder order = Qt::AscendingOrder) override;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

 private:
  std::shared_ptr<const Dataset> data_;
  std::shared_ptr<const std::vector<MethodResult>> results_;  // null: data_->results
  const SubsetModel* subset_ = nullptr;
  std::string residual_method_;
  const MethodResult* residual_result_ = nullptr;  // in data_; null: no column
  // The sort (sample_order.cpp): the sample of each row and the row of each
  // sample, both empty in the file's order; re-sorted when its column changes.
  std::vector<std::uint32_t> order_, rank_;
  int sort_column_ = -1;
  Qt::SortOrder sort_order_ = Qt::AscendingOrder;
  void resort(int changed_column);
};

}  // namespace rotavg::widgets
