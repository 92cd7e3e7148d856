// The table of display options and their parsing (display_options.hpp).
#include "rotavg/render/display_options.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "rotavg/core/methods.hpp"

namespace rotavg::render {
namespace {

// printf's %g in the C locale, whatever the process's locale.
std::string format_g(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 6);
  return std::string(buf, r.ptr);
}

// A whole-text number ("+4" too, as the command line took before); false for
// anything else.
bool parse_number(const std::string& text, double& value) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  const auto r = std::from_chars(first, last, value);
  return r.ec == std::errc() && r.ptr == last;
}

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
  return s;
}

// "a, b or c"
std::string alternatives(const std::vector<std::string>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + values[i];
  return out;
}

DisplayOption entry(const char* key, OptionKind kind, const char* cli, const char* label,
                    const char* help) {
  DisplayOption o;
  o.key = key;
  o.kind = kind;
  o.cli = cli;
  o.label = label;
  o.help = help;
  return o;
}

DisplayOption flag(const char* key, bool SceneOptions::*member, const char* cli, const char* label,
                   const char* help) {
  DisplayOption o = entry(key, OptionKind::flag, cli, label, help);
  o.get = [member](const SceneOptions& s) { return std::string(s.*member ? "true" : "false"); };
  o.put = [member](SceneOptions& s, const std::string& t) { s.*member = t == "true"; };
  return o;
}

DisplayOption number(const char* key, double SceneOptions::*member, const char* cli,
                     const char* label, const char* help, NumberSpec spec) {
  DisplayOption o = entry(key, OptionKind::number, cli, label, help);
  o.number = spec;
  o.get = [member](const SceneOptions& s) { return format_number(s.*member); };
  o.put = [member](SceneOptions& s, const std::string& t) {
    double v = 0;
    parse_number(t, v);
    s.*member = v;
  };
  return o;
}

// get and put are the caller's.
DisplayOption choice(const char* key, const char* cli, const char* label, const char* help,
                     std::vector<Choice> choices) {
  DisplayOption o = entry(key, OptionKind::choice, cli, label, help);
  o.choices = std::move(choices);
  return o;
}

const std::pair<ColorBy, const char*> kColorBy[] = {{ColorBy::angle, "angle"},
                                                    {ColorBy::residual, "residual"},
                                                    {ColorBy::index, "index"},
                                                    {ColorBy::none, "none"}};

DisplayOption color_by() {
  DisplayOption o = choice("color_by", "--color-by", "Colour by",
                           "Point colours: angle, residual:ID, index, none",
                           {{"angle", "rotation angle"},
                            {"residual", "residual to method"},
                            {"index", "sample index"},
                            {"none", "none (one colour)"}});
  o.get = [](const SceneOptions& s) {
    for (const auto& [by, text] : kColorBy)
      if (by == s.color_by) return std::string(text);
    return std::string("angle");
  };
  o.put = [](SceneOptions& s, const std::string& t) {
    for (const auto& [by, text] : kColorBy)
      if (t == text) s.color_by = by;
  };
  o.parse_cli = [](SceneOptions& s, const std::string& t) {
    s.color_by = parse_color_by(t, &s.residual_method);
  };
  return o;
}

DisplayOption residual_method() {
  std::vector<Choice> ids;
  for (const auto& m : method_catalog()) ids.push_back({m.id, m.id});
  DisplayOption o = choice("residual_method", "", "Residual to",
                           "The method whose residuals colour the points (--color-by residual:ID)",
                           std::move(ids));
  o.get = [](const SceneOptions& s) { return s.residual_method; };
  o.put = [](SceneOptions& s, const std::string& t) { s.residual_method = t; };
  o.enabled = [](const SceneOptions& s) { return s.color_by == ColorBy::residual; };
  return o;
}

DisplayOption ball() {
  DisplayOption o = flag("ball", &SceneOptions::show_ball, "--ball", "\xCF\x80 ball",
                         "the ball of radius pi around the rotation vectors");
  o.auto_value = ball_suits;
  o.auto_help =
      "shown when the cloud reaches |phi| >= pi/2; else the view frames the data, as the "
      "paper's Fig. 4";
  return o;
}

std::vector<DisplayOption> make_table() {
  return {
      number("point_size", &SceneOptions::point_size, "--point-size", "Point size",
             "Point size in pixels", {max_point_size, "pixels", 1, 30, 1, 0, " px"}),
      color_by(),
      residual_method(),
      ball(),
      flag("axes", &SceneOptions::show_axes, "--no-axes", "axes", "the axes and their tick labels"),
      flag("grid", &SceneOptions::show_grid, "--no-grid", "grid", "the grid"),
      flag("legend", &SceneOptions::show_legend, "--no-legend", "legend",
           "the legend and colour bar"),
      flag("note", &SceneOptions::show_note, "--no-note", "note",
           "the note on rotation vectors at the top"),
      flag("outliers", &SceneOptions::show_outliers, "--no-outliers", "outliers",
           "a cross over each sample flagged as an outlier (--outlier-level)"),
      flag("results_text", &SceneOptions::show_results_text, "--results", "results text",
           "each method's angle and axis in the figure"),
      number("axis_length", &SceneOptions::axis_length, "--axis-length", "Axis lines",
             "Method axis lines' half-length as a multiple of the cloud radius",
             {max_axis_length, "multiples of the cloud radius", 0.2, 5, 0.1, 1,
              " \xC3\x97 cloud radius"}),
  };
}

}  // namespace

std::string format_number(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);  // shortest round trip
  return std::string(buf, r.ptr);
}

std::string DisplayOption::name() const { return cli.empty() ? key : cli; }

std::string DisplayOption::default_text() const { return get(SceneOptions{}); }

void DisplayOption::set(SceneOptions& options, const std::string& text) const {
  const auto refuse = [&](const std::string& why) {
    throw std::invalid_argument(name() + " " + text + ": " + why);
  };
  switch (kind) {
    case OptionKind::flag:
      if (text != "true" && text != "false") refuse("expected true or false");
      break;
    case OptionKind::number: {
      double v = 0;
      const bool ok = parse_number(text, v);
      if (!ok || !(v > 0 && v <= number.max)) {
        // The value as printf's %g shows it ("1e+308"), as the command line always said.
        throw std::invalid_argument(name() + " " + (ok ? format_g(v) : text) +
                                    ": expected a number above 0 and at most " +
                                    format_g(number.max) + " (" + number.unit + ")");
      }
      break;
    }
    case OptionKind::choice: {
      std::vector<std::string> values;
      for (const auto& c : choices) values.push_back(c.value);
      if (std::find(values.begin(), values.end(), text) == values.end())
        refuse("expected " + alternatives(values));
      break;
    }
  }
  put(options, text);
}

bool DisplayOption::set_cli(SceneOptions& options, const std::string& text) const {
  if (parse_cli) {
    SceneOptions changed = options;
    try {
      parse_cli(changed, text);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(name() + " " + text + ": " + e.what());
    }
    options = changed;
    return true;
  }
  if (kind == OptionKind::flag && auto_value) {
    if (text == "auto") return false;
    if (text != "show" && text != "hide")
      throw std::invalid_argument(name() + " " + text + ": expected auto, show or hide");
    put(options, text == "show" ? "true" : "false");
    return true;
  }
  set(options, text);
  return true;
}

std::string DisplayOption::cli_help() const {
  switch (kind) {
    case OptionKind::flag:
      if (auto_value) return capitalised(help) + ": show, hide, or auto (" + auto_help + ")";
      return (default_text() == "true" ? "Hide " : "Show ") + help;
    case OptionKind::number:
      return help + " (above 0, at most " + format_g(number.max) + ")";
    case OptionKind::choice:
      break;
  }
  return help;
}

std::string DisplayOption::tooltip() const {
  if (kind != OptionKind::flag) return help;
  std::string tip = "Show " + help;
  if (auto_value)
    tip += ". Until you set it, it follows the data, as `rotavg render " + cli +
           " auto`: " + auto_help;
  return tip;
}

const std::vector<DisplayOption>& display_options() {
  static const std::vector<DisplayOption> table = make_table();
  return table;
}

const DisplayOption& display_option(std::string_view key) {
  for (const auto& o : display_options())
    if (o.key == key) return o;
  throw std::out_of_range("no display option '" + std::string(key) + "'");
}

}  // namespace rotavg::render
