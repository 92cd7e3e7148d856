// The table of display options: every entry round-trips its text, refuses a
// bad value with a message naming the option, and defaults to SceneOptions{}.
#include "rotavg/render/display_options.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace rotavg::render {
namespace {

// Every option's text in `o`, in the table's order.
std::vector<std::string> texts(const SceneOptions& o) {
  std::vector<std::string> out;
  for (const auto& d : display_options()) out.push_back(d.get(o));
  return out;
}

// A valid text of `d` other than its default.
std::string other_value(const DisplayOption& d) {
  switch (d.kind) {
    case OptionKind::flag:
      return d.default_text() == "true" ? "false" : "true";
    case OptionKind::number:
      return format_number(d.number.max / 3);
    case OptionKind::choice:
      break;
  }
  return d.choices.back().value == d.default_text() ? d.choices.front().value
                                                    : d.choices.back().value;
}

// Values `d` must refuse.
std::vector<std::string> bad_values(const DisplayOption& d) {
  switch (d.kind) {
    case OptionKind::flag:
      return {"", "yes", "1", "TRUE"};
    case OptionKind::number:
      return {"",     "0", "-1", "nan", "inf", "abc", "4px", format_number(d.number.max * 1.01),
              "1e400"};
    case OptionKind::choice:
      break;
  }
  return {"", "nope", d.choices.front().value + " "};
}

TEST(DisplayOptions, KeysAndFlagsAreUniqueAndEveryEntryIsComplete) {
  std::set<std::string> keys, flags;
  for (const auto& d : display_options()) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key;
    if (!d.cli.empty()) {
      EXPECT_TRUE(flags.insert(d.cli).second) << d.cli;
      EXPECT_EQ(d.cli.rfind("--", 0), 0u) << d.cli;
    }
    EXPECT_FALSE(d.label.empty()) << d.key;
    EXPECT_FALSE(d.help.empty()) << d.key;
    EXPECT_FALSE(d.cli_help().empty()) << d.key;
    EXPECT_FALSE(d.tooltip().empty()) << d.key;
    EXPECT_TRUE(d.get && d.put) << d.key;
    if (d.kind == OptionKind::choice) {
      EXPECT_FALSE(d.choices.empty()) << d.key;
    }
    if (d.kind == OptionKind::number) {  // the panel's range lies within the valid one
      EXPECT_GT(d.number.panel_min, 0) << d.key;
      EXPECT_LE(d.number.panel_max, d.number.max) << d.key;
    }
    EXPECT_EQ(&display_option(d.key), &d);
  }
  EXPECT_THROW(display_option("no_such_option"), std::out_of_range);
}

TEST(DisplayOptions, DefaultsAreThoseOfSceneOptions) {
  const SceneOptions plain;
  for (const auto& d : display_options()) {
    SceneOptions o;
    ASSERT_NO_THROW(d.set(o, d.default_text())) << d.key;
    EXPECT_EQ(texts(o), texts(plain)) << d.key;
  }
  EXPECT_EQ(display_option("point_size").default_text(), format_number(plain.point_size));
  EXPECT_EQ(display_option("axis_length").default_text(), format_number(plain.axis_length));
  EXPECT_EQ(display_option("color_by").default_text(), "angle");
  EXPECT_EQ(display_option("ball").default_text(), plain.show_ball ? "true" : "false");
  EXPECT_EQ(display_option("results_text").default_text(),
            plain.show_results_text ? "true" : "false");
}

TEST(DisplayOptions, EveryEntryRoundTripsItsText) {
  for (const auto& d : display_options()) {
    const std::string value = other_value(d);
    ASSERT_NE(value, d.default_text()) << d.key;
    SceneOptions o;
    d.set(o, value);
    EXPECT_EQ(d.get(o), value) << d.key;
    SceneOptions again;
    d.set(again, d.get(o));  // get -> set -> get
    EXPECT_EQ(d.get(again), d.get(o)) << d.key;
    EXPECT_EQ(texts(again), texts(o)) << d.key;  // and no other option moved
    SceneOptions plain;
    std::vector<std::string> expected = texts(plain);
    for (std::size_t i = 0; i < display_options().size(); ++i)
      if (&display_options()[i] == &d) expected[i] = value;
    EXPECT_EQ(texts(o), expected) << d.key;
  }
  // Numbers keep every bit.
  SceneOptions o;
  display_option("axis_length").set(o, format_number(1.0 / 3.0));
  EXPECT_EQ(o.axis_length, 1.0 / 3.0);
  for (const auto& c : display_option("color_by").choices) {
    display_option("color_by").set(o, c.value);
    EXPECT_EQ(display_option("color_by").get(o), c.value);
  }
}

TEST(DisplayOptions, BadValuesAreRefusedNamingTheOption) {
  for (const auto& d : display_options()) {
    for (const std::string& bad : bad_values(d)) {
      SceneOptions o;
      o.point_size = 7;  // a value set() must leave alone
      const std::vector<std::string> before = texts(o);
      try {
        d.set(o, bad);
        ADD_FAILURE() << d.key << " took '" << bad << "'";
      } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(d.name() + " ", 0), 0u) << d.key << ": " << what;
        EXPECT_NE(what.find("expected"), std::string::npos) << what;
      }
      EXPECT_EQ(texts(o), before) << d.key << " '" << bad << "'";
    }
  }
  SceneOptions o;
  try {
    display_option("point_size").set(o, "1e308");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "--point-size 1e+308: expected a number above 0 and at most 100 (pixels)");
  }
}

TEST(DisplayOptions, CommandLineSpellings) {
  SceneOptions o;
  const DisplayOption& by = display_option("color_by");
  EXPECT_TRUE(by.set_cli(o, "residual:qaa"));
  EXPECT_EQ(o.color_by, ColorBy::residual);
  EXPECT_EQ(o.residual_method, "qaa");
  // The command line wants the method: "residual" alone is the panel's text only.
  EXPECT_THROW(by.set_cli(o, "residual"), std::invalid_argument);
  try {
    by.set_cli(o, "hue");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--color-by hue: unknown colouring 'hue'", 0), 0u)
        << e.what();
  }
  EXPECT_EQ(o.residual_method, "qaa");  // a refused value changes nothing
  const DisplayOption& ball = display_option("ball");
  ASSERT_TRUE(ball.auto_value);
  o.show_ball = true;
  EXPECT_FALSE(ball.set_cli(o, "auto"));
  EXPECT_TRUE(o.show_ball);
  EXPECT_TRUE(ball.set_cli(o, "hide"));
  EXPECT_FALSE(o.show_ball);
  EXPECT_TRUE(ball.set_cli(o, "show"));
  EXPECT_TRUE(o.show_ball);
  try {
    ball.set_cli(o, "maybe");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--ball maybe: expected auto, show or hide");
  }
  EXPECT_EQ(ball.auto_value(0.1), ball_suits(0.1));
  EXPECT_EQ(ball.auto_value(3.0), ball_suits(3.0));
  EXPECT_TRUE(display_option("point_size").set_cli(o, "+9"));
  EXPECT_EQ(o.point_size, 9);
}

TEST(DisplayOptions, ResidualMethodIsUsableOnlyForResidualColours) {
  const DisplayOption& m = display_option("residual_method");
  ASSERT_TRUE(m.enabled);
  SceneOptions o;
  EXPECT_FALSE(m.enabled(o));
  o.color_by = ColorBy::residual;
  EXPECT_TRUE(m.enabled(o));
}

}  // namespace
}  // namespace rotavg::render
