// A large data set's points are drawn while its averages are computed (issue
// 10: from Open to the drawn cloud of 10^6 samples under 1.5 s;
// tests/bench_gui times it): points_ready comes first, the view shows them
// and picks nothing, and Cancel meanwhile brings back the previous data set
// with its selection. Small sets are drawn once, with their averages.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <string>
#include <vector>

#include "gui_test_util.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"

namespace rotavg::test {
namespace {

QString case2_file(int count) {
  const QString path = temp_path(QString("case2-%1.csv").arg(count));
  Case2Options o;
  o.count = count;
  io::write_rotations_file(path.toStdString(), generate_case2(o), "quat-wxyz", "");
  return path;
}

TEST(PointsFirst, ALargeSetsPointsAreDrawnBeforeItsAverages) {
  const QString path = case2_file(int(widgets::LoadJob::kPointsFirst) * 2);
  auto w = make_window();
  widgets::LoadJob* job = load_job(*w);
  std::vector<std::string> order;
  bool showing = false;
  int drawn = 0;
  QObject::connect(job, &widgets::LoadJob::points_ready, w.get(), [&] {
    order.push_back("points");
    QObject::connect(view(*w), &widgets::VtkView::frame_rendered, w.get(), [&] {
      if (drawn || order.size() != 1) return;
      showing = view(*w)->showing_points_first();
      drawn = count_non_background(view(*w)->grabFramebuffer());
    });
  });
  QObject::connect(job, &widgets::LoadJob::loaded, w.get(), [&] { order.push_back("loaded"); });
  ASSERT_TRUE(open_and_wait(*w, path)) << last_load_error().toStdString();
  EXPECT_EQ(order, (std::vector<std::string>{"points", "loaded"}));
  EXPECT_FALSE(view(*w)->showing_points_first());  // the whole data set now
  EXPECT_EQ(dataset(*w)->results.size(), method_catalog().size());
  // The frame asked for on points_ready is painted before the worker, which
  // still averages 10^5 samples, can report.
  EXPECT_TRUE(showing);
  EXPECT_GT(drawn, 1000);
}

TEST(PointsFirst, CancelWhileTheAveragesAreComputedBringsBackThePreviousSet) {
  const QString big = case2_file(1000000);
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  w->select_sample(3);
  QTest::qWait(50);
  const double radius = view(*w)->scene().cloud_radius();
  widgets::LoadJob* job = load_job(*w);
  QObject::connect(job, &widgets::LoadJob::points_ready, job, &widgets::LoadJob::cancel);
  QSignalSpy points(job, &widgets::LoadJob::points_ready);
  QSignalSpy cancelled(job, &widgets::LoadJob::cancelled);
  w->open_file(big);
  ASSERT_TRUE(cancelled.wait(60000));
  EXPECT_EQ(points.size(), 1);
  EXPECT_FALSE(view(*w)->showing_points_first());
  EXPECT_EQ(view(*w)->scene().cloud_radius(), radius);
  EXPECT_EQ(dataset(*w)->input.set.size(), 100u);
  ASSERT_TRUE(view(*w)->selected());
  EXPECT_EQ(*view(*w)->selected(), 3u);
}

TEST(PointsFirst, ASmallSetIsDrawnOnceWithItsAverages) {
  auto w = make_window();
  QSignalSpy points(load_job(*w), &widgets::LoadJob::points_ready);
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  EXPECT_EQ(points.size(), 0);
}

}  // namespace
}  // namespace rotavg::test
