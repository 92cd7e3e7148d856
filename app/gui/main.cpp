// `rotavg-gui [FILE | --sample NAME] [--format F] [--degrees] [--weights COL]
// [--variable NAME] [--screenshot PNG] [--export-results OUT]`: the desktop application. With
// --screenshot it opens FILE, waits for the first complete frame, saves the
// whole window and exits 0 (README pictures and CI); with --export-results it
// writes the results file.
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/protected_inputs.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/results_export.hpp"
#include "rotavg/widgets/samples.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "rotavg/widgets/vtk_view.hpp"

namespace {
const auto process_start = std::chrono::steady_clock::now();

double ms_since_start() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - process_start)
      .count();
}

bool have_display() {
  return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY") ||
         qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}

QString sample_names() {
  QStringList names;
  for (const auto& s : rotavg::widgets::bundled_samples()) names << s.name;
  return names.join(", ");
}

// The command line's options: one definition for the display-less --help and
// --version and for the real run.
// The reading options are the request's table, as `rotavg average` has them.
QCommandLineOption read_option(const rotavg::request::Option<rotavg::io::ReadOptions>& e) {
  QStringList names{QString::fromStdString(e.flag.substr(2))};
  if (e.key == "format") names.prepend("f");
  const QString help = QString::fromStdString(e.help);
  if (e.kind == rotavg::request::OptionKind::flag) return QCommandLineOption(names, help);
  return QCommandLineOption(names, help, QString::fromStdString(e.type_name));
}

struct GuiOptions {
  std::vector<QCommandLineOption> read;  // one per entry of request::read_option_table()
  QCommandLineOption screenshot{"screenshot",
                                "Open FILE, wait for the first complete frame, save a PNG of "
                                "the whole window to PNG and exit.",
                                "PNG"};
  QCommandLineOption export_results{
      "export-results",
      "Open FILE, average it and write the results as File > Export Results does (JSON, or CSV "
      "for a .csv name), then exit: 0 written, 2 bad input, 1 not written.",
      "OUT"};
  QCommandLineOption size{"size", "Window size (default 1500x950).", "WxH"};
  QCommandLineOption timing{"timing", "Print the time from start to the first frame."};
  QCommandLineOption view{"view", "Named view to start with: iso, +x, -x, +y, -y, +z, -z.", "NAME"};
  QCommandLineOption select{"select", "Select sample INDEX (0-based) once loaded.", "INDEX"};
  QCommandLineOption no_settings{"no-settings",
                                 "Start with default layout and options; save nothing."};
  QCommandLineOption sample{"sample",
                            "Open the bundled sample NAME (" + sample_names() +
                                ") instead of a FILE, as File > Open Sample does.",
                            "NAME"};

  GuiOptions() {
    for (const auto& e : rotavg::request::read_option_table()) read.push_back(read_option(e));
  }

  // The reading options given; std::invalid_argument for a value the table refuses.
  rotavg::io::ReadOptions read_options(const QCommandLineParser& cli) const {
    rotavg::io::ReadOptions options;
    const auto& table = rotavg::request::read_option_table();
    for (std::size_t i = 0; i < table.size(); ++i) {
      if (!cli.isSet(read[i])) continue;
      const bool flag = table[i].kind == rotavg::request::OptionKind::flag;
      table[i].set(options, flag ? "true" : cli.value(read[i]).toStdString());
    }
    return options;
  }

  void add_to(QCommandLineParser& cli) const {
    cli.setApplicationDescription(
        "Explore a set of 3D rotations and its averages by every method of Sharf, Wolf & Rubin "
        "(2010) in an interactive VTK view. Needs a display (X11); headless, use `rotavg "
        "average` and `rotavg render`.");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("FILE", "Rotations to open (CSV/TSV/text, as `rotavg average`).");
    cli.addOptions(QList<QCommandLineOption>(read.begin(), read.end()));
    cli.addOptions({sample, screenshot, export_results, size, view, select, timing, no_settings});
  }
};

// --export-results: File > Export Results without its dialog; the exit code.
int write_results(rotavg::widgets::MainWindow& window, const QString& path) {
  try {
    window.findChild<rotavg::widgets::ResultsExport*>()->export_to(path);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotavg-gui: %s\n", e.what());
    return 1;
  }
}

void name_application() {
  QCoreApplication::setOrganizationName("rotavg");
  QCoreApplication::setApplicationName("rotavg-gui");
  QCoreApplication::setApplicationVersion(ROTAVG_VERSION);
}

}  // namespace

int main(int argc, char** argv) {
  // VTK's GLEW is GLX-only: Qt must create GLX contexts, not EGL ones.
  if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION")) {
    qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
  }
  QCommandLineParser cli;
  const GuiOptions opt;
  opt.add_to(cli);
  if (!have_display()) {
    // --help and --version need no window: answer them, then refuse the rest.
    QCoreApplication core(argc, argv);
    name_application();
    cli.process(core);  // exits for --help, --version and unknown options
    std::fprintf(stderr,
                 "rotavg-gui: no display (DISPLAY is not set). Run it under `xvfb-run -a "
                 "rotavg-gui ...`, or make the figure headless with `rotavg render FILE -o "
                 "figure.png`.\n");
    return 2;
  }
  QSurfaceFormat::setDefaultFormat(rotavg::widgets::VtkView::default_format());
  QApplication app(argc, argv);
  name_application();
  cli.process(app);
  const auto& screenshot = opt.screenshot;
  const auto& size = opt.size;
  const auto& timing = opt.timing;
  const auto& view = opt.view;
  const auto& select = opt.select;
  const auto& no_settings = opt.no_settings;

  QStringList files = cli.positionalArguments();
  if (files.size() > 1) {
    std::fprintf(stderr, "rotavg-gui: give at most one FILE\n");
    return 2;
  }
  if (cli.isSet(opt.sample)) {
    const QString name = cli.value(opt.sample);
    const auto& samples = rotavg::widgets::bundled_samples();
    const bool known_sample =
        std::any_of(samples.begin(), samples.end(), [&](const auto& s) { return s.name == name; });
    if (!files.isEmpty() || !known_sample) {
      std::fprintf(stderr, "rotavg-gui: --sample takes one of %s, and no FILE\n",
                   qPrintable(sample_names()));
      return 2;
    }
    files << rotavg::widgets::sample_path(name);
  }
  rotavg::io::ReadOptions options;
  try {
    options = opt.read_options(cli);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rotavg-gui: %s (see `rotavg average --help`)\n", e.what());
    return 2;
  }
  // Neither --screenshot nor --export-results may replace the data file.
  if (!files.isEmpty()) rotavg::io::protect_input(files[0].toStdString(), "the input file");
  const QString shot = cli.value(screenshot);
  if (!shot.isEmpty()) {
    try {
      rotavg::io::check_output_path(shot.toStdString());  // before any window opens
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rotavg-gui: --screenshot %s\n", e.what());
      return 2;
    }
  }
  if (!shot.isEmpty() && files.isEmpty()) {
    std::fprintf(stderr, "rotavg-gui: --screenshot needs a FILE\n");
    return 2;
  }
  const QString results_out = cli.value(opt.export_results);
  if (!results_out.isEmpty()) {
    if (files.isEmpty()) {
      std::fprintf(stderr, "rotavg-gui: --export-results needs a FILE\n");
      return 2;
    }
    try {
      rotavg::io::check_output_path(results_out.toStdString());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rotavg-gui: --export-results %s\n", e.what());
      return 2;
    }
  }
  const bool batch = !shot.isEmpty() || !results_out.isEmpty();

  QTemporaryDir fresh_settings;
  if (batch || cli.isSet(no_settings)) {
    // Pictures for the README and CI must not depend on this user's layout.
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, fresh_settings.path());
  }
  rotavg::widgets::MainWindow window;
  if (cli.isSet(size)) {
    const QStringList wh = cli.value(size).split('x');
    if (wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0) {
      window.resize(wh[0].toInt(), wh[1].toInt());
      window.reset_layout();  // the default layout for that size
    }
  }
  if (cli.isSet(view)) {
    const auto& names = rotavg::render::view_names();
    if (std::find(names.begin(), names.end(), cli.value(view).toStdString()) == names.end()) {
      std::fprintf(stderr, "rotavg-gui: unknown view '%s'\n", qPrintable(cli.value(view)));
      return 2;
    }
  }
  QObject::connect(&window, &rotavg::widgets::MainWindow::dataset_loaded, &window, [&] {
    if (cli.isSet(view)) window.apply_view(cli.value(view).toStdString());
    if (cli.isSet(select)) window.select_sample(cli.value(select).toULongLong());
    if (results_out.isEmpty() || !shot.isEmpty()) return;  // with --screenshot: after the frame
    QTimer::singleShot(0, &window, [&] {
      app.exit(write_results(window, results_out));
      window.close();
    });
  });
  int exit_code = 0;
  bool first = true;
  QObject::connect(&window, &rotavg::widgets::MainWindow::frame_ready, &window, [&] {
    if (!first) return;
    first = false;
    if (cli.isSet(timing)) std::printf("first frame after %.0f ms\n", ms_since_start());
    if (shot.isEmpty()) return;
    // Let the compositor pick up the frame, then grab the whole window.
    QTimer::singleShot(100, &window, [&] {
      // Encoded in memory, then written as every rotavg output is.
      QByteArray bytes;
      QBuffer buffer(&bytes);
      buffer.open(QIODevice::WriteOnly);
      const QByteArray suffix = QFileInfo(shot).suffix().toLower().toLatin1();
      if (!window.grab().save(&buffer, suffix.isEmpty() ? "PNG" : suffix.constData())) {
        std::fprintf(stderr, "rotavg-gui: %s: cannot encode the screenshot\n", qPrintable(shot));
        exit_code = 1;
      } else {
        try {
          rotavg::io::write_output_file(
              shot.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "rotavg-gui: %s\n", e.what());
          exit_code = 1;
        }
      }
      if (exit_code == 0 && !results_out.isEmpty()) exit_code = write_results(window, results_out);
      window.close();
      app.exit(exit_code);
    });
  });
  if (batch) {
    QObject::connect(&window, &rotavg::widgets::MainWindow::load_failed, &window,
                     [&](const QString& message) {
                       std::fprintf(stderr, "rotavg-gui: %s\n", qPrintable(message));
                       app.exit(2);
                     });
  }
  if (cli.isSet(timing)) {
    std::printf("window built after %.0f ms\n", ms_since_start());
    QObject::connect(&window, &rotavg::widgets::MainWindow::dataset_loaded, &window, [] {
      std::printf("data set read and averaged after %.0f ms\n", ms_since_start());
    });
  }
  // Start reading before the window maps: the two overlap.
  if (!files.isEmpty()) window.open_file(files.first(), options);
  window.show();
  if (cli.isSet(timing)) std::printf("window shown after %.0f ms\n", ms_since_start());
  return app.exec();
}
