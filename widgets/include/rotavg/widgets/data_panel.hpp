// The Data dock: a line about the data set (file, count, format, weights,
// reader warnings), the Format… button, a line about the active subset ("K
// of N samples averaged") with the `rotavg average` command that gives its
// numbers (read-only, to copy), and the table of samples.
#pragma once

#include <QWidget>
#include <memory>

#include "rotavg/widgets/dataset.hpp"

class QLabel;
class QLineEdit;
class QTableView;

namespace rotavg::widgets {

class SampleModel;

class DataPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DataPanel(QWidget* parent = nullptr);

  SampleModel* model() const { return model_; }
  QTableView* table() const { return table_; }  // objectName "samples"
  // Shows `data` (keeps the model's residual method).
  void set_dataset(std::shared_ptr<const Dataset> data);
  // `all`: every sample averaged (the table's subset column is hidden).
  void set_subset(const QString& summary, const QString& command, bool all);
  QString subset_summary() const;
  QString command() const;  // objectName "equivalent_command"

 signals:
  // Format… was clicked: re-parse the file in another format.
  void format_requested();
  // Markers… was clicked (a marker file only): choose the segment again.
  void markers_requested();

 private:
  SampleModel* model_;
  QTableView* table_;
  QLabel* summary_;
  QWidget* markers_button_;
  QLabel* subset_;
  QLineEdit* command_;
};

}  // namespace rotavg::widgets
