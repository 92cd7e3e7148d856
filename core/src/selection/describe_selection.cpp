// A selection in words, for the table, the JSON and error messages.
#include <cstdio>
#include <limits>
#include <string>

#include "rotavg/core/selection.hpp"

namespace rotavg {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v + 0.0);  // + 0.0: -0 prints as 0
  return buf;
}

std::string time_words(const TimeRange& t, bool index) {
  const std::string unit = index ? "" : " s";
  const bool from = t.from > -std::numeric_limits<double>::infinity();
  const bool to = t.to < std::numeric_limits<double>::infinity();
  std::string s = index ? "index " : "time ";
  if (from && to)
    s += num(t.from) + unit + " to " + num(t.to) + unit;
  else if (from)
    s += "from " + num(t.from) + unit;
  else if (to)
    s += "up to " + num(t.to) + unit;
  else
    s += "any";
  // A set without times falls back to the sample index: say so.
  return index ? s + " (the set has no times)" : s;
}

std::string axis_words(const AngleAbout& a, const std::optional<Vec3>& axis) {
  std::string s = a.sign == AngleSign::positive ? "positive" : "negative";
  s += " angle about ";
  const std::optional<Vec3>& v = a.axis ? a.axis : axis;
  if (v) s += "[" + num(v->x()) + ", " + num(v->y()) + ", " + num(v->z()) + "]";
  if (!a.method.empty())
    s += (v ? " (the " : "the ") + a.method + " average's axis" + (v ? ")" : "");
  return s;
}

}  // namespace

std::string describe_selection(const SampleSelection& sel, const RotationSet& set,
                               const std::optional<Vec3>& axis) {
  std::string s;
  const auto add = [&s](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (sel.rows)
    add("rows " + std::to_string(sel.rows->begin) + ":" +
        (sel.rows->end ? std::to_string(*sel.rows->end) : std::string()));
  if (sel.time) add(time_words(*sel.time, set.times.empty()));
  if (sel.angle) add(axis_words(*sel.angle, axis));
  if (sel.invert) s = s.empty() ? "the inverse of all samples" : "all but " + s;
  if (!sel.excluded.empty()) {
    std::size_t k = 0;
    for (bool e : sel.excluded) k += e;
    add(std::to_string(k) + " excluded");
  }
  return s.empty() ? "all samples" : s;
}

}  // namespace rotavg
