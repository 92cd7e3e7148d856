// The Groups panel's table: one row per group of a GroupedAnalysis (a table
// read with --group-by), its key columns, its count and dropped rows, and
// each method's angle (deg), axis, residual RMS (deg) and status. Qt::UserRole holds the value
// sorted by (numbers as numbers); KeyRole the row's key as "--group" takes it.
#pragma once

#include <QAbstractTableModel>
#include <memory>

#include "rotavg/core/request/analyse_groups.hpp"

namespace rotavg::widgets {

class GroupsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  static constexpr int KeyRole = Qt::UserRole + 1;  // "Subject=1,Joint=2" (ReadOptions::group)

  explicit GroupsModel(QObject* parent = nullptr);
  void set_analysis(std::shared_ptr<const request::GroupedAnalysis> analysis);
  const request::GroupedAnalysis* analysis() const { return analysis_.get(); }
  // Each method's columns, in this order.
  enum Field { angle, axis, rms, status };
  static constexpr int kFields = 4;
  // The first method column (angle of method 0; its axis, RMS and status follow).
  int first_method_column() const;
  // The column of method `id`'s field, -1 when not computed.
  int method_column(const std::string& id, Field field) const;
  int angle_column(const std::string& id) const { return method_column(id, angle); }
  // "COL=VALUE,..." of group g: the reader keeps only its rows (ReadOptions::group).
  QString group_option(int g) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

 private:
  int keys() const;
  std::shared_ptr<const request::GroupedAnalysis> analysis_;
};

}  // namespace rotavg::widgets
