// File > Export Results: the JSON of `rotavg average --json` or a CSV table
// with one row per method (rotavg::write_results_file, core/results_csv.hpp),
// of the active subset's averages; while the Groups panel shows a table's
// groups, their table (as `rotavg average --group-by --json / --results-csv`).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/outliers.hpp"
#include "rotavg/widgets/export_action.hpp"

namespace rotavg::widgets {

class GroupsModel;

class ResultsExport : public ExportAction {
  Q_OBJECT
 public:
  // `window` parents the dialog.
  explicit ResultsExport(QWidget* window);

  // Without dialogs: ".csv" writes CSV, anything else JSON. Throws
  // std::runtime_error (io::OutputError naming the path) on failure.
  void export_to(const QString& path);
  // The averages shown: of the samples `selection` keeps (the options of
  // `rotavg average` that keep them, "all" for every sample).
  // `included` (one per sample, empty: all) and `flags` (by the data set's rows) give the
  // JSON's "dispersion" and "outliers", as `rotavg average --json` writes them.
  void set_results(std::shared_ptr<const std::vector<MethodResult>> results, std::size_t selected,
                   const std::string& selection, std::vector<bool> included = {},
                   std::optional<OutlierFlags> flags = std::nullopt);
  // The Groups panel's groups: written instead while it has some.
  void set_groups(const GroupsModel* groups) { groups_ = groups; }

 private:
  void run() override;
  std::shared_ptr<const std::vector<MethodResult>> results_;  // null: the data set's
  std::size_t selected_ = 0;
  std::string selection_ = "all";
  std::vector<bool> included_;
  std::optional<OutlierFlags> flags_;
  const GroupsModel* groups_ = nullptr;
};

}  // namespace rotavg::widgets
