#include "request_options.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace rotavg::python {
namespace {

// The table's message names the command-line flag; the Python user wrote the key.
std::string with_key(const std::string& message, const std::string& flag, const std::string& key) {
  return message.rfind(flag, 0) == 0 ? key + message.substr(flag.size()) : message;
}

template <typename R>
std::string value_text(const request::Option<R>& o, const py::handle& value) {
  if (o.kind == request::OptionKind::flag) {
    if (!py::isinstance<py::bool_>(value))
      throw py::type_error(o.key + " takes True or False, not " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    return value.cast<bool>() ? "true" : "false";
  }
  if (py::isinstance<py::bool_>(value))
    throw py::type_error(o.key + " takes " + o.type_name + " (a str or a number), not a bool");
  if (py::isinstance<py::str>(value) || py::isinstance<py::int_>(value) ||
      py::isinstance<py::float_>(value))
    return py::str(value);  // repr of a float: the same double read back
  throw py::type_error(o.key + " takes " + o.type_name + " (a str or a number), not " +
                       std::string(py::str(value.get_type().attr("__name__"))));
}

template <typename R>
bool set_option(const request::OptionTable<R>& table, R& target, const std::string& key,
                const py::handle& value) {
  for (const request::Option<R>& o : table) {
    if (o.key != key) continue;
    if (value.is_none()) return true;
    const std::string text = value_text(o, value);
    try {
      o.set(target, text);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(with_key(e.what(), o.flag, o.key));
    }
    return true;
  }
  return false;
}

bool wanted(const std::vector<std::string>& groups, const char* group) {
  return std::find(groups.begin(), groups.end(), group) != groups.end();
}

template <typename R>
void list_entries(py::list& out, const char* group, const request::OptionTable<R>& table) {
  for (const request::Option<R>& o : table) {
    py::dict d;
    d["group"] = group;
    d["key"] = o.key;
    d["flag"] = o.flag;
    d["kind"] = o.kind == request::OptionKind::flag ? "flag" : "value";
    d["type_name"] = o.type_name;
    d["help"] = o.help;
    d["default"] = o.default_text();
    d["needs"] = o.needs;
    out.append(d);
  }
}

// The entry whose flag is `flag` in any table is away from its default.
bool given(const request::AnalysisRequest& r, const std::string& flag) {
  const auto in = [&flag](const auto& table, const auto& value) {
    const auto* o = request::find_option(table, flag);
    return o != nullptr && !o->is_default(value);
  };
  return in(request::read_option_table(), r.read) ||
         in(request::selection_option_table(), r.selection) ||
         in(request::methods_option_table(), r.methods) ||
         in(request::confidence_option_table(), r.confidence);
}

// An option given without the one it needs (bootstrap without confidence), as
// the command line refuses it.
template <typename R>
void check_needs(const request::AnalysisRequest& r, const request::OptionTable<R>& table,
                 const R& value) {
  for (const request::Option<R>& o : table) {
    if (o.needs.empty() || o.is_default(value) || given(r, o.needs)) continue;
    const std::string need = o.needs.substr(o.needs.find_first_not_of('-'));
    std::string need_key = need;
    std::replace(need_key.begin(), need_key.end(), '-', '_');
    throw py::value_error(o.key + " needs " + need_key);
  }
}

}  // namespace

void apply_options(request::AnalysisRequest& r, const py::dict& options,
                   const std::vector<std::string>& groups) {
  for (const auto& [k, value] : options) {
    const std::string key = py::str(k);
    const bool found =
        (wanted(groups, "read") && set_option(request::read_option_table(), r.read, key, value)) ||
        (wanted(groups, "selection") &&
         set_option(request::selection_option_table(), r.selection, key, value)) ||
        (wanted(groups, "methods") &&
         set_option(request::methods_option_table(), r.methods, key, value)) ||
        (wanted(groups, "confidence") &&
         set_option(request::confidence_option_table(), r.confidence, key, value));
    if (!found) throw py::type_error("unexpected keyword argument '" + key + "'");
  }
  check_needs(r, request::read_option_table(), r.read);
  check_needs(r, request::selection_option_table(), r.selection);
  check_needs(r, request::methods_option_table(), r.methods);
  check_needs(r, request::confidence_option_table(), r.confidence);
}

py::list option_entries() {
  py::list out;
  list_entries(out, "read", request::read_option_table());
  list_entries(out, "selection", request::selection_option_table());
  list_entries(out, "methods", request::methods_option_table());
  list_entries(out, "confidence", request::confidence_option_table());
  return out;
}

}  // namespace rotavg::python
