// File > Save Session / Open Session (issue 27): a session saved after a
// subset, a method hidden and a turned camera, opened in a fresh window,
// gives the same methods table, samples averaged, methods drawn and camera;
// a corrupt or wrong session says what is wrong and changes nothing.
#include "rotavg/widgets/session.hpp"

#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QMessageBox>
#include <QTableWidget>
#include <QTest>

#include "dialog_driver.hpp"
#include "gui_test_util.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/render_command_line.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::test {
namespace {

widgets::ActiveSubset* subset(widgets::MainWindow& w) {
  return w.findChild<widgets::ActiveSubset*>("active_subset");
}

bool settled(widgets::MainWindow& w) {
  const widgets::ActiveSubset* s = subset(w);
  return QTest::qWaitFor(
      [&] {
        return s->model()->dataset() && !s->busy() && s->shown_included() == s->model()->included();
      },
      30000);
}

// Every cell of the methods table but the times, row by row.
std::string methods_cells(widgets::MainWindow& w) {
  QStringList cells;
  const QTableWidget* t = methods_panel(w)->table();
  for (int r = 0; r < t->rowCount(); ++r)
    for (int c = 0; c < t->columnCount(); ++c)
      if (c != widgets::MethodsPanel::TimeMs)
        cells << (t->item(r, c) ? t->item(r, c)->text() : QString());
  return cells.join('|').toStdString();
}

// The step taking the window's error box (opened window-modal): its texts.
std::function<void(QWidget*)> take_error(QString* text) {
  return [text](QWidget* modal) {
    auto* box = qobject_cast<QMessageBox*>(modal);
    ASSERT_NE(box, nullptr) << modal->metaObject()->className();
    *text = box->text() + "\n" + box->informativeText();
    box->close();
  };
}

TEST(Session, SavedAndOpenedInAFreshWindowGivesTheSameViewAndNumbers) {
  const QString session = temp_path("saved.rotavg.json");
  QFile::remove(session);
  std::string cells;
  std::vector<std::string> shown;
  widgets::CameraPose pose;
  std::vector<bool> included;
  {
    auto w = make_window();
    ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
    w->select_sample(3);
    w->findChild<QAction*>("exclude_selected")->trigger();
    w->select_sample(40);
    w->findChild<QAction*>("exclude_selected")->trigger();
    ASSERT_TRUE(settled(*w));
    methods_panel(*w)->set_shown({"ri-rv", "qaa"});
    ASSERT_TRUE(frame_after(*w, [&] { w->apply_view("+x"); }));
    cells = methods_cells(*w);
    shown = methods_panel(*w)->shown();
    pose = widgets::camera_pose(view(*w)->scene());
    included = subset(*w)->model()->included();
    on_modal_dialogs({choose_file(session)});
    action(*w, "Save Sessi&on…")->trigger();
    ASSERT_TRUE(QFile::exists(session));
  }
  auto fresh = make_window();
  EXPECT_NE(methods_cells(*fresh), cells);
  on_modal_dialogs({choose_file(session)});
  action(*fresh, "Open &Session…")->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return dataset(*fresh) != nullptr; }, 30000));
  ASSERT_TRUE(
      QTest::qWaitFor([&] { return subset(*fresh)->model()->included() == included; }, 30000));
  ASSERT_TRUE(settled(*fresh));
  EXPECT_EQ(subset(*fresh)->model()->count(), 98u);
  EXPECT_EQ(methods_cells(*fresh), cells);
  EXPECT_EQ(methods_panel(*fresh)->shown(), shown);
  const widgets::CameraPose now = widgets::camera_pose(view(*fresh)->scene());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(now.position[i], pose.position[i]) << i;
    EXPECT_EQ(now.focal[i], pose.focal[i]) << i;
    EXPECT_EQ(now.up[i], pose.up[i]) << i;
  }
  EXPECT_EQ(now.view_angle, pose.view_angle);
}

TEST(Session, ACorruptOrWrongSessionIsReportedAndChangesNothing) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv")));
  const auto before = dataset(*w);
  struct Case {
    const char* name;
    const char* text;
    const char* says;
  };
  const Case cases[] = {
      {"cut.rotavg.json", "{\"rotavg_session\": 1, \"analysis\": {", "not JSON"},
      {"other.rotavg.json", "[1, 2, 3]", "not a session"},
      {"rows.rotavg.json",
       "{\"rotavg_session\": 1, \"analysis\": {\"path\": \"x.csv\", \"selection\": "
       "{\"rows\": \"5:2\"}}}",
       "--rows"},
      {"key.rotavg.json",
       "{\"rotavg_session\": 1, \"analysis\": {\"path\": \"x.csv\", "
       "\"read\": {\"colour\": \"red\"}}}",
       "read.colour"},
      {"gone.rotavg.json",
       "{\"rotavg_session\": 1, \"analysis\": {\"path\": \"/nonexistent/data.csv\"}}",
       "is not there"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const QString path = temp_path(c.name);
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(c.text);
    f.close();
    QString error;
    on_modal_dialogs({choose_file(path), take_error(&error)});
    action(*w, "Open &Session…")->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !error.isEmpty(); }, 5000));
    EXPECT_TRUE(error.contains(c.name)) << error.toStdString();
    EXPECT_TRUE(error.contains(c.says)) << error.toStdString();
    EXPECT_EQ(dataset(*w), before);
  }
}

}  // namespace
}  // namespace rotavg::test
