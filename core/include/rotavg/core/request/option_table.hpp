// One table per option group of a request (reading, selection, methods,
// confidence): each entry says how every front end names, reads, writes and
// explains one option. The command line's parser and --help, the window's
// equivalent command, the argv the window hands to rotavg-render, sessions
// and the Python module are all made from these tables, so an option is
// written once (as render/display_options.hpp does for the display).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotavg::request {

enum class OptionKind {
  flag,   // present or not: "true" / "false"
  value,  // takes one value
};

template <typename R>
struct Option {
  std::string key;   // its name in sessions and the Python module: "marker_reference"
  std::string flag;  // on the command line: "--marker-reference"
  OptionKind kind = OptionKind::value;
  std::string type_name;  // the value's placeholder in --help: "SHAPE"
  std::string help;       // what it does, one paragraph
  // The value as text: what `set` reads back to the same request; "" for an
  // option not given (a flag: "true" or "false").
  std::function<std::string(const R&)> get;
  // Sets the value from its text; throws std::invalid_argument with a message
  // that names the flag and the value ("--rows 5:2: the end is before the start").
  std::function<void(R&, const std::string&)> set;
  std::string needs;  // the flag this one needs, e.g. --bootstrap needs --confidence
  // Whether the option is given, for one whose given value may be its default
  // text (--title ''); unset: given when its text is not the default's.
  std::function<bool(const R&)> given;

  std::string default_text() const { return get(R{}); }
  bool is_default(const R& r) const { return given ? !given(r) : get(r) == default_text(); }
};

template <typename R>
using OptionTable = std::vector<Option<R>>;

// An option with a value, read and written by `get` and `set`.
template <typename R>
Option<R> value_option(std::string key, std::string flag, std::string type_name, std::string help,
                       std::function<std::string(const R&)> get,
                       std::function<void(R&, const std::string&)> set, std::string needs = "") {
  Option<R> o;
  o.key = std::move(key);
  o.flag = std::move(flag);
  o.type_name = std::move(type_name);
  o.help = std::move(help);
  o.get = std::move(get);
  o.set = std::move(set);
  o.needs = std::move(needs);
  return o;
}

// A text field, its form checked by `check` (which throws naming the flag).
template <typename R>
Option<R> text_option(std::string key, std::string flag, std::string type_name, std::string help,
                      std::string R::*field, void (*check)(const std::string&) = nullptr) {
  return value_option<R>(
      std::move(key), std::move(flag), std::move(type_name), std::move(help),
      [field](const R& r) { return r.*field; },
      [field, check](R& r, const std::string& v) {
        if (check != nullptr) check(v);
        r.*field = v;
      });
}

// A switch: present ("true") or not.
template <typename R>
Option<R> flag_option(std::string key, std::string flag, std::string help, bool R::*field) {
  Option<R> o;
  o.key = std::move(key);
  o.flag = std::move(flag);
  o.kind = OptionKind::flag;
  o.help = std::move(help);
  o.get = [field](const R& r) { return std::string(r.*field ? "true" : "false"); };
  o.set = [field](R& r, const std::string& v) { r.*field = v != "false"; };
  return o;
}

// A number in (0, 1) (a level) from all of `text`; std::invalid_argument(refusal) otherwise.
double fraction_from(const std::string& text, const std::string& refusal);

// The arguments that write `r` down: every option whose value differs from
// its default, in table order ("--degrees", "--rows", "0:100", ...).
template <typename R>
std::vector<std::string> arguments(const OptionTable<R>& table, const R& r) {
  std::vector<std::string> out;
  for (const Option<R>& o : table) {
    if (o.is_default(r)) continue;
    out.push_back(o.flag);
    if (o.kind == OptionKind::value) out.push_back(o.get(r));
  }
  return out;
}

// The entry of `table` whose flag is `flag`, or null.
template <typename R>
const Option<R>* find_option(const OptionTable<R>& table, const std::string& flag) {
  for (const Option<R>& o : table)
    if (o.flag == flag) return &o;
  return nullptr;
}

}  // namespace rotavg::request
