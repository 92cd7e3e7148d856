// SampleModel's sort: the rows in the order of one column's numbers (a click
// on its header), the selection kept on its samples.
#include <QString>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void SampleModel::resort(int changed_column) {
  if (sort_column_ == changed_column) sort(sort_column_, sort_order_);
}

void SampleModel::sort(int column, Qt::SortOrder order) {
  if (!data_) return;
  const RotationSet& set = data_->input.set;
  const std::size_t n = set.size();
  sort_column_ = column;
  sort_order_ = order;
  const OutlierFlags* flags = subset_ ? subset_->flags() : nullptr;
  // One number per sample (NaN: none, sorted last either way); labels that are
  // not all numbers sort as text.
  std::vector<double> key(n, kNone);
  std::vector<QString> text;
  for (std::size_t i = 0; i < n && column >= 0; ++i) {
    const Quat& q = set.rotations[i];
    switch (column) {
      case Index:
        key[i] = double(i);
        break;
      case Subset:
        key[i] = subset_ && i < subset_->included().size() && !subset_->included()[i];
        break;
      case Outlier:
        if (flags && i < flags->score.size()) key[i] = flags->score[i];
        break;
      case Label:
        if (!set.times.empty()) {
          key[i] = set.times[i];
        } else if (i < set.labels.size()) {
          bool number = false;
          key[i] = QString::fromStdString(set.labels[i]).toDouble(&number);
          if (!number) text.resize(n);  // then every label as text
        }
        break;
      case Input:
      case AngleDeg:
        key[i] = rotation_angle(q);
        break;
      case PhiX:
      case PhiY:
      case PhiZ:
        key[i] = rotvec_from_quat(q)[column - PhiX];
        break;
      case Weight:
        key[i] = set.weight(i);
        break;
      case ResidualDeg:
        key[i] = residual(i);
        break;
      default:
        break;
    }
  }
  if (!text.empty())
    for (std::size_t i = 0; i < n && i < set.labels.size(); ++i)
      text[i] = QString::fromStdString(set.labels[i]);
  const bool up = order == Qt::AscendingOrder;
  const auto before = [&](std::uint32_t a, std::uint32_t b) {
    if (!text.empty()) return up ? text[a] < text[b] : text[b] < text[a];
    const bool na = std::isnan(key[a]), nb = std::isnan(key[b]);
    if (na || nb) return !na && nb;  // no value: last
    return up ? key[a] < key[b] : key[b] < key[a];
  };

  emit layoutAboutToBeChanged({}, QAbstractItemModel::VerticalSortHint);
  const QModelIndexList old = persistentIndexList();
  std::vector<std::size_t> samples;
  for (const QModelIndex& p : old) samples.push_back(sample_of(p.row()));
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), before);
  const bool identity = column < 0 || (column == Index && up);  // the file's order
  order_ = identity ? std::vector<std::uint32_t>{} : std::move(order);
  rank_.assign(order_.empty() ? 0 : n, 0);
  for (std::size_t r = 0; r < order_.size(); ++r) rank_[order_[r]] = std::uint32_t(r);
  QModelIndexList now;
  for (int k = 0; k < old.size(); ++k)
    now << index(row_of(samples[std::size_t(k)]), old[k].column());
  changePersistentIndexList(old, now);
  emit layoutChanged({}, QAbstractItemModel::VerticalSortHint);
}

}  // namespace rotavg::widgets
