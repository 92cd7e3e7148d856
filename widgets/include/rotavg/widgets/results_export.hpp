// File > Export Results: the JSON of `rotavg average --json` or a CSV table
// with one row per method (rotavg::write_results_file, core/results_csv.hpp).
#pragma once

#include "rotavg/widgets/export_action.hpp"

namespace rotavg::widgets {

class ResultsExport : public ExportAction {
  Q_OBJECT
 public:
  // `window` parents the dialog.
  explicit ResultsExport(QWidget* window);

  // Without dialogs: ".csv" writes CSV, anything else JSON. Throws
  // std::runtime_error (io::OutputError naming the path) on failure.
  void export_to(const QString& path);

 private:
  void run() override;
};

}  // namespace rotavg::widgets
