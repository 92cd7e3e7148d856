// The command line made from a request's option tables (core/request): one
// CLI11 option per entry, with its flag, placeholder, help and default, whose
// value goes through the entry's set (its checks and messages). Every command
// that takes a request's options adds them through this.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotavg/core/request/option_table.hpp"

namespace rotavg::cli {

struct TableFilter {
  std::set<std::string> only;  // the entries' keys to add; empty: every entry
  // key -> an old name, e.g. "--reference": accepted, named in its messages, not in --help.
  std::map<std::string, std::string> alias;
};

// A value an option table refused: a CLI11 validation error (parsing stops
// there), whose message already names the option and the value.
struct OptionRefused : CLI::ValidationError {
  explicit OptionRefused(const std::string& message) : CLI::ValidationError(message) {}
};

namespace detail {

// Sets `e` from `value`; a refusal names `typed` (an alias) where it names the flag.
template <typename R>
void set_as_typed(const request::Option<R>& e, R& target, const std::string& value,
                  const std::string& typed) {
  try {
    e.set(target, value);
  } catch (const std::invalid_argument& error) {
    std::string message = error.what();
    if (typed != e.flag && message.rfind(e.flag, 0) == 0)
      message = typed + message.substr(e.flag.size());
    throw OptionRefused(message);
  }
}

}  // namespace detail

// Adds `table`'s options to `cmd`, setting `target` as they are parsed (a bad
// value: std::invalid_argument out of parse, exit code 2). Options an entry
// `needs` are wired where both are in `cmd`.
template <typename R>
void add_table_options(CLI::App& cmd, const request::OptionTable<R>& table, R& target,
                       const TableFilter& filter = {}) {
  for (const request::Option<R>& e : table) {
    if (!filter.only.empty() && filter.only.count(e.key) == 0) continue;
    std::vector<std::string> names{e.flag};
    if (const auto a = filter.alias.find(e.key); a != filter.alias.end())
      names.push_back(a->second);
    for (const std::string& name : names) {
      CLI::Option* o = nullptr;
      if (e.kind == request::OptionKind::flag) {
        o = cmd.add_flag_callback(
            name, [&target, &e] { e.set(target, "true"); }, e.help);
      } else {
        o = cmd.add_option_function<std::string>(
                   name,
                   [&target, &e, name](const std::string& v) {
                     detail::set_as_typed(e, target, v, name);
                   },
                   e.help)
                ->type_name(e.type_name);
        const std::string d = e.get(target);  // the command's default (plot: its --size)
        if (!d.empty()) o->default_str(d);
      }
      if (name != e.flag) o->group("");  // an old name: works, not listed
      if (!e.needs.empty())
        if (CLI::Option* needed = cmd.get_option_no_throw(e.needs)) o->needs(needed);
    }
  }
}

}  // namespace rotavg::cli
