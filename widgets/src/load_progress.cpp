#include "rotavg/widgets/load_progress.hpp"

#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>

#include "rotavg/widgets/load_job.hpp"

namespace rotavg::widgets {

LoadProgress::LoadProgress(LoadJob* job, QWidget* parent)
    : QWidget(parent), bar_(new QProgressBar(this)), cancel_(new QPushButton(tr("Cancel"), this)) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(bar_);
  row->addWidget(cancel_);
  bar_->setRange(0, 100);
  bar_->setFixedWidth(220);
  bar_->setFormat(tr("%p %"));
  hide();
  connect(cancel_, &QPushButton::clicked, job, &LoadJob::cancel);
  connect(job, &LoadJob::started, this, [this] {
    bar_->setValue(0);
    cancel_->setEnabled(true);
    show();
  });
  connect(job, &LoadJob::progress_changed, bar_, &QProgressBar::setValue);
  connect(job, &LoadJob::cancelling, this, [this] { cancel_->setEnabled(false); });
  connect(job, &LoadJob::finished, this, &QWidget::hide);
}

}  // namespace rotavg::widgets
