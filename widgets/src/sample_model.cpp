#include "rotavg/widgets/sample_model.hpp"

#include <QFont>
#include <cmath>
#include <limits>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/sample_residual.hpp"

namespace rotavg::widgets {

namespace {}

SampleModel::SampleModel(QObject* parent) : QAbstractTableModel(parent) {}

void SampleModel::set_dataset(std::shared_ptr<const Dataset> data) {
  beginResetModel();
  data_ = std::move(data);
  residual_result_ = nullptr;
  const std::string keep = residual_method_;
  residual_method_.clear();
  endResetModel();
  set_residual_method(keep);
}

void SampleModel::set_residual_method(const std::string& id) {
  residual_method_ = id;
  residual_result_ = nullptr;
  if (data_ && !id.empty()) {
    const MethodResult* r = data_->result(id);
    if (r && r->status != Status::failed) residual_result_ = r;
  }
  emit headerDataChanged(Qt::Horizontal, ResidualDeg, ResidualDeg);
  if (rowCount() > 0) emit dataChanged(index(0, ResidualDeg), index(rowCount() - 1, ResidualDeg));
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
  const std::size_t i = static_cast<std::size_t>(index.row());
  if (i >= set.size()) return {};
  if (role == Qt::TextAlignmentRole) {
    if (index.column() == Label || index.column() == Input) {
      return int(Qt::AlignLeft | Qt::AlignVCenter);
    }
    return int(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  const Quat& q = set.rotations[i];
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
        return tr("Geodesic angle from the selected method's average to the sample");
      default:
        return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Index:
      return tr("#");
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
