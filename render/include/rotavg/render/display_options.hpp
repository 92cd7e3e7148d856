// The display options of a figure (point size, colour by, the pi ball, axes,
// ...), described once: settings key, kind, default (that of SceneOptions{}),
// `rotavg render` flag, panel label and help, and text accessors to
// SceneOptions. The GUI's settings ("display/<key>"), its DisplayPanel and
// `rotavg render`'s flags are all built from this table and share its parsing
// and validation: adding an option is one entry in display_options.cpp plus
// its drawing code.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/render/scene.hpp"

namespace rotavg::render {

enum class OptionKind {
  flag,    // "true" or "false"
  number,  // a finite number above 0 and at most NumberSpec::max
  choice,  // one of DisplayOption::choices
};

struct NumberSpec {
  double max = 1;                     // valid values lie in (0, max]
  const char* unit;                   // in help and messages: "pixels"
  double panel_min, panel_max, step;  // the panel's spin box
  int decimals;
  const char* suffix;  // the panel's: " px"
};

struct Choice {
  std::string value;  // the text: "angle"
  std::string label;  // the panel's: "rotation angle"
};

struct DisplayOption {
  std::string key;  // settings "display/<key>"; the object name of the panel's control
  OptionKind kind = OptionKind::flag;
  // `rotavg render`'s flag. A number or choice takes its value. A flag is a
  // switch to the state other than its default (--no-axes, --results); a flag
  // with auto_value instead takes auto|show|hide, and --no-<key> is "hide".
  // Empty: no flag of its own (residual_method: --color-by residual:ID).
  std::string cli;
  std::string label;  // in the panel (UTF-8)
  // A flag: what it shows, "the grid" ("Hide the grid", "Show the grid");
  // else the description, "Point size in pixels".
  std::string help;
  NumberSpec number{};          // OptionKind::number
  std::vector<Choice> choices;  // OptionKind::choice
  std::function<std::string(const SceneOptions&)> get;
  std::function<void(SceneOptions&, const std::string&)> put;  // a valid text (set() checks it)

  // Optional parts.
  // A flag's value in auto mode, from the cloud radius (the ball: ball_suits).
  std::function<bool(double cloud_radius)> auto_value;
  std::string auto_help;  // what auto does
  // The command line's spelling when it differs from the text (--color-by
  // residual:ID); throws std::invalid_argument saying why.
  std::function<void(SceneOptions&, const std::string&)> parse_cli;
  // The panel's control is usable only while this holds.
  std::function<bool(const SceneOptions&)> enabled;

  // The name messages use: the flag, or the key for an option without one.
  std::string name() const;
  std::string default_text() const;  // get(SceneOptions{})
  // Parses and checks `text` and puts it in `options`; throws
  // std::invalid_argument "NAME TEXT: why" and leaves `options` alone.
  void set(SceneOptions& options, const std::string& text) const;
  // As set(), for the value given to `rotavg render`'s flag: parse_cli's
  // spelling, or auto|show|hide for a flag with auto_value. Returns false for
  // "auto" (options untouched: auto_value decides once the data is known).
  bool set_cli(SceneOptions& options, const std::string& text) const;
  std::string cli_help() const;  // for `rotavg render --help`
  std::string tooltip() const;   // for the panel
};

// Every display option, in the panel's order.
const std::vector<DisplayOption>& display_options();
// Throws std::out_of_range for a key not in the table.
const DisplayOption& display_option(std::string_view key);

// The shortest text that reads back as `value` (C locale; "4", "1.3").
std::string format_number(double value);

}  // namespace rotavg::render
