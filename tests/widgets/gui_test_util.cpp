#include "gui_test_util.hpp"

#include <gtest/gtest.h>

#include <QApplication>
#include <QLabel>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableView>
#include <QTest>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "test_support/temp_dir.hpp"

namespace rotavg::test {

namespace {
QString last_error;

template <class T>
T* piece(widgets::MainWindow& w, const QString& name = {}) {
  T* p = w.findChild<T*>(name);
  if (!p) {  // a broken test set-up, not a failure to report
    std::fprintf(stderr, "the window has no %s\n", T::staticMetaObject.className());
    std::abort();
  }
  return p;
}
}  // namespace

widgets::SceneView* view(widgets::MainWindow& w) { return piece<widgets::SceneView>(w); }
widgets::MethodsPanel* methods_panel(widgets::MainWindow& w) {
  return piece<widgets::MethodsPanel>(w);
}
widgets::DisplayPanel* display_panel(widgets::MainWindow& w) {
  return piece<widgets::DisplayPanel>(w);
}
QTableView* sample_table(widgets::MainWindow& w) { return piece<QTableView>(w, "samples"); }
widgets::SampleModel* sample_model(widgets::MainWindow& w) {
  return piece<widgets::SampleModel>(w);
}
widgets::LoadJob* load_job(widgets::MainWindow& w) { return piece<widgets::LoadJob>(w); }
widgets::FigureExport* figure_export(widgets::MainWindow& w) {
  return piece<widgets::FigureExport>(w);
}
widgets::ResultsExport* results_export(widgets::MainWindow& w) {
  return piece<widgets::ResultsExport>(w);
}
std::shared_ptr<const widgets::Dataset> dataset(widgets::MainWindow& w) {
  return sample_model(w)->dataset();
}
QString last_load_error() { return last_error; }

widgets::FormatDialog* format_dialog_after_open(widgets::MainWindow& w, const QString& path,
                                                const QString& asking) {
  EXPECT_FALSE(open_and_wait(w, path));
  EXPECT_TRUE(last_error.contains(asking)) << last_error.toStdString();
  widgets::FormatDialog* dlg = nullptr;
  return QTest::qWaitFor([&] { return (dlg = w.findChild<widgets::FormatDialog*>()); }) ? dlg
                                                                                        : nullptr;
}

std::unique_ptr<widgets::MainWindow> make_window() {
  QSettings().clear();
  auto w = std::make_unique<widgets::MainWindow>();
  w->resize(1400, 900);
  w->show();
  (void)QTest::qWaitForWindowExposed(w.get(), 10000);
  return w;
}

bool open_and_wait(widgets::MainWindow& w, const QString& path, const io::ReadOptions& o,
                   int timeout_ms) {
  QSignalSpy frame(&w, &widgets::MainWindow::frame_ready);
  QSignalSpy failed(&w, &widgets::MainWindow::load_failed);
  w.open_file(path, o);
  const bool ok =
      QTest::qWaitFor([&] { return frame.count() > 0 || failed.count() > 0; }, timeout_ms);
  last_error = failed.isEmpty() ? QString() : failed.first().first().toString();
  return ok && failed.count() == 0;
}

bool frame_after(widgets::MainWindow& w, const std::function<void()>& action, int timeout_ms) {
  QSignalSpy spy(test::view(w), &widgets::VtkView::frame_rendered);
  action();
  return spy.count() > 0 || spy.wait(timeout_ms);
}

int count_color(const QImage& image, const render::Rgb& color, int tolerance) {
  const int r = int(color.r * 255 + 0.5), g = int(color.g * 255 + 0.5),
            b = int(color.b * 255 + 0.5);
  int n = 0;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < img.height(); ++y) {
    const QRgb* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      const QRgb p = line[x];
      if (std::abs(qRed(p) - r) <= tolerance && std::abs(qGreen(p) - g) <= tolerance &&
          std::abs(qBlue(p) - b) <= tolerance) {
        ++n;
      }
    }
  }
  return n;
}

int count_non_background(const QImage& image) {
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  const QRgb bg = img.pixel(0, img.height() - 1);
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += img.pixel(x, y) != bg;
  return n;
}

QString temp_path(const QString& name) {
  static const test_support::TempDir dir("gui-test");
  return QString::fromStdString(dir.path(name.toStdString()));
}

test_support::RunResult run(const QString& exe, const QStringList& args, int timeout_ms) {
  std::vector<std::string> argv;
  for (const QString& a : args) argv.push_back(a.toStdString());
  return test_support::run_program(exe.toStdString(), argv,
                                   test_support::RunOptions().through_pipes().with_timeout(
                                       std::chrono::milliseconds(timeout_ms)));
}

void screenshot(const QString& name) {
  const QString dir = qEnvironmentVariable("ROTAVG_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QTest::qWait(150);  // let the dialogs paint
  QGuiApplication::primaryScreen()->grabWindow(0).save(dir + "/" + name);
}

QString data_file(const QString& name) { return QStringLiteral(ROTAVG_TEST_DATA_DIR) + "/" + name; }

QString status_text(widgets::MainWindow& w) {
  QStringList texts;
  for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) texts << l->text();
  return texts.join(" | ");
}

}  // namespace rotavg::test
