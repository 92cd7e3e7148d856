#include "rotavg/widgets/samples.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"

namespace rotavg::widgets {

const std::vector<BundledSample>& bundled_samples() {
  static const std::vector<BundledSample> samples = {
      {"case1", QObject::tr("Test case 1: 50 rotations about a cone of axes (Table 1)"),
       [] { return generate_case1(); }},
      {"case2", QObject::tr("Test case 2: noisy rotations about a mean (Section 4.3)"),
       [] { return generate_case2(); }},  // Case2Options: the paper's parameters
      {"case3", QObject::tr("Test case 3: π/3 about x, π/2 about y, π about z (Table 2)"),
       [] { return generate_case3(); }},
      {"pendulum", QObject::tr("Test case 4: pendulum, ~2090 measured frames (Fig. 4)"),
       [] { return generate_pendulum(); }}};
  return samples;
}

QString sample_path(const QString& name) {
  // Relative to the executable only, so that an installed copy depends on no
  // build or source tree (the tests point ROTAVG_DATA_DIR at resources/).
  QStringList dirs;
  if (qEnvironmentVariableIsSet("ROTAVG_DATA_DIR")) dirs << qEnvironmentVariable("ROTAVG_DATA_DIR");
  dirs << QCoreApplication::applicationDirPath() + "/../share/rotavg/datasets";
  for (const QString& d : dirs) {
    const QString p = QDir(d).filePath(name + ".csv");
    if (QFileInfo::exists(p)) return QDir::cleanPath(p);
  }
  // Not installed: write it from the generators (the same data as bundled).
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  QDir().mkpath(cache);
  const QString p = QDir(cache).filePath(name + ".csv");
  if (!QFileInfo::exists(p)) {
    const auto& samples = bundled_samples();
    const BundledSample* sample = &samples.back();  // an unknown name: the pendulum
    for (const BundledSample& s : samples)
      if (s.name == name) sample = &s;
    io::write_rotations_file(p.toStdString(), sample->generate(), "quat-wxyz",
                             "sample " + name.toStdString() + " written by rotavg-gui");
  }
  return p;
}

SamplesMenu::SamplesMenu(QWidget* parent) : QMenu(tr("Open &Sample"), parent) {
  setObjectName("samples_menu");
  for (const BundledSample& s : bundled_samples()) {
    addAction(s.menu_text, this, [this, n = s.name] { emit open_requested(sample_path(n)); });
  }
}

}  // namespace rotavg::widgets
