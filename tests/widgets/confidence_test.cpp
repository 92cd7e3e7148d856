// The methods panel's confidence regions: off, no region columns and the
// figure as before; on, each average's largest semi-axis and axis cone are
// the core's (as `rotavg average --confidence` gives them), the view draws
// the regions, and another level gives other numbers.
#include "rotavg/core/confidence.hpp"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QTableWidget>

#include "gui_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/samples.hpp"
#include "rotavg/widgets/scene_view.hpp"

using namespace rotavg;
using widgets::MethodsPanel;

namespace {

// ri-rv's region at `level` as the core computes it, from the file itself.
Confidence core_region(const QString& path, double level) {
  const io::ReadResult input = io::read_rotations(path.toStdString());
  std::vector<std::string> ids;
  for (const MethodInfo& m : method_catalog()) ids.push_back(m.id);
  std::vector<MethodResult> results = average_all(ids, input.set);
  ConfidenceOptions options;
  options.level = level;
  add_confidence(results, input.set, options);
  return *find_result(results, "ri-rv")->confidence;
}

QString cell(MethodsPanel& p, const char* id, int column) {
  const auto* it = p.table()->item(MethodsPanel::row_of(id), column);
  return it ? it->text() : QString();
}

}  // namespace

TEST(Confidence, RegionsInTheTableAndTheViewAtTheChosenLevel) {
  auto w = test::make_window();
  const QString path = widgets::sample_path("case2");
  ASSERT_TRUE(test::open_and_wait(*w, path));
  MethodsPanel& panel = *test::methods_panel(*w);
  auto* regions = panel.findChild<QCheckBox*>("confidence_regions");
  auto* level = panel.findChild<QDoubleSpinBox*>("confidence_level");
  ASSERT_TRUE(regions && level);
  EXPECT_TRUE(panel.table()->isColumnHidden(MethodsPanel::ConfidenceDeg));
  EXPECT_FALSE(level->isEnabled());
  const QImage before = test::view(*w)->grabFramebuffer();

  ASSERT_TRUE(test::frame_after(*w, [&] { regions->setChecked(true); }));
  EXPECT_FALSE(panel.table()->isColumnHidden(MethodsPanel::ConfidenceDeg));
  EXPECT_FALSE(panel.table()->isColumnHidden(MethodsPanel::AxisConeDeg));
  const Confidence c95 = core_region(path, 0.95);
  EXPECT_EQ(cell(panel, "ri-rv", MethodsPanel::ConfidenceDeg),
            QString::number(to_degrees(c95.semi_axes(0)), 'f', 3));
  EXPECT_EQ(cell(panel, "ri-rv", MethodsPanel::AxisConeDeg),
            QString::number(to_degrees(c95.axis_cone), 'f', 3));
  test::screenshot("gui-confidence.png");  // with ROTAVG_SCREENSHOT_DIR set
  // The regions and the cones' lines are drawn: the picture changed.
  const QImage after = test::view(*w)->grabFramebuffer();
  ASSERT_EQ(after.size(), before.size());
  int changed = 0;
  for (int y = 0; y < after.height(); ++y)
    for (int x = 0; x < after.width(); ++x) changed += after.pixel(x, y) != before.pixel(x, y);
  EXPECT_GT(changed, 500);

  // Another level: the core's numbers at it.
  ASSERT_TRUE(test::frame_after(*w, [&] {
    level->setValue(0.5);
    emit level->editingFinished();
  }));
  const Confidence c50 = core_region(path, 0.5);
  EXPECT_LT(c50.semi_axes(0), c95.semi_axes(0));
  EXPECT_EQ(cell(panel, "ri-rv", MethodsPanel::ConfidenceDeg),
            QString::number(to_degrees(c50.semi_axes(0)), 'f', 3));

  // Off again: the columns go, the figure is the one before.
  ASSERT_TRUE(test::frame_after(*w, [&] { regions->setChecked(false); }));
  EXPECT_TRUE(panel.table()->isColumnHidden(MethodsPanel::ConfidenceDeg));
  EXPECT_EQ(test::view(*w)->grabFramebuffer(), before);
}
