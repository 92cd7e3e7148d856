// The bundled sample data sets (the paper's four test cases, and test case
// 4's marker capture): names, menu
// texts, where to find them, and File > Open Sample.
#pragma once

#include <QMenu>
#include <QString>
#include <string>
#include <vector>

namespace rotavg::widgets {

struct BundledSample {
  QString name;       // "case1", …, "pendulum", "pendulum-markers"
  QString file;       // in resources/datasets: "case1.csv", …, "pendulum-markers.c3d"
  QString menu_text;  // e.g. "Test case 3: π/3 about x, π/2 about y, π about z (Table 2)"
  // The file's bytes from the generators, at their defaults (when not installed).
  std::string (*generate)();
};

const std::vector<BundledSample>& bundled_samples();

// Path of a bundled sample: from ROTAVG_DATA_DIR or the installed share folder
// (../share/rotavg/datasets from the executable); else generated into the
// cache directory.
QString sample_path(const QString& name);

// File > Open Sample: one entry per bundled sample.
class SamplesMenu : public QMenu {
  Q_OBJECT
 public:
  explicit SamplesMenu(QWidget* parent = nullptr);

 signals:
  void open_requested(const QString& path);
};

}  // namespace rotavg::widgets
