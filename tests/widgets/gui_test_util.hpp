// Helpers of the GUI tests: waiting for the window, finding colours in the
// view's framebuffer, data files in a temporary directory.
#pragma once

#include <QImage>
#include <QString>
#include <functional>
#include <memory>

#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/figure_export.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/load_job.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/results_export.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/samples.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "test_support/run_program.hpp"

class QTableView;

namespace rotavg::test {

// The window's pieces, found as a user's code would: by type (findChild),
// the sample table by its objectName "samples".
widgets::SceneView* view(widgets::MainWindow& w);
widgets::MethodsPanel* methods_panel(widgets::MainWindow& w);
widgets::DisplayPanel* display_panel(widgets::MainWindow& w);
QTableView* sample_table(widgets::MainWindow& w);
widgets::SampleModel* sample_model(widgets::MainWindow& w);
widgets::LoadJob* load_job(widgets::MainWindow& w);
widgets::FigureExport* figure_export(widgets::MainWindow& w);
widgets::ResultsExport* results_export(widgets::MainWindow& w);
// The data set the window shows (the sample model's).
std::shared_ptr<const widgets::Dataset> dataset(widgets::MainWindow& w);

// `exe ARGS...` run to its end by tests/support's runner (standard input
// /dev/null, the output through pipes, as QProcess has it); past `timeout_ms`
// it is killed and timed_out.
test_support::RunResult run(const QString& exe, const QStringList& args, int timeout_ms);

// A shown main window with fresh settings.
std::unique_ptr<widgets::MainWindow> make_window();
// Opens through MainWindow::open_file (the File > Open path) and waits for
// the load to end and a frame of it to be drawn; false on timeout/failure.
bool open_and_wait(widgets::MainWindow& w, const QString& path, const io::ReadOptions& o = {},
                   int timeout_ms = 60000);
// The message of the last load_failed seen by open_and_wait ("" if none).
QString last_load_error();
// The status bar's texts, joined by " | ".
QString status_text(widgets::MainWindow& w);
// Opens `path`, which the reader cannot read without a choice: the load fails
// with a message containing `asking` and the format dialog opens (nullptr when
// it does not).
widgets::FormatDialog* format_dialog_after_open(widgets::MainWindow& w, const QString& path,
                                                const QString& asking);
// Runs `action`, then waits for the view to render a new frame.
bool frame_after(widgets::MainWindow& w, const std::function<void()>& action,
                 int timeout_ms = 20000);
// Pixels of `image` within `tolerance` (per channel, 0..255) of `color`.
int count_color(const QImage& image, const render::Rgb& color, int tolerance = 12);
// Pixels that differ from the image's corner (background) colour.
int count_non_background(const QImage& image);
// A writable temporary directory for the whole test program.
QString temp_path(const QString& name);
QString data_file(const QString& name);  // resources/datasets/NAME
// With ROTAVG_SCREENSHOT_DIR set, saves the whole screen there as NAME
// (tools/gui-screenshots.sh uses it for states only a test can reach).
void screenshot(const QString& name);

}  // namespace rotavg::test
