#include "rotavg/widgets/groups_model.hpp"

#include <cmath>

#include "rotavg/core/angles.hpp"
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

int GroupsModel::angle_column(const std::string& id) const {
  if (!analysis_ || analysis_->groups.empty()) return -1;
  const auto& results = analysis_->groups.front().results;
  for (std::size_t m = 0; m < results.size(); ++m)
    if (results[m].id == id) return first_method_column() + 2 * int(m);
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
  return first_method_column() + 2 * int(analysis_->groups.front().results.size());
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
  const int m = (c - first_method_column()) / 2;
  const MethodResult& r = g.results[std::size_t(m)];
  if ((c - first_method_column()) % 2 == 1) {  // status
    if (role == Qt::ToolTipRole) return QString::fromStdString(r.message);
    return QString::fromUtf8(to_string(r.status));
  }
  if (r.status == Status::failed || r.axis_only) return role == Qt::UserRole ? QVariant(-1.0) : "";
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
  const int m = (section - first_method_column()) / 2;
  const QString id = QString::fromStdString(analysis_->groups.front().results[std::size_t(m)].id);
  return (section - first_method_column()) % 2 ? tr("%1 status").arg(id) : tr("%1 (°)").arg(id);
}

}  // namespace rotavg::widgets
