#include "rotavg/widgets/sample_model.hpp"

#include <QApplication>
#include <QColor>
#include <QFont>
#include <QStyle>
#include <cmath>
#include <limits>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/sample_residual.hpp"
#include "rotavg/widgets/subset_model.hpp"
#include "rotavg/widgets/table_copy.hpp"

namespace rotavg::widgets {

SampleModel::SampleModel(QObject* parent) : QAbstractTableModel(parent) {}

void SampleModel::set_dataset(std::shared_ptr<const Dataset> data) {
  beginResetModel();
  data_ = std::move(data);
  order_.clear();
  rank_.clear();
  sort_column_ = -1;
  results_.reset();
  residual_result_ = nullptr;
  const std::string keep = residual_method_;
  residual_method_.clear();
  endResetModel();
  set_residual_method(keep);
}

const std::vector<MethodResult>& SampleModel::results() const {
  return results_ ? *results_ : data_->results;
}

void SampleModel::set_subset(const SubsetModel* subset) {
  subset_ = subset;
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, Count - 1));
  resort(Subset);
  resort(Outlier);
}

void SampleModel::set_results(std::shared_ptr<const std::vector<MethodResult>> results) {
  results_ = std::move(results);
  set_residual_method(residual_method_);
}

void SampleModel::set_residual_method(const std::string& id) {
  residual_method_ = id;
  residual_result_ = nullptr;
  if (data_ && !id.empty()) {
    const MethodResult* r = find_result(results(), id);
    if (r && r->status != Status::failed) residual_result_ = r;
  }
  emit headerDataChanged(Qt::Horizontal, ResidualDeg, ResidualDeg);
  if (rowCount() > 0) emit dataChanged(index(0, ResidualDeg), index(rowCount() - 1, ResidualDeg));
  resort(ResidualDeg);
}

double SampleModel::residual(std::size_t i) const {
  if (!residual_result_ || i >= data_->input.set.size()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return sample_residual(*residual_result_, data_->input.set.rotations[i]);
}

int SampleModel::rowCount(const QModelIndex& parent) const {
  if (parent.isValid() || !data_) return 0;
  return static_cast<int>(data_->input.set.size());
}

int SampleModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : Count;
}

QVariant SampleModel::data(const QModelIndex& index, int role) const {
  if (!data_ || !index.isValid()) return {};
  const auto& set = data_->input.set;
  if (index.row() < 0 || std::size_t(index.row()) >= set.size()) return {};
  const std::size_t i = sample_of(index.row());
  const bool excluded = subset_ && i < subset_->included().size() && !subset_->included()[i];
  const OutlierFlags* flags = subset_ ? subset_->flags() : nullptr;
  const bool flagged = flags && i < flags->flagged.size() && flags->flagged[i];
  if (role == Qt::TextAlignmentRole) {
    if (index.column() == Label || index.column() == Input || index.column() == Subset) {
      return int(Qt::AlignLeft | Qt::AlignVCenter);
    }
    return int(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role == Qt::ForegroundRole && excluded) return QColor(150, 150, 150);  // greyed
  if (role == Qt::DecorationRole && index.column() == Outlier && flagged)
    return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
  if (index.column() == Subset && (role == Qt::DisplayRole || role == Qt::ToolTipRole))
    return excluded
               ? (role == Qt::DisplayRole ? tr("excl.") : tr("Excluded: left out of the averages"))
               : QString();
  if (index.column() == Outlier && (role == Qt::DisplayRole || role == Qt::ToolTipRole)) {
    // No score: no flags, or a sample left out of the subset (the flags are the subset's).
    if (!flags || i >= flags->score.size() || std::isnan(flags->score[i])) return QString("—");
    const double v = flags->score[i];
    const QString score = QString::number(v, 'f', v < 100 ? 2 : 0);  // fits the column
    // Narrow, so the input column keeps its width: "!" and the icon mark a flag.
    if (role == Qt::DisplayRole) return flagged ? score + "!" : score;
    return tr("%1: Mahalanobis distance at ri-trim's mean: %2 (flagged above %3, level %4 for "
              "the samples averaged)")
        .arg(flagged ? tr("Flagged as an outlier") : tr("Not flagged"))
        .arg(score)
        .arg(flags->threshold, 0, 'f', 2)
        .arg(flags->level);
  }
  const Quat& q = set.rotations[i];
  if (role == kFullPrecisionRole) {  // Copy: as `rotavg average --samples` has them
    const auto full = [](double v) { return QString::number(v, 'g', 17); };
    switch (index.column()) {
      case PhiX:
      case PhiY:
      case PhiZ:
        return full(rotvec_from_quat(q)[index.column() - PhiX]);
      case AngleDeg:
        return full(rotation_angle(q) * kDegPerRad);
      case Weight:
        return full(set.weight(i));
      case ResidualDeg:
        return std::isnan(residual(i)) ? QVariant() : QVariant(full(residual(i) * kDegPerRad));
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  switch (index.column()) {
    case Index:
      return QString::number(i);
    case Label:
      return i < set.labels.size() ? QString::fromStdString(set.labels[i]) : QString();
    case Input:
      return QString::fromStdString(format_input(q, data_->input.format, data_->options.degrees));
    case PhiX:
    case PhiY:
    case PhiZ: {
      const Vec3 v = rotvec_from_quat(q);
      return QString::number(v[index.column() - PhiX], 'f', 5);
    }
    case AngleDeg:
      return QString::number(rotation_angle(q) * kDegPerRad, 'f', 3);
    case Weight:
      return QString::number(set.weight(i), 'g', 6);
    case ResidualDeg: {
      const double r = residual(i);
      return std::isnan(r) ? QString("—") : QString::number(r * kDegPerRad, 'f', 3);
    }
    default:
      return {};
  }
}

QVariant SampleModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal) return QAbstractTableModel::headerData(section, o, role);
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Input:
        return tr("The sample in the file's representation");
      case PhiX:
      case PhiY:
      case PhiZ:
        return tr("Rotation vector φ = angle × axis (Eq. 17), radians");
      case ResidualDeg:
        return tr(
            "Geodesic angle from the selected method's average (of the samples "
            "averaged) to the sample");
      case Subset:
        return tr("Whether the averages use the sample (Samples menu: exclude, include)");
      case Outlier:
        return tr(
            "Outlier score: the residual to ri-trim in robust sigmas; flagged (\"!\" and a "
            "warning icon) above the threshold of level 0.01, as rotavg average --samples");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Index:
      return tr("#");
    case Subset:
      return tr("subset");
    case Outlier:
      return tr("outlier");
    case Label:
      return tr("label / time");
    case Input:
      return data_ ? tr("input (%1)").arg(QString::fromStdString(data_->input.format))
                   : tr("input");
    case PhiX:
      return tr("φx (rad)");
    case PhiY:
      return tr("φy (rad)");
    case PhiZ:
      return tr("φz (rad)");
    case AngleDeg:
      return tr("angle (°)");
    case Weight:
      return tr("weight");
    case ResidualDeg:
      return residual_method_.empty()
                 ? tr("residual (°)")
                 : tr("residual to %1 (°)").arg(QString::fromStdString(residual_method_));
    default:
      return {};
  }
}

}  // namespace rotavg::widgets
