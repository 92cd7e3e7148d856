#include <algorithm>
// The comparison of `rotavg average --expect`: two records, field by field.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/results_expect.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
namespace {

std::string weighting(const ResultsRecord& r) {
  return r.weighted ? "weighted (" + r.weights_column + ")" : "unweighted";
}

// The shortest text that reads back as the same numbers (nlohmann's dump),
// sign chosen as w >= 0 so that q and -q print alike.
std::string quat_text(const Quat& q) {
  const Quat c = canonical(q);
  return nlohmann::json{c.w(), c.x(), c.y(), c.z()}.dump();
}

std::string axis_text(const Vec3& a) { return nlohmann::json{a.x(), a.y(), a.z()}.dump(); }

const RecordedMethod* find_method(const ResultsRecord& r, const std::string& id) {
  for (const RecordedMethod& m : r.methods)
    if (m.id == id) return &m;
  return nullptr;
}

}  // namespace

ResultsRecord record_of(const InputSummary& input, const std::vector<MethodResult>& results) {
  ResultsRecord r;
  r.count = input.count;
  r.weighted = input.weighted;
  if (input.weighted) r.weights_column = input.weights_column;
  for (const MethodResult& m : results) {
    RecordedMethod rm{m.id, to_string(m.status), std::nullopt, std::nullopt};
    if (m.axis_only) {
      rm.axis = m.axis_only;
    } else if (m.status != Status::failed) {
      rm.rotation = m.rotation;
    }
    r.methods.push_back(std::move(rm));
  }
  return r;
}

std::vector<ResultDifference> differences(const ResultsRecord& expected, const ResultsRecord& got,
                                          double tolerance_deg) {
  if (!(tolerance_deg >= 0))
    throw std::invalid_argument("the tolerance must be a non-negative number of degrees");
  std::vector<ResultDifference> out;
  if (expected.count != got.count)
    out.push_back({"", "count", std::to_string(expected.count), std::to_string(got.count), ""});
  if (weighting(expected) != weighting(got))
    out.push_back({"", "weighting", weighting(expected), weighting(got), ""});
  for (const RecordedMethod& e : expected.methods) {
    const RecordedMethod* g = find_method(got, e.id);
    if (!g) {
      out.push_back({e.id, "result", "present", "missing", ""});
      continue;
    }
    if (e.status != g->status) out.push_back({e.id, "status", e.status, g->status, ""});
    if (e.axis && g->axis) {
      const double deg = to_degrees(line_angle(*e.axis, *g->axis));
      if (deg > tolerance_deg)
        out.push_back({e.id, "axis", axis_text(*e.axis), axis_text(*g->axis),
                       significant(deg, 3) + "°" + " apart, tolerance " +
                           significant(tolerance_deg, 3) + "°"});
      continue;
    }
    // A failed side has no rotation: its status difference says it all.
    if (!e.rotation || !g->rotation) continue;
    const double deg = geodesic_distance(*e.rotation, *g->rotation) * 180.0 / kPi;
    if (deg > tolerance_deg)
      out.push_back(
          {e.id, "rotation", quat_text(*e.rotation), quat_text(*g->rotation),
           significant(deg, 3) + "°" + " apart, tolerance " + significant(tolerance_deg, 3) + "°"});
  }
  for (const RecordedMethod& g : got.methods)
    if (!find_method(expected, g.id)) out.push_back({g.id, "result", "absent", "present", ""});
  if (expected.groups.size() != got.groups.size())
    out.push_back({"", "groups", std::to_string(expected.groups.size()),
                   std::to_string(got.groups.size()), ""});
  for (std::size_t i = 0; i < std::min(expected.groups.size(), got.groups.size()); ++i) {
    const GroupRecord& e = expected.groups[i];
    const std::string where = "group " + std::to_string(i + 1) + " (" + e.key + ")";
    if (e.key != got.groups[i].key) {
      out.push_back({where, "key", e.key, got.groups[i].key, ""});
      continue;
    }
    for (ResultDifference& d : differences(e.record, got.groups[i].record, tolerance_deg)) {
      d.method = where + (d.method.empty() ? "" : " " + d.method);
      out.push_back(std::move(d));
    }
  }
  return out;
}

std::string describe(const ResultDifference& d) {
  std::string s = (d.method.empty() ? std::string("input") : d.method) + " " + d.field +
                  ": expected " + d.expected + ", got " + d.got;
  if (!d.note.empty()) s += " (" + d.note + ")";
  return s;
}

}  // namespace rotavg
