// File > Export Samples: the table of `rotavg average --samples OUT.csv`
// (core's samples_csv: per sample of the active subset its residual to each
// method and its outlier score and flag), the same bytes as the command for
// the same selection (`--exclude-rows` of the samples left out). Written
// through io::OutputFile, so the open data file is never replaced.
#pragma once

#include "rotavg/widgets/export_action.hpp"

namespace rotavg::widgets {

class ActiveSubset;

class SamplesExport : public ExportAction {
  Q_OBJECT
 public:
  // `window` parents the dialog; the table is of `subset`'s shown averages.
  SamplesExport(QWidget* window, const ActiveSubset* subset);

  // Without dialogs. Throws std::runtime_error (io::OutputError naming the path) on
  // failure: no data set, the subset's averages still being computed, a path the
  // output may not replace (the open data file).
  void export_to(const QString& path);

 private:
  void run() override;
  const ActiveSubset* subset_;
};

}  // namespace rotavg::widgets
