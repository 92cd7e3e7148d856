#include "rotavg/widgets/marker_chooser.hpp"

#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <sstream>

#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/marker_preview.hpp"

namespace rotavg::widgets {

namespace {
std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}
}  // namespace

MarkerChooser::MarkerChooser(const QString& path, const MarkerTrajectories& data,
                             const MarkerSurvey& survey, const io::ReadOptions& options,
                             QWidget* parent)
    : QDialog(parent), base_(options), survey_(survey), labels_(data.labels) {
  setObjectName("marker_chooser");
  setWindowTitle(tr("Markers of %1").arg(QFileInfo(path).fileName()));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(
      tr("%1 holds %2 markers over %3 frames: choose the rigid segment to fit (as `rotavg "
         "average --markers`). Clusters found in the data:")
          .arg(QFileInfo(path).fileName())
          .arg(data.markers())
          .arg(data.frames),
      this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  clusters_ = new QListWidget(this);
  clusters_->setObjectName("marker_clusters");
  for (const RigidCluster& c : survey_.clusters) {
    clusters_->addItem(tr("%1  —  %2 markers, radius %3 mm, distance spread %4 mm")
                           .arg(QString::fromStdString(c.list()))
                           .arg(c.markers.size())
                           .arg(c.rms_radius_mm, 0, 'f', 0)
                           .arg(c.spread_mm, 0, 'f', 2));
  }
  clusters_->setMaximumHeight(130);
  layout->addWidget(clusters_);

  auto* middle = new QHBoxLayout;
  auto* left = new QVBoxLayout;
  filter_ = new QLineEdit(this);
  filter_->setObjectName("marker_filter");
  filter_->setPlaceholderText(tr("filter the labels…"));
  filter_->setClearButtonEnabled(true);
  left->addWidget(filter_);
  list_ = new QListWidget(this);
  list_->setObjectName("marker_labels");
  for (const MarkerEntry& m : survey_.markers) {
    QString text = tr("%1   gaps %2%")
                       .arg(QString::fromStdString(m.label))
                       .arg(m.gap_fraction * 100.0, 0, 'f', 0);
    auto* item = new QListWidgetItem(text, list_);
    item->setData(Qt::UserRole, QString::fromStdString(m.label));
    if (m.model_output) {  // rigid by construction: never a segment
      item->setText(text + tr("   (model output)"));
      item->setFlags(item->flags() & ~Qt::ItemIsEnabled);
    } else {
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(Qt::Unchecked);
    }
  }
  left->addWidget(list_);
  middle->addLayout(left, 1);
  preview_ = new MarkerPreview(this);
  std::vector<Vec3> first(data.markers(), Vec3::Zero());
  std::vector<bool> seen(data.markers(), false);
  for (std::size_t i = 0; i < data.markers(); ++i) {  // each marker where first seen
    for (std::size_t f = 0; f < data.frames && !seen[i]; ++f) {
      if (!data.seen(f, i)) continue;
      first[i] = data.at(f, i);
      seen[i] = true;
    }
  }
  preview_->set_points(std::move(first), std::move(seen));
  middle->addWidget(preview_, 1);
  layout->addLayout(middle, 1);

  auto* form = new QFormLayout;
  relative_ = new QComboBox(this);
  relative_->setObjectName("relative_to");
  relative_->setToolTip(
      tr("Each frame's rotation in the frame of this cluster (the joint's, "
         "as `--relative-to`)"));
  relative_->addItem(tr("none (the lab's frame)"), QString());
  for (const RigidCluster& c : survey_.clusters) {
    const QString list = QString::fromStdString(c.list());
    relative_->addItem(list, list);
  }
  if (!options.relative_to.empty()) {
    const QString r = QString::fromStdString(options.relative_to);
    if (relative_->findData(r) < 0) relative_->addItem(r, r);
    relative_->setCurrentIndex(relative_->findData(r));
  }
  form->addRow(tr("Relative to"), relative_);
  layout->addLayout(form);
  verdict_ = new QLabel(this);
  verdict_->setObjectName("marker_verdict");
  layout->addWidget(verdict_);
  load_ = FormatDialog::add_load_buttons(this, layout);

  connect(filter_, &QLineEdit::textChanged, this, &MarkerChooser::apply_filter);
  connect(list_, &QListWidget::itemChanged, this, [this] { update_choice(); });
  connect(clusters_, &QListWidget::currentRowChanged, this, &MarkerChooser::pick_cluster);
  connect(relative_, &QComboBox::currentIndexChanged, this, [this] { update_choice(); });
  check_labels(split_list(options.markers));
  filter_->setFocus();  // not the clusters: focus would pick the first one
  resize(860, 620);
}

void MarkerChooser::pick_cluster(int k) {
  if (k < 0 || std::size_t(k) >= survey_.clusters.size()) return;
  if (clusters_->currentRow() != k) {
    const QSignalBlocker block(clusters_);
    clusters_->setCurrentRow(k);
  }
  check_labels(survey_.clusters[std::size_t(k)].labels);
}

void MarkerChooser::check_labels(const std::vector<std::string>& labels) {
  {
    const QSignalBlocker block(list_);
    for (int i = 0; i < list_->count(); ++i) {
      QListWidgetItem* item = list_->item(i);
      if (!(item->flags() & Qt::ItemIsUserCheckable)) continue;
      const std::string l = item->data(Qt::UserRole).toString().toStdString();
      const bool on = std::find(labels.begin(), labels.end(), l) != labels.end();
      item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
  }
  update_choice();
}

void MarkerChooser::apply_filter(const QString& text) {
  for (int i = 0; i < list_->count(); ++i) {
    QListWidgetItem* item = list_->item(i);
    item->setHidden(!item->data(Qt::UserRole).toString().contains(text, Qt::CaseInsensitive));
  }
}

std::vector<bool> MarkerChooser::mask_of(const std::vector<std::string>& labels) const {
  std::vector<bool> mask(labels_.size(), false);
  for (std::size_t i = 0; i < labels_.size(); ++i)
    mask[i] = std::find(labels.begin(), labels.end(), labels_[i]) != labels.end();
  return mask;
}

io::ReadOptions MarkerChooser::options() const {
  io::ReadOptions o = base_;
  std::string list;
  for (int i = 0; i < list_->count(); ++i) {
    const QListWidgetItem* item = list_->item(i);
    if (item->checkState() != Qt::Checked) continue;
    list += (list.empty() ? "" : ",") + item->data(Qt::UserRole).toString().toStdString();
  }
  o.markers = list;
  o.relative_to = relative_->currentData().toString().toStdString();
  return o;
}

void MarkerChooser::update_choice() {
  const io::ReadOptions o = options();
  const std::vector<std::string> chosen = split_list(o.markers);
  preview_->set_chosen(mask_of(chosen));
  preview_->set_parent_cluster(mask_of(split_list(o.relative_to)));
  load_->setEnabled(chosen.size() >= 3);
  verdict_->setText(
      chosen.size() >= 3
          ? tr("%1 markers chosen: %2").arg(chosen.size()).arg(QString::fromStdString(o.markers))
          : tr("Choose at least 3 markers (or pick a cluster above)."));
}

}  // namespace rotavg::widgets
