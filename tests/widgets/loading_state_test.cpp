// While a new file loads, the previous file's averages are not shown as if
// they were the new file's (issue 27): the Methods panel is greyed and the
// plot hidden behind a note until the new results arrive; a cancel brings
// the previous file's back.
#include <gtest/gtest.h>

#include <QLabel>
#include <QSignalSpy>
#include <QTest>

#include "gui_test_util.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/widgets/load_job.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/plot_panel.hpp"
#include "rotavg/widgets/plot_view.hpp"

namespace rotavg::test {
namespace {

QString large_file() {
  const QString path = temp_path("loading-state-case2.csv");
  Case2Options o;
  o.count = 300000;
  io::write_rotations_file(path.toStdString(), generate_case2(o), "quat-wxyz", "");
  return path;
}

struct Seen {
  bool methods_enabled = true, plot_shown = true;
  QString note;
};

Seen seen(widgets::MainWindow& w) {
  Seen s;
  s.methods_enabled = methods_panel(w)->isEnabled();
  auto* panel = w.findChild<widgets::PlotPanel*>();
  s.plot_shown = !panel->view()->isHidden();
  auto* note = panel->findChild<QLabel*>("plot_note");
  s.note = note && !note->isHidden() ? note->text() : QString();
  return s;
}

TEST(LoadingState, TheOldAveragesAreGreyedAndThePlotHiddenUntilTheNewArrive) {
  const QString big = large_file();
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  EXPECT_TRUE(seen(*w).methods_enabled);
  EXPECT_TRUE(seen(*w).plot_shown);
  widgets::LoadJob* job = load_job(*w);
  Seen during;
  QObject::connect(job, &widgets::LoadJob::points_ready, w.get(), [&] { during = seen(*w); });
  ASSERT_TRUE(open_and_wait(*w, big)) << last_load_error().toStdString();
  EXPECT_FALSE(during.methods_enabled);
  EXPECT_FALSE(during.plot_shown);
  EXPECT_TRUE(during.note.contains("waiting")) << during.note.toStdString();
  const Seen after = seen(*w);
  EXPECT_TRUE(after.methods_enabled);
  EXPECT_TRUE(after.plot_shown);
  EXPECT_TRUE(after.note.isEmpty()) << after.note.toStdString();
  EXPECT_EQ(w->findChild<widgets::PlotPanel*>()->view()->plot().series().x.size(), 300000u);

  // Cancelled: the previous file's averages and plot come back as they were.
  QObject::connect(job, &widgets::LoadJob::points_ready, job, &widgets::LoadJob::cancel);
  QSignalSpy cancelled(job, &widgets::LoadJob::cancelled);
  w->open_file(big);
  ASSERT_TRUE(cancelled.wait(60000));
  EXPECT_FALSE(during.methods_enabled);
  const Seen back = seen(*w);
  EXPECT_TRUE(back.methods_enabled);
  EXPECT_TRUE(back.plot_shown);
  EXPECT_TRUE(back.note.isEmpty());
}

}  // namespace
}  // namespace rotavg::test
