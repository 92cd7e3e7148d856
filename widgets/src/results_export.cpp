#include "rotavg/widgets/results_export.hpp"

#include <QAction>
#include <stdexcept>

#include "rotavg/core/results_csv.hpp"

namespace rotavg::widgets {

ResultsExport::ResultsExport(QWidget* window) : ExportAction(tr("Export Results"), window) {
  setObjectName("results_export");
  action()->setText(tr("Export &Results…"));
  action()->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
}

void ResultsExport::export_to(const QString& path) {
  if (!data_) throw std::runtime_error("no data set loaded");
  InputSummary input = input_summary(data_->input);
  const bool subset = results_ && selection_ != "all";
  if (subset) input.selected = selected_, input.selection = selection_;
  write_results_file(path.toStdString(), input, subset ? *results_ : data_->results);
}

void ResultsExport::set_results(std::shared_ptr<const std::vector<MethodResult>> results,
                                std::size_t selected, const std::string& selection) {
  results_ = std::move(results);
  selected_ = selected;
  selection_ = selection;
}

void ResultsExport::run() {
  const QString path =
      ask_save_path(tr("Export results"), data_base_name() + "-averages.json",
                    {{tr("JSON, as rotavg average --json"), "json"}, {tr("CSV table"), "csv"}});
  if (path.isEmpty()) return;
  try {
    export_to(path);
    emit done(tr("Results written to %1.").arg(path));
  } catch (const std::exception& e) {
    report_failure(path, QString::fromStdString(e.what()));
  }
}

}  // namespace rotavg::widgets
