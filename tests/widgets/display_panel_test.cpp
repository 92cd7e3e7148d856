// The display panel is built from render::display_options(): one control per
// entry, set_from/apply_to and the settings round-trip every option.
#include "rotavg/widgets/display_panel.hpp"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>

#include "gui_test_util.hpp"
#include "rotavg/render/display_options.hpp"

using namespace rotavg;
using render::OptionKind;

namespace {

std::vector<std::string> texts(const render::SceneOptions& o) {
  std::vector<std::string> out;
  for (const auto& d : render::display_options()) out.push_back(d.get(o));
  return out;
}

std::vector<std::string> shown(const widgets::DisplayPanel& panel) {
  render::SceneOptions o;
  panel.apply_to(o);
  return texts(o);
}

// Every option away from its default, within the panel's ranges.
render::SceneOptions all_changed() {
  render::SceneOptions o;
  for (const auto& d : render::display_options()) {
    switch (d.kind) {
      case OptionKind::flag:
        d.set(o, d.default_text() == "true" ? "false" : "true");
        break;
      case OptionKind::number:
        d.set(o, render::format_number(d.number.panel_max));
        break;
      case OptionKind::choice:
        d.set(o, d.choices[d.choices.size() - 2].value);  // color_by: index
        break;
    }
  }
  return o;
}

TEST(DisplayPanel, OneControlPerTableEntry) {
  widgets::DisplayPanel panel;
  const auto& table = render::display_options();
  for (const auto& d : table) {
    QWidget* w = panel.control(d.key);
    ASSERT_NE(w, nullptr) << d.key;
    EXPECT_EQ(w->objectName().toStdString(), d.key);
    EXPECT_EQ(panel.findChild<QWidget*>(QString::fromStdString(d.key)), w);
    EXPECT_FALSE(w->toolTip().isEmpty()) << d.key;
    switch (d.kind) {
      case OptionKind::flag:
        ASSERT_NE(qobject_cast<QCheckBox*>(w), nullptr) << d.key;
        EXPECT_EQ(qobject_cast<QCheckBox*>(w)->text().toStdString(), d.label);
        break;
      case OptionKind::number:
        ASSERT_NE(qobject_cast<QDoubleSpinBox*>(w), nullptr) << d.key;
        EXPECT_EQ(qobject_cast<QDoubleSpinBox*>(w)->maximum(), d.number.panel_max);
        break;
      case OptionKind::choice:
        ASSERT_NE(qobject_cast<QComboBox*>(w), nullptr) << d.key;
        EXPECT_EQ(qobject_cast<QComboBox*>(w)->count(), int(d.choices.size()));
        break;
    }
  }
  const auto controls = panel.findChildren<QCheckBox*>().size() +
                        panel.findChildren<QComboBox*>().size() +
                        panel.findChildren<QDoubleSpinBox*>().size();
  EXPECT_EQ(std::size_t(controls), table.size());
  EXPECT_EQ(panel.control("no_such_option"), nullptr);
  EXPECT_EQ(shown(panel), texts(render::SceneOptions{}));  // starts at the defaults
}

TEST(DisplayPanel, SetFromAndApplyToRoundTrip) {
  widgets::DisplayPanel panel;
  QSignalSpy changed(&panel, &widgets::DisplayPanel::changed);
  const render::SceneOptions o = all_changed();
  panel.set_from(o);
  EXPECT_EQ(changed.count(), 0);  // the program's change, not the user's
  EXPECT_EQ(shown(panel), texts(o));
  EXPECT_NE(shown(panel), texts(render::SceneOptions{}));
  // The residual method is usable only while the points are coloured by residual.
  EXPECT_FALSE(panel.control("residual_method")->isEnabled());
  auto* by = qobject_cast<QComboBox*>(panel.control("color_by"));
  by->setCurrentIndex(by->findData("residual"));
  EXPECT_TRUE(panel.control("residual_method")->isEnabled());
  EXPECT_EQ(changed.count(), 1);
  panel.set_from(render::SceneOptions{});
  EXPECT_EQ(shown(panel), texts(render::SceneOptions{}));
}

TEST(DisplayPanel, SetBallIsTheProgramsChoice) {
  widgets::DisplayPanel panel;
  QSignalSpy changed(&panel, &widgets::DisplayPanel::changed);
  QSignalSpy chosen(&panel, &widgets::DisplayPanel::ball_chosen);
  panel.set_ball(false);
  EXPECT_FALSE(qobject_cast<QCheckBox*>(panel.control("ball"))->isChecked());
  EXPECT_EQ(changed.count(), 1);
  EXPECT_EQ(chosen.count(), 0);
  qobject_cast<QCheckBox*>(panel.control("ball"))->click();
  EXPECT_EQ(chosen.count(), 1);
}

TEST(DisplayPanel, SettingsRoundTripAndOldValuesAreRead) {
  const QString path = test::temp_path("display-settings.ini");
  QFile::remove(path);
  const render::SceneOptions o = all_changed();
  {
    widgets::DisplayPanel panel;
    panel.set_from(o);
    QSettings s(path, QSettings::IniFormat);
    panel.save_settings(s);
    for (const auto& d : render::display_options())
      EXPECT_TRUE(s.contains(QString::fromStdString("display/" + d.key))) << d.key;
  }
  {
    QSettings s(path, QSettings::IniFormat);  // read back from the file
    widgets::DisplayPanel panel;
    panel.restore_settings(s);
    EXPECT_EQ(shown(panel), texts(o));
  }
  {
    // As written before the table: colour-by as its index; a bad value and
    // a missing key keep what is shown.
    QSettings s(path, QSettings::IniFormat);
    s.clear();
    s.setValue("display/color_by", 1);
    s.setValue("display/residual_method", "qaa");
    s.setValue("display/point_size", "huge");
    s.setValue("display/grid", false);
    s.sync();
    QSettings file(path, QSettings::IniFormat);
    widgets::DisplayPanel panel;
    panel.restore_settings(file);
    render::SceneOptions got;
    panel.apply_to(got);
    EXPECT_EQ(got.color_by, render::ColorBy::residual);
    EXPECT_EQ(got.residual_method, "qaa");
    EXPECT_EQ(got.point_size, render::SceneOptions{}.point_size);
    EXPECT_FALSE(got.show_grid);
    EXPECT_EQ(got.show_axes, render::SceneOptions{}.show_axes);
  }
}

}  // namespace
