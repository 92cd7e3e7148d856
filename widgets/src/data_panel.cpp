#include "rotavg/widgets/data_panel.hpp"

#include <QFileInfo>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStringList>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/table_copy.hpp"

namespace rotavg::widgets {

DataPanel::DataPanel(QWidget* parent) : QWidget(parent), model_(new SampleModel(this)) {
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(4, 4, 4, 4);
  auto* top = new QHBoxLayout;
  summary_ = new QLabel(tr("No data set."), this);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // A long name or warning wraps (or is cut, the tooltip has it all) and never
  // widens the window: its width is the layout's, not the text's.
  summary_->setWordWrap(true);
  summary_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* format_button = new QPushButton(tr("Format…"), this);
  format_button->setToolTip(tr("Re-parse the file in another format, with a preview"));
  connect(format_button, &QPushButton::clicked, this, &DataPanel::format_requested);
  top->addWidget(summary_, 1);
  top->addWidget(format_button);
  auto* markers_button = new QPushButton(tr("Markers…"), this);
  markers_button->setObjectName("markers_button");
  markers_button->setToolTip(tr("Choose the markers fitted (the segment), with a preview"));
  markers_button->setVisible(false);  // a marker file only
  connect(markers_button, &QPushButton::clicked, this, &DataPanel::markers_requested);
  top->addWidget(markers_button);
  markers_button_ = markers_button;
  v->addLayout(top);
  auto* subset = new QHBoxLayout;
  subset_ = new QLabel(this);
  subset_->setObjectName("subset_summary");
  command_ = new QLineEdit(this);
  command_->setObjectName("equivalent_command");
  command_->setReadOnly(true);
  command_->setToolTip(tr("The command line that gives these numbers (select and copy it)"));
  subset->addWidget(subset_);
  subset->addWidget(command_, 1);
  v->addLayout(subset);
  table_ = new QTableView(this);
  table_->setObjectName("samples");
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  add_copy_action(table_, "copy_samples");
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setStretchLastSection(false);
  // A click on a header sorts by that column's numbers (SampleModel::sort).
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->setSortIndicatorClearable(true);
  v->addWidget(table_);
}

void DataPanel::set_dataset(std::shared_ptr<const Dataset> data) {
  model_->set_dataset(data);  // in the file's order
  table_->horizontalHeader()->setSortIndicator(-1, Qt::AscendingOrder);
  const auto& in = data->input;
  table_->setColumnHidden(SampleModel::Label, in.set.labels.empty());
  table_->setColumnHidden(SampleModel::Weight, !in.set.weighted());
  table_->setColumnHidden(SampleModel::Subset, true);  // shown once a sample is excluded
  // Widths for the contents, not for a sort arrow in every header (the input takes the rest).
  table_->horizontalHeader()->setSortIndicatorShown(false);
  table_->resizeColumnsToContents();
  table_->horizontalHeader()->setSortIndicatorShown(true);
  // Qt sizes columns from the first 1000 rows: "#" must fit the last index too.
  const int digits = int(QString::number(std::max<std::size_t>(in.set.size(), 1) - 1).size());
  table_->setColumnWidth(
      SampleModel::Index,
      std::max(table_->columnWidth(SampleModel::Index),
               table_->fontMetrics().horizontalAdvance(QString(digits, '0')) +
                   table_->fontMetrics().horizontalAdvance(QString(2, ' ')) + 12));
  // The subset and outlier columns are filled later (an exclusion, a flag):
  // wide enough for their words from the start.
  const QFontMetrics fm = table_->fontMetrics();
  table_->setColumnWidth(SampleModel::Subset, fm.horizontalAdvance(tr("excl.")) + 12);
  table_->setColumnWidth(SampleModel::Outlier,
                         fm.horizontalAdvance("99.99!") + fm.height() + 14);  // and the icon
  // The input column can be long (9 matrix entries): it takes the width the
  // other columns leave (elided, the tooltip has it all), so they stay in view.
  table_->horizontalHeader()->setSectionResizeMode(SampleModel::Input, QHeaderView::Stretch);

  QString summary =
      tr("<b>%1</b> — %2 rotations, format %3%4")
          .arg(QFileInfo(QString::fromStdString(in.path)).fileName().toHtmlEscaped())
          .arg(in.set.size())
          .arg(QString::fromStdString(in.format))
          .arg(in.set.weighted()
                   ? tr(", <b>weighted</b> by %1")
                         .arg(QString::fromStdString(in.weights_column).toHtmlEscaped())
                   : QString());
  markers_button_->setVisible(in.markers.has_value());
  if (in.markers) {
    auto join = [](const std::vector<std::string>& v) {
      QStringList l;
      for (const std::string& s : v) l << QString::fromStdString(s);
      return l.join(",").toHtmlEscaped();
    };
    summary += tr(" — markers <b>%1</b>").arg(join(in.markers->markers));
    if (!in.markers->parent.empty()) summary += tr(" relative to %1").arg(join(in.markers->parent));
  }
  if (!in.warnings.empty()) {
    summary += tr(" — <span style='color:#9a6700'>%1 warning(s): %2</span>")
                   .arg(in.warnings.size())
                   .arg(QString::fromStdString(in.warnings.front()).toHtmlEscaped());
  }
  summary_->setText(summary);
  summary_->setToolTip(summary);
}

void DataPanel::set_subset(const QString& summary, const QString& command, bool all) {
  table_->setColumnHidden(SampleModel::Subset, all);
  subset_->setText(summary);
  command_->setText(command);
  command_->setCursorPosition(0);
}

QString DataPanel::subset_summary() const { return subset_->text(); }
QString DataPanel::command() const { return command_->text(); }

}  // namespace rotavg::widgets
