// The view says when the camera moves (issue 10: a 10^6 cloud stays fluid
// because the scene draws it thinned meanwhile): a drag and a run of wheel
// turns each start and stop a move, and the whole cloud is drawn after it.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include "gui_test_util.hpp"

namespace rotavg::test {
namespace {

TEST(MovingView, DragAndWheelStartAndStopAMove) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv"))) << last_load_error().toStdString();
  widgets::SceneView* v = view(*w);
  QSignalSpy moving(v, &widgets::VtkView::moving_changed);
  const QPoint c = v->rect().center();
  QTest::mousePress(v, Qt::LeftButton, {}, c);
  for (int k = 1; k <= 5; ++k) QTest::mouseMove(v, c + QPoint(12 * k, 4 * k), 10);
  QTest::mouseRelease(v, Qt::LeftButton, {}, c + QPoint(60, 20), 10);
  ASSERT_EQ(moving.size(), 2);
  EXPECT_TRUE(moving[0][0].toBool());
  EXPECT_FALSE(moving[1][0].toBool());

  moving.clear();
  for (int k = 0; k < 3; ++k) {
    QWheelEvent wheel(QPointF(c), v->mapToGlobal(QPointF(c)), {}, QPoint(0, 120), Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(v, &wheel);
    QTest::qWait(30);
  }
  ASSERT_EQ(moving.size(), 1);  // one move for the run of turns
  EXPECT_TRUE(moving[0][0].toBool());
  QSignalSpy frame(v, &widgets::VtkView::frame_rendered);
  ASSERT_TRUE(moving.wait(2000));  // it ends 250 ms after the last turn
  EXPECT_FALSE(moving[1][0].toBool());
  EXPECT_TRUE(frame.wait(5000) || frame.size() > 0);  // and the whole cloud is drawn again
}

}  // namespace
}  // namespace rotavg::test
