#include "rotavg/widgets/results_export.hpp"

#include <QAction>
#include <stdexcept>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/group_results.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/results_csv.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/groups_model.hpp"

namespace rotavg::widgets {

ResultsExport::ResultsExport(QWidget* window) : ExportAction(tr("Export Results"), window) {
  setObjectName("results_export");
  action()->setText(tr("Export &Results…"));
  action()->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
}

void ResultsExport::export_to(const QString& path) {
  if (!data_) throw std::runtime_error("no data set loaded");
  if (const request::GroupedAnalysis* groups = groups_ ? groups_->analysis() : nullptr) {
    const std::string out = path.toStdString();  // every group, as the CLI writes them
    io::write_output_file(
        out, io::file_extension(out) == "csv"
                 ? grouped_results_csv(*groups)
                 : grouped_results_to_json(*groups, request::selection_text({})).dump(2) + "\n");
    return;
  }
  InputSummary input = input_summary(data_->input);
  const bool subset = results_ && selection_ != "all";
  if (subset) input.selected = selected_, input.selection = selection_;
  const std::vector<MethodResult>& results = subset ? *results_ : data_->results;
  // The dispersion of the samples averaged, and their flags, as `rotavg average --json`.
  const RotationSet& all = data_->input.set;
  std::optional<SelectionResult> kept;
  if (subset && included_.size() == all.size()) {
    SampleSelection selection;
    selection.excluded = included_;
    selection.excluded.flip();
    kept = select_samples(all, selection);
  }
  const SetDispersion dispersion = set_dispersion(kept ? kept->subset : all, results);
  const std::optional<OutlierFlags> flags = results_ ? flags_ : data_->outliers;
  write_results_file(path.toStdString(), input, results, &dispersion, &flags);
}

void ResultsExport::set_results(std::shared_ptr<const std::vector<MethodResult>> results,
                                std::size_t selected, const std::string& selection,
                                std::vector<bool> included, std::optional<OutlierFlags> flags) {
  results_ = std::move(results);
  selected_ = selected;
  selection_ = selection;
  included_ = std::move(included);
  flags_ = std::move(flags);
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
