#include "rotavg/widgets/samples.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <sstream>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/io/write_rotations.hpp"

namespace rotavg::widgets {

namespace {

template <RotationSet (*generate)()>
std::string csv() {
  std::ostringstream out;
  io::write_rotations_csv(out, generate(), "quat-wxyz", "sample written by rotavg-gui");
  return out.str();
}

RotationSet case1() { return generate_case1(); }
RotationSet case2() { return generate_case2(); }  // Case2Options: the paper's parameters
RotationSet pendulum() { return generate_pendulum(); }
RotationSet pendulum_full() { return generate_pendulum(pendulum_full_options()); }
std::string pendulum_markers() { return io::c3d_bytes(generate_pendulum_markers()); }

}  // namespace

const std::vector<BundledSample>& bundled_samples() {
  static const std::vector<BundledSample> samples = {
      {"case1", "case1.csv",
       QObject::tr("Test case 1: 50 rotations about a cone of axes (Table 1)"), csv<case1>},
      {"case2", "case2.csv", QObject::tr("Test case 2: noisy rotations about a mean (Section 4.3)"),
       csv<case2>},
      {"case3", "case3.csv",
       QObject::tr("Test case 3: π/3 about x, π/2 about y, π about z (Table 2)"),
       csv<generate_case3>},
      {"pendulum", "pendulum.csv",
       QObject::tr("Test case 4: pendulum, ~2090 measured frames (Fig. 4)"), csv<pendulum>},
      {"pendulum-full", "pendulum-full.csv",
       QObject::tr("Pendulum (full capture): test case 4, all 4000 frames with time (Fig. 3)"),
       csv<pendulum_full>},
      {"pendulum-markers", "pendulum-markers.c3d",
       QObject::tr("Test case 4's capture: five pendulum markers, 4000 frames at 500 Hz (C3D)"),
       pendulum_markers}};
  return samples;
}

QString sample_path(const QString& name) {
  const auto& samples = bundled_samples();
  const BundledSample* sample = &samples[3];  // an unknown name: the pendulum
  for (const BundledSample& s : samples)
    if (s.name == name) sample = &s;
  // Relative to the executable only, so that an installed copy depends on no
  // build or source tree (the tests point ROTAVG_DATA_DIR at resources/).
  QStringList dirs;
  if (qEnvironmentVariableIsSet("ROTAVG_DATA_DIR")) dirs << qEnvironmentVariable("ROTAVG_DATA_DIR");
  dirs << QCoreApplication::applicationDirPath() + "/../share/rotavg/datasets";
  for (const QString& d : dirs) {
    const QString p = QDir(d).filePath(sample->file);
    if (QFileInfo::exists(p)) return QDir::cleanPath(p);
  }
  // Not installed: write it from the generators (the same data as bundled).
  const QString cache = QStandardPaths::writableLocation(QStandardPaths::CacheLocation);
  QDir().mkpath(cache);
  const QString p = QDir(cache).filePath(sample->file);
  if (!QFileInfo::exists(p)) io::write_output_file(p.toStdString(), sample->generate());
  return p;
}

SamplesMenu::SamplesMenu(QWidget* parent) : QMenu(tr("Open &Sample"), parent) {
  setObjectName("samples_menu");
  for (const BundledSample& s : bundled_samples()) {
    addAction(s.menu_text, this, [this, n = s.name] { emit open_requested(sample_path(n)); });
  }
}

}  // namespace rotavg::widgets
