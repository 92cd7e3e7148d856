// The window as a user drives it: open samples, toggle methods, pick points,
// bad files, exports, a 10^6-row load with progress, persistence.
#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gui_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/axis_trust.hpp"
#include "rotavg/core/confidence.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/core/results_json.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/render/image_compare.hpp"
#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "svg_check.hpp"

using namespace rotavg;
using widgets::MethodsPanel;

namespace {

QString cell(const MethodsPanel& p, const std::string& id, int column) {
  const auto* it = p.table()->item(MethodsPanel::row_of(id), column);
  return it ? it->text() : QString();
}

// Changes display options as the panel does and waits for the new frame.
bool set_display(widgets::MainWindow& w, const std::function<void(render::SceneOptions&)>& f) {
  render::SceneOptions o;
  test::display_panel(w)->apply_to(o);
  f(o);
  test::display_panel(w)->set_from(o);
  return test::frame_after(w, [&] { emit test::display_panel(w)->changed(); });
}
}  // namespace

TEST(Window, SamplesShowTheCoreLibrarysNumbers) {
  auto w = test::make_window();
  for (const char* name :
       {"case1", "case2", "case3", "pendulum", "pendulum-full", "pendulum-markers"}) {
    const QString path = widgets::sample_path(name);
    ASSERT_TRUE(QFileInfo::exists(path)) << name;
    ASSERT_TRUE(test::open_and_wait(*w, path))
        << name << ": " << test::last_load_error().toStdString();
    // Independently: the core library on the same file.
    const io::ReadResult in = io::read_rotations(path.toStdString());
    ASSERT_EQ(test::dataset(*w)->input.set.size(), in.set.size());
    for (const MethodInfo& m : method_catalog()) {
      std::vector<MethodResult> one{average(m.id, in.set)};
      mark_undefined_axes(one, in.set);  // as every front end does (issue 29)
      const MethodResult& r = one[0];
      // "ok, caveat" where the CLI says ok*, and each caveat in plain sight
      // under the table, in the CLI's words.
      const QString status = QString(to_string(r.status)) +
                             (r.warnings.empty() || r.status == Status::failed ? "" : ", caveat");
      EXPECT_EQ(cell(*test::methods_panel(*w), m.id, MethodsPanel::Status), status)
          << name << " " << m.id;
      for (const std::string& caveat : r.warnings) {
        EXPECT_TRUE(
            test::methods_panel(*w)->caveats_text().contains(QString::fromStdString(caveat)))
            << name << " " << m.id << ": " << caveat;
        EXPECT_TRUE(test::methods_panel(*w)->findChild<QLabel*>("caveats")->isVisible()) << name;
      }
      if (r.status == Status::failed) {
        EXPECT_EQ(cell(*test::methods_panel(*w), m.id, MethodsPanel::AngleDeg).toStdString(),
                  r.message);
        continue;
      }
      if (r.axis_only) {  // an axis, no angle
        EXPECT_EQ(cell(*test::methods_panel(*w), m.id, MethodsPanel::AngleDeg).toStdString(), "—");
        EXPECT_EQ(cell(*test::methods_panel(*w), m.id, MethodsPanel::AngleRad).toStdString(), "—");
        EXPECT_TRUE(cell(*test::methods_panel(*w), m.id, MethodsPanel::Axis).startsWith("["));
        continue;
      }
      const AxisAngle aa = axis_angle_from_quat(r.rotation);
      const double shown_deg =
          cell(*test::methods_panel(*w), m.id, MethodsPanel::AngleDeg).toDouble();
      const double shown_rad =
          cell(*test::methods_panel(*w), m.id, MethodsPanel::AngleRad).toDouble();
      EXPECT_NEAR(shown_deg, aa.angle * kDegPerRad, 0.6e-4) << name << " " << m.id;
      EXPECT_NEAR(shown_rad, aa.angle, 0.6e-6) << name << " " << m.id;
      const double rms = cell(*test::methods_panel(*w), m.id, MethodsPanel::RmsDeg).toDouble();
      EXPECT_NEAR(rms, r.residual.rms * kDegPerRad, 0.6e-3) << name << " " << m.id;
    }
  }
}

// Case 3 carries caveats (qaa ambiguous, minima not certified): the panel
// must show them without hovering; the pendulum carries none.
TEST(Window, CaveatsAreShownUnderTheMethodsTable) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, widgets::sample_path("case3")));
  const QString caveats = test::methods_panel(*w)->caveats_text();
  EXPECT_TRUE(caveats.contains("qaa: ")) << caveats.toStdString();
  EXPECT_TRUE(caveats.contains("ambiguous")) << caveats.toStdString();
  EXPECT_TRUE(caveats.contains("not certified")) << caveats.toStdString();
  EXPECT_TRUE(test::methods_panel(*w)->findChild<QLabel*>("caveats")->isVisible());
  ASSERT_TRUE(test::open_and_wait(*w, widgets::sample_path("pendulum")));
  EXPECT_TRUE(test::methods_panel(*w)->caveats_text().isEmpty())
      << test::methods_panel(*w)->caveats_text().toStdString();
  EXPECT_FALSE(test::methods_panel(*w)->findChild<QLabel*>("caveats")->isVisible());
}

TEST(Window, TogglingAMethodAddsAndRemovesItsColour) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  // Only the method colours in the picture: no legend, plain points.
  ASSERT_TRUE(set_display(*w, [](render::SceneOptions& o) {
    o.show_legend = false;
    o.color_by = render::ColorBy::none;
  }));
  const render::Rgb rva = render::method_color("rva");
  const int before = test::count_color(test::view(*w)->grabFramebuffer(), rva);
  EXPECT_GT(before, 30);

  auto* item = test::methods_panel(*w)->table()->item(MethodsPanel::row_of("rva"), 0);
  ASSERT_TRUE(test::frame_after(*w, [&] { item->setCheckState(Qt::Unchecked); }));
  EXPECT_LT(test::count_color(test::view(*w)->grabFramebuffer(), rva), before / 20);

  ASSERT_TRUE(test::frame_after(*w, [&] { item->setCheckState(Qt::Checked); }));
  EXPECT_GT(test::count_color(test::view(*w)->grabFramebuffer(), rva), before * 9 / 10);
}

TEST(Window, ExportedFigureMatchesTheHeadlessRender) {
  auto w = test::make_window();
  const QString data = test::data_file("pendulum.csv");
  ASSERT_TRUE(test::open_and_wait(*w, data));
  const QString gui_png = test::temp_path("gui-export.png");
  const QString ref_png = test::temp_path("headless.png");
  test::figure_export(*w)->export_to(gui_png, 640, 480);
  ASSERT_TRUE(QFileInfo::exists(gui_png));
  // The headless path: `rotavg render` through OSMesa in its own process.
  // Both draw the ball as the cloud calls for it (no ball for the pendulum).
  const test_support::RunResult cli =
      test::run(ROTAVG_CLI, {"render", data, "-o", ref_png, "--size", "640x480"}, 120000);
  ASSERT_FALSE(cli.timed_out);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const render::Image expected = render::read_png(ref_png.toStdString());
  const render::Image actual = render::read_png(gui_png.toStdString());
  const render::CompareResult c = render::compare_images(expected, actual);
  EXPECT_TRUE(c.same_size);
  if (!c.passed) {
    // Keep the evidence next to the test's output.
    const QString dir = QDir::currentPath();
    render::write_png(expected, (dir + "/export-expected.png").toStdString());
    render::write_png(actual, (dir + "/export-actual.png").toStdString());
    render::write_png(c.diff, (dir + "/export-diff.png").toStdString());
    ADD_FAILURE() << c.differing << " differing pixels; see " << dir.toStdString()
                  << "/export-{expected,actual,diff}.png";
  }

  // And a different figure is told apart (the comparison can fail).
  ASSERT_TRUE(set_display(*w, [](render::SceneOptions& o) { o.show_ball = true; }));
  const QString other = test::temp_path("gui-export-noball.png");
  test::figure_export(*w)->export_to(other, 640, 480);
  EXPECT_FALSE(render::compare_images(expected, render::read_png(other.toStdString())).passed);
}

TEST(Window, MalformedFileShowsAnErrorAndKeepsThePreviousDataSet) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case1.csv")));
  const auto before = test::dataset(*w);
  const QString bad = test::temp_path("bad.csv");
  {
    QFile f(bad);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("qw,qx,qy,qz\n1,0,0,0\n0.5,0.5,zz,0.5\n");
  }
  QSignalSpy failed(w.get(), &widgets::MainWindow::load_failed);
  w->open_file(bad);
  ASSERT_TRUE(failed.wait(20000));
  const QString error = failed.first().first().toString();
  EXPECT_TRUE(error.startsWith(bad + ":3:")) << error.toStdString();
  EXPECT_EQ(test::dataset(*w), before);
  EXPECT_EQ(test::sample_model(*w)->rowCount(), 50);
  test::screenshot("gui-error.png");
  bool dialog = false;
  for (auto* box : w->findChildren<QMessageBox*>()) {
    if (box->isVisible() && box->text().contains(":3:")) {
      dialog = true;
      box->close();
    }
  }
  EXPECT_TRUE(dialog);
  // The view still draws the old set.
  ASSERT_TRUE(test::frame_after(*w, [&] { test::view(*w)->request_render(); }));
  EXPECT_GT(test::count_non_background(test::view(*w)->grabFramebuffer()), 1000);
}

TEST(Window, ClickingAPointSelectsThatSample) {
  auto w = test::make_window();
  // Test case 3: three samples far apart, so a click has one answer.
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  widgets::SceneView* view = test::view(*w);
  const render::Rgb marker{0.85, 0.0, 0.85};
  EXPECT_EQ(test::count_color(view->grabFramebuffer(), marker, 40), 0);
  for (std::size_t k : {std::size_t(2), std::size_t(0), std::size_t(1)}) {
    const auto d = view->display_position(k);
    ASSERT_TRUE(d);
    const double dpr = view->devicePixelRatioF();
    const int dev_h = int(std::lround(view->height() * dpr));
    const QPoint logical(int(std::lround(d->x() / dpr)),
                         int(std::lround((dev_h - 1 - d->y()) / dpr)));
    QTest::mouseClick(view, Qt::LeftButton, {}, logical);
    ASSERT_TRUE(view->selected()) << k;
    EXPECT_EQ(*view->selected(), k);
    EXPECT_EQ(test::sample_table(*w)->currentIndex().row(), int(k));
  }
  // The selection marker is drawn (magenta, a colour no method uses).
  ASSERT_TRUE(test::frame_after(*w, [&] { view->request_render(); }));
  EXPECT_GT(test::count_color(view->grabFramebuffer(), marker, 40), 10);
  // A click on empty space selects nothing new.
  QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(5, view->height() - 5));
  EXPECT_EQ(*view->selected(), 1u);
  // And the other way: choosing a table row highlights the sample.
  test::sample_table(*w)->selectRow(0);
  ASSERT_TRUE(view->selected());
  EXPECT_EQ(*view->selected(), 0u);
  // Escape, in the view or in the table, clears the selection everywhere.
  view->setFocus();
  QTest::keyClick(view, Qt::Key_Escape);
  EXPECT_FALSE(view->selected());
  EXPECT_TRUE(test::sample_table(*w)->selectionModel()->selectedRows().isEmpty());
  test::sample_table(*w)->selectRow(2);
  ASSERT_TRUE(view->selected());
  test::sample_table(*w)->setFocus();
  QTest::keyClick(test::sample_table(*w), Qt::Key_Escape);
  EXPECT_FALSE(view->selected());
  ASSERT_TRUE(test::frame_after(*w, [&] { view->request_render(); }));
  EXPECT_EQ(test::count_color(view->grabFramebuffer(), marker, 40), 0);
}

TEST(Window, MillionRowsLoadWithProgressAndAResponsiveWindow) {
  const QString big = test::temp_path("million.csv");
  Case2Options million;  // the paper's spread, 10^6 rows
  million.count = 1000000;
  million.seed = 5;
  io::write_rotations_file(big.toStdString(), generate_case2(million), "quat-wxyz",
                           "10^6 rows for the GUI test");
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));

  std::vector<int> progress;
  QObject::connect(w.get(), &widgets::MainWindow::progress_changed, [&](int p) {
    if (p >= 30 && std::none_of(progress.begin(), progress.end(), [](int q) { return q >= 30; })) {
      test::screenshot("gui-loading.png");
    }
    progress.push_back(p);
  });
  // A timer on the GUI thread: its ticks show the event loop keeps running.
  using clock = std::chrono::steady_clock;
  std::vector<clock::time_point> ticks;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ticks.push_back(clock::now()); });
  timer.start(10);
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  const auto start = clock::now();
  w->open_file(big);
  ASSERT_TRUE(test::load_job(*w)->busy());
  ASSERT_TRUE(QTest::qWaitFor([&] { return loaded.count() > 0; }, 180000));
  const auto end = clock::now();
  timer.stop();
  ASSERT_EQ(test::dataset(*w)->input.set.size(), 1000000u);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back(), 100);
  EXPECT_TRUE(
      std::any_of(progress.begin(), progress.end(), [](int p) { return p > 0 && p < 100; }));
  // Ticks all through the load, no long stall.
  int during = 0;
  double worst_gap_ms = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if (ticks[i] < start || ticks[i] > end) continue;
    ++during;
    if (i > 0) {
      worst_gap_ms = std::max(
          worst_gap_ms, std::chrono::duration<double, std::milli>(ticks[i] - ticks[i - 1]).count());
    }
  }
  const double load_ms = std::chrono::duration<double, std::milli>(end - start).count();
  std::printf("10^6 rows: loaded and averaged in %.0f ms, %d timer ticks, longest gap %.0f ms\n",
              load_ms, during, worst_gap_ms);
  EXPECT_GE(during, 10) << "load took " << load_ms << " ms";
  EXPECT_LT(worst_gap_ms, 1000.0) << "the event loop stalled";
}

TEST(Window, CancelKeepsThePreviousDataSet) {
  const QString big = test::temp_path("cancel-big.csv");
  Case2Options many;
  many.count = 300000;
  many.seed = 9;
  io::write_rotations_file(big.toStdString(), generate_case2(many), "quat-wxyz", "");
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case1.csv")));
  const auto before = test::dataset(*w);
  w->open_file(big);
  ASSERT_TRUE(test::load_job(*w)->busy());
  test::load_job(*w)->cancel();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !test::load_job(*w)->busy(); }, 60000));
  EXPECT_EQ(test::dataset(*w), before);
}

TEST(Window, ExportResultsWritesTheJsonOfRotavgAverage) {
  auto w = test::make_window();
  const QString data = test::data_file("case3.csv");
  ASSERT_TRUE(test::open_and_wait(*w, data));
  const QString json_path = test::temp_path("results.json");
  test::results_export(*w)->export_to(json_path);
  QFile f(json_path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const nlohmann::json got = nlohmann::json::parse(f.readAll().toStdString());
  const auto& d = *test::dataset(*w);
  const InputSummary in = input_summary(d.input);
  // With the dispersion and the outlier flags, as `rotavg average --json` writes them.
  const SetDispersion dispersion = set_dispersion(d.input.set, d.results);
  nlohmann::json expected = results_to_json(in, d.results, &dispersion);
  expected["outliers"] = outliers_to_json(d.outliers);
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(got.contains("dispersion") && got.contains("outliers"));
  EXPECT_EQ(got["methods"].size(), method_catalog().size());

  const QString csv_path = test::temp_path("results.csv");
  test::results_export(*w)->export_to(csv_path);
  QFile c(csv_path);
  ASSERT_TRUE(c.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(c.readAll()).trimmed().split('\n');
  ASSERT_EQ(lines.size(), int(method_catalog().size()) + 1);
  EXPECT_TRUE(lines[1].startsWith(QString::fromStdString(method_catalog()[0].id) + ","));
}

// Export Results and Export Figure write through io::OutputFile: a symbolic
// link is written through (and stays a link), a character device in place, a
// directory or a figure format the name does not say is refused.
TEST(Window, ExportsWriteThroughLinksAndRefuseWhatIsNotAFile) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const auto write = [](const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
  };
  const auto read = [](const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  };
  const QString target = test::temp_path("results-target.json");
  const QString link = test::temp_path("results-link.json");
  write(target, "old");
  ASSERT_TRUE(QFile::link(target, link));
  test::results_export(*w)->export_to(link);
  EXPECT_TRUE(QFileInfo(link).isSymLink());
  EXPECT_TRUE(QJsonDocument::fromJson(read(target)).isObject());

  const QString fig_target = test::temp_path("figure-target.svg");
  const QString fig_link = test::temp_path("figure-link.svg");
  write(fig_target, "old");
  ASSERT_TRUE(QFile::link(fig_target, fig_link));
  test::figure_export(*w)->export_to(fig_link, 320, 240);
  EXPECT_TRUE(QFileInfo(fig_link).isSymLink());
  EXPECT_TRUE(render_test::well_formed_svg_file(fig_target.toStdString()));

  test::results_export(*w)->export_to("/dev/null");
  test::figure_export(*w)->export_to("/dev/null", 320, 240);
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));

  const QString dir = QFileInfo(target).absolutePath();
  const auto entries = [&] {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot).size();
  };
  const auto before = entries();
  EXPECT_THROW(test::results_export(*w)->export_to(dir), io::OutputError);
  EXPECT_THROW(test::figure_export(*w)->export_to(dir, 320, 240), io::OutputError);
  EXPECT_THROW(test::figure_export(*w)->export_to(test::temp_path("figure.jpg"), 320, 240),
               std::invalid_argument);
  EXPECT_THROW(test::results_export(*w)->export_to(test::temp_path("missing/results.json")),
               io::OutputError);
  EXPECT_EQ(entries(), before);  // nothing written, no temporary file left
}

TEST(Window, DisplayOptionsMethodsAndRecentFilesPersist) {
  const QString data = test::data_file("case1.csv");
  {
    auto w = test::make_window();
    ASSERT_TRUE(test::open_and_wait(*w, data));
    ASSERT_TRUE(set_display(*w, [](render::SceneOptions& o) {
      o.point_size = 9;
      o.show_grid = false;
    }));
    test::methods_panel(*w)
        ->table()
        ->item(MethodsPanel::row_of("ri-l1"), 0)
        ->setCheckState(Qt::Unchecked);
    w->close();
  }
  widgets::MainWindow again;  // settings not cleared this time
  render::SceneOptions o;
  test::display_panel(again)->apply_to(o);
  EXPECT_EQ(o.point_size, 9);
  EXPECT_FALSE(o.show_grid);
  const auto shown = test::methods_panel(again)->shown();
  EXPECT_EQ(std::count(shown.begin(), shown.end(), "ri-l1"), 0);
  EXPECT_EQ(shown.size(), parse_method_list("all").size() - 1);  // hinge-axis starts unticked
  const QStringList recent = QSettings().value("recent").toStringList();
  ASSERT_FALSE(recent.isEmpty());
  EXPECT_TRUE(recent.first().endsWith(QFileInfo(data).absoluteFilePath()));
}

TEST(Window, DroppingAFileOpensIt) {
  auto w = test::make_window();
  const QString data = test::data_file("case3.csv");
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(data)});
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(w.get(), &drop);
  ASSERT_TRUE(loaded.wait(30000));
  EXPECT_EQ(test::dataset(*w)->input.set.size(), 3u);
}

TEST(FormatDialog, PreviewShowsTheParsersVerdict) {
  // Four columns, no header: ambiguous until a format is chosen.
  const QString path = test::temp_path("four-columns.csv");
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("1,0,0,0\n0.7071067811865476,0.7071067811865476,0,0\n");
  }
  widgets::FormatDialog dlg(path, io::ReadOptions{});
  EXPECT_FALSE(dlg.preview_error().isEmpty());
  auto* combo = dlg.findChild<QComboBox*>();
  ASSERT_NE(combo, nullptr);
  combo->setCurrentIndex(combo->findData("quat-wxyz"));
  EXPECT_TRUE(dlg.preview_error().isEmpty()) << dlg.preview_error().toStdString();
  EXPECT_EQ(dlg.options().format, "quat-wxyz");
  // A bad row in the preview is shown with its line.
  {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::Append));
    f.write("1,2,oops,4\n");
  }
  widgets::FormatDialog again(path, dlg.options());
  EXPECT_TRUE(again.preview_error().contains(":3:")) << again.preview_error().toStdString();
}

// The pi ball follows each data set (as `rotavg render --ball auto`) until
// the user clicks it; then it stays as they set it, across loads and runs.
TEST(Window, BallFollowsTheDataSetUntilTheUserSetsIt) {
  auto w = test::make_window();
  QCheckBox* ball = nullptr;
  for (QCheckBox* b : test::display_panel(*w)->findChildren<QCheckBox*>())
    if (b->text() == QString::fromUtf8("π ball")) ball = b;
  ASSERT_NE(ball, nullptr);
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("pendulum.csv")));  // |phi| < 0.7
  EXPECT_FALSE(ball->isChecked());
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));  // reaches pi
  EXPECT_TRUE(ball->isChecked());
  ASSERT_TRUE(test::frame_after(*w, [&] { QTest::mouseClick(ball, Qt::LeftButton); }));
  EXPECT_FALSE(ball->isChecked());
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  EXPECT_FALSE(ball->isChecked());                       // the user's choice, not the data's
  w->close();                                            // saves the settings
  auto again = std::make_unique<widgets::MainWindow>();  // settings not cleared this time
  again->resize(1400, 900);
  again->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(again.get(), 10000));
  for (QCheckBox* b : test::display_panel(*again)->findChildren<QCheckBox*>())
    if (b->text() == QString::fromUtf8("π ball")) ball = b;
  ASSERT_TRUE(test::open_and_wait(*again, test::data_file("case3.csv")));
  EXPECT_FALSE(ball->isChecked());
}
