#include "rotavg/widgets/samples_export.hpp"

#include <QAction>
#include <algorithm>
#include <stdexcept>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/samples_csv.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

SamplesExport::SamplesExport(QWidget* window, const ActiveSubset* subset)
    : ExportAction(tr("Export Samples"), window), subset_(subset) {
  setObjectName("samples_export");
  action()->setText(tr("Export &Samples…"));
  action()->setToolTip(
      tr("Each sample averaged with its residual to each method and its outlier score and "
         "flag, as rotavg average --samples"));
}

void SamplesExport::export_to(const QString& path) {
  if (!data_) throw std::runtime_error("no data set loaded");
  if (subset_->busy())
    throw std::runtime_error(
        "the averages of the subset are still being computed; export again "
        "when they are shown");
  const RotationSet& all = data_->input.set;
  const std::vector<bool>& included = subset_->shown_included();
  const OutlierFlags* whole = subset_->model()->flags();  // by the data set's rows
  std::optional<OutlierFlags> flags;
  if (whole) flags = *whole;
  std::string csv;
  if (included.size() != all.size() ||
      std::all_of(included.begin(), included.end(), [](bool b) { return b; })) {
    csv = samples_csv(all, subset_->results(), flags);
  } else {
    // The samples kept, numbered from 1, as `rotavg average --exclude-rows ...` has them.
    SampleSelection selection;
    selection.excluded = included;
    selection.excluded.flip();
    const SelectionResult kept = select_samples(all, selection);
    if (flags) {
      OutlierFlags& f = *flags;
      std::vector<double> score;
      std::vector<char> flagged;
      for (std::size_t i : kept.index) {
        score.push_back(i < f.score.size() ? f.score[i] : 0.0);
        flagged.push_back(i < f.flagged.size() ? f.flagged[i] : 0);
      }
      f.score = std::move(score);
      f.flagged = std::move(flagged);
    }
    csv = samples_csv(kept.subset, subset_->results(), flags);
  }
  io::write_output_file(path.toStdString(), csv);
}

void SamplesExport::run() {
  const QString path = ask_save_path(tr("Export samples"), data_base_name() + "-samples.csv",
                                     {{tr("CSV, as rotavg average --samples"), "csv"}});
  if (path.isEmpty()) return;
  try {
    export_to(path);
    emit done(tr("Samples written to %1.").arg(path));
  } catch (const std::exception& e) {
    report_failure(path, QString::fromStdString(e.what()));
  }
}

}  // namespace rotavg::widgets
