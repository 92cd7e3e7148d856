#include "rotavg/widgets/groups_model.hpp"

#include <cmath>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::widgets {

namespace {
// A key cell sorts as a number when it is one ("10" after "9").
QVariant sort_value(const std::string& text) {
  bool ok = false;
  const double v = QString::fromStdString(text).toDouble(&ok);
  return ok ? QVariant(v) : QVariant(QString::fromStdString(text));
}
}  // namespace

GroupsModel::GroupsModel(QObject* parent) : QAbstractTableModel(parent) {}

void GroupsModel::set_analysis(std::shared_ptr<const request::GroupedAnalysis> analysis) {
  beginResetModel();
  analysis_ = std::move(analysis);
  endResetModel();
}

int GroupsModel::keys() const {
  return analysis_ && analysis_->input.groups ? int(analysis_->input.groups->columns.size()) : 0;
}

int GroupsModel::first_method_column() const { return keys() + 2; }

int GroupsModel::method_column(const std::string& id, Field field) const {
  if (!analysis_ || analysis_->groups.empty()) return -1;
  const auto& results = analysis_->groups.front().results;
  for (std::size_t m = 0; m < results.size(); ++m)
    if (results[m].id == id) return first_method_column() + kFields * int(m) + int(field);
  return -1;
}

QString GroupsModel::group_option(int g) const {
  if (!analysis_ || g < 0 || g >= rowCount()) return {};
  const io::RowGroups& groups = *analysis_->input.groups;
  QStringList parts;
  for (std::size_t c = 0; c < groups.columns.size(); ++c)
    parts << QString::fromStdString(groups.columns[c] + "=" + groups.keys[std::size_t(g)][c]);
  return parts.join(',');
}

int GroupsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !analysis_ ? 0 : int(analysis_->groups.size());
}

int GroupsModel::columnCount(const QModelIndex& parent) const {
  if (parent.isValid() || !analysis_ || analysis_->groups.empty()) return 0;
  return first_method_column() + kFields * int(analysis_->groups.front().results.size());
}

QVariant GroupsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !analysis_) return {};
  const request::GroupResult& g = analysis_->groups[std::size_t(index.row())];
  if (role == KeyRole) return group_option(index.row());
  if (role != Qt::DisplayRole && role != Qt::UserRole && role != Qt::ToolTipRole) return {};
  const int c = index.column();
  if (c < keys()) {
    const std::string& cell = g.key[std::size_t(c)];
    return role == Qt::UserRole ? sort_value(cell) : QVariant(QString::fromStdString(cell));
  }
  if (c == keys()) return qulonglong(g.selected());
  if (c == keys() + 1) {
    if (role == Qt::ToolTipRole)
      return tr("%1 rows with a missing cell, %2 not rotations").arg(g.missing).arg(g.invalid);
    return qulonglong(g.missing + g.invalid);
  }
  const int m = (c - first_method_column()) / kFields;
  const MethodResult& r = g.results[std::size_t(m)];
  const auto field = Field((c - first_method_column()) % kFields);
  if (field == status) {
    if (role == Qt::ToolTipRole) return QString::fromStdString(r.message);
    return QString::fromUtf8(to_string(r.status));
  }
  const bool none = r.status == Status::failed;
  if (field == axis) {  // the unit axis (hinge-axis's too); none when undefined
    const std::optional<Vec3> a = none ? std::nullopt : result_axis(r);
    if (!a) return role == Qt::UserRole ? QVariant(QString()) : QVariant(QStringLiteral("—"));
    const QString text = QStringLiteral("[%1, %2, %3]")
                             .arg((*a)(0), 0, 'f', 4)
                             .arg((*a)(1), 0, 'f', 4)
                             .arg((*a)(2), 0, 'f', 4);
    return text;
  }
  if (field == rms) {  // the residuals' RMS about the result (deg)
    if (none) return role == Qt::UserRole ? QVariant(-1.0) : "";
    const double deg = to_degrees(r.residual.rms);
    return role == Qt::UserRole ? QVariant(deg) : QVariant(QString::number(deg, 'f', 4));
  }
  if (none || r.axis_only) return role == Qt::UserRole ? QVariant(-1.0) : "";
  const double deg = to_degrees(rotation_angle(r.rotation));
  return role == Qt::UserRole ? QVariant(deg) : QVariant(QString::number(deg, 'f', 4));
}

QVariant GroupsModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole || !analysis_) return {};
  if (o == Qt::Vertical) return section + 1;
  if (section < keys())
    return QString::fromStdString(analysis_->input.groups->columns[std::size_t(section)]);
  if (section == keys()) return tr("count");
  if (section == keys() + 1) return tr("dropped");
  const int m = (section - first_method_column()) / kFields;
  const QString id = QString::fromStdString(analysis_->groups.front().results[std::size_t(m)].id);
  switch (Field((section - first_method_column()) % kFields)) {
    case angle:
      return tr("%1 (°)").arg(id);
    case axis:
      return tr("%1 axis").arg(id);
    case rms:
      return tr("%1 RMS (°)").arg(id);
    default:
      return tr("%1 status").arg(id);
  }
}

}  // namespace rotavg::widgets
