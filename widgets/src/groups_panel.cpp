#include "rotavg/widgets/groups_panel.hpp"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/request/analyse_groups.hpp"
#include "rotavg/widgets/file_dialogs.hpp"
#include "rotavg/widgets/group_figures.hpp"
#include "rotavg/widgets/groups_model.hpp"
#include "rotavg/widgets/load_job.hpp"

namespace rotavg::widgets {

namespace {
using Grouped = std::shared_ptr<const request::GroupedAnalysis>;

// The filter matches the group's key ("Subject=1,Joint=2"), not the numbers.
class KeyFilter : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
    const QString key = sourceModel()->index(row, 0, parent).data(GroupsModel::KeyRole).toString();
    return key.contains(filterRegularExpression());
  }
};
}  // namespace

GroupsPanel::GroupsPanel(QMainWindow* window) : QDockWidget(tr("Groups"), window) {
  setObjectName("groups_dock");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  layout->setContentsMargins(4, 4, 4, 4);
  filter_ = new QLineEdit(body);
  filter_->setObjectName("groups_filter");
  filter_->setPlaceholderText(tr("Filter the groups, e.g. Subject=3,"));
  filter_->setClearButtonEnabled(true);
  status_ = new QLabel(body);
  model_ = new GroupsModel(this);
  proxy_ = new KeyFilter(this);
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(Qt::UserRole);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  table_ = new QTableView(body);
  table_->setObjectName("groups");
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(-1, Qt::AscendingOrder);  // the order of first appearance until clicked
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  layout->addWidget(filter_);
  layout->addWidget(table_, 1);
  layout->addWidget(status_);
  auto* row = new QHBoxLayout;
  auto* figures = new QPushButton(tr("Export figures…"), body);
  figures->setObjectName("groups_figures");
  figures->setToolTip(
      tr("A figure of each of the first groups shown (small multiples), as "
         "`rotavg render --group-by ... -o 'out-{key}.png'`"));
  figures_count_ = new QSpinBox(body);
  figures_count_->setObjectName("groups_figures_count");
  figures_count_->setRange(1, 1000);
  figures_count_->setValue(12);
  figures_count_->setPrefix(tr("first "));
  row->addWidget(figures);
  row->addWidget(figures_count_);
  row->addStretch(1);
  layout->addLayout(row);
  figures_ = new GroupFigures(this);
  connect(figures, &QPushButton::clicked, this, [this] {
    std::unique_ptr<QFileDialog> dlg(make_file_dialog(this, tr("Export figures"), QString()));
    dlg->setAcceptMode(QFileDialog::AcceptSave);
    dlg->selectFile("group-{key}.png");
    if (dlg->exec() == QDialog::Accepted && !dlg->selectedFiles().isEmpty())
      export_figures(dlg->selectedFiles().first(), figures_count_->value());
  });
  connect(figures_, &GroupFigures::done, this, [this](int written, const QString& first) {
    status_->setText(tr("%1 figures written (%2, …).").arg(written).arg(first));
    emit figures_done(written, first);
  });
  connect(figures_, &GroupFigures::failed, this,
          [this](const QString& message) { status_->setText(message); });
  setWidget(body);
  connect(filter_, &QLineEdit::textChanged, proxy_, [this](const QString& text) {
    proxy_->setFilterFixedString(text);
    status_->setText(tr("%1 of %2 groups").arg(proxy_->rowCount()).arg(model_->rowCount()));
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& now) { choose(now); });
  job_ = std::make_unique<Job<Grouped>>(this, [this](auto out) { on_done(std::move(out)); });
  window->addDockWidget(Qt::LeftDockWidgetArea, this);
  hide();
}

void GroupsPanel::setVisible(bool visible) { QDockWidget::setVisible(visible && active_); }

GroupsPanel::~GroupsPanel() { cancel_and_wait(); }

void GroupsPanel::export_figures(const QString& pattern, int count, QSize size) {
  const request::GroupedAnalysis* a = model_->analysis();
  if (a == nullptr) return;
  std::vector<std::string> groups;
  std::vector<std::vector<std::string>> cells;
  for (int r = 0; r < proxy_->rowCount() && int(groups.size()) < count; ++r) {
    const int g = proxy_->mapToSource(proxy_->index(r, 0)).row();
    if (a->groups[std::size_t(g)].count == 0) continue;  // no samples: no figure
    groups.push_back(model_->group_option(g).toStdString());
    cells.push_back(a->groups[std::size_t(g)].key);
  }
  status_->setText(tr("Drawing %1 figures…").arg(groups.size()));
  try {
    figures_->start(path_, options_, GroupFigures::figures(pattern, groups, cells), size);
  } catch (const std::exception& e) {  // no rotavg-render
    status_->setText(QString::fromStdString(e.what()));
  }
}

void GroupsPanel::cancel_and_wait() { job_->cancel_and_wait(); }

void GroupsPanel::open_with(LoadJob* job) {
  connect(this, &GroupsPanel::group_chosen, job, &LoadJob::run);
  connect(this, &GroupsPanel::failed, job, &LoadJob::failed);
  connect(this, &GroupsPanel::format_needed, job, &LoadJob::format_needed);
}

bool GroupsPanel::browse(const QString& path, const io::ReadOptions& options) {
  if (options.group_by.empty() || !options.group.empty()) {
    job_->cancel_and_wait();
    model_->set_analysis(nullptr);
    active_ = false;
    hide();
    return false;
  }
  path_ = path;
  options_ = options;
  model_->set_analysis(nullptr);
  chosen_.clear();
  active_ = true;
  status_->setText(tr("Averaging each group of %1…").arg(path));
  show();
  raise();
  request::AnalysisRequest r;
  r.path = path.toStdString();
  r.read = options;
  job_->run([r](const std::atomic<bool>& cancel) -> Grouped {
    request::AnalysisControl control;
    control.cancel = &cancel;
    return std::make_shared<const request::GroupedAnalysis>(request::analyse_groups(r, control));
  });
  return true;
}

void GroupsPanel::on_done(JobOutcome<Grouped> out) {
  if (out.superseded || out.cancelled) return;
  if (!out.value) {
    status_->setText(tr("Could not average the groups."));
    try {
      if (out.error) std::rethrow_exception(out.error);
    } catch (const io::FormatNeeded&) {  // the format dialog, then browse() again
      emit format_needed(path_, options_, out.message());
      return;
    } catch (...) {
    }
    emit failed(path_, out.message());
    return;
  }
  model_->set_analysis(*out.value);
  table_->resizeColumnsToContents();
  status_->setText(tr("%1 groups by %2; choose one to see it in the window.")
                       .arg(model_->rowCount())
                       .arg(QString::fromStdString(options_.group_by)));
  emit groups_ready(model_->rowCount());
  if (proxy_->rowCount() > 0) table_->selectRow(0);  // opens the first group (choose)
}

void GroupsPanel::choose(const QModelIndex& proxy_index) {
  const QString key = proxy_index.data(GroupsModel::KeyRole).toString();
  if (!proxy_index.isValid() || key == chosen_) return;
  chosen_ = key;
  io::ReadOptions one = options_;
  one.group = key.toStdString();
  one.group_by.clear();  // the reader keeps only that group's rows
  emit group_chosen(path_, one);
}

}  // namespace rotavg::widgets
