#include "legend_rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "confidence_part.hpp"
#include "number_text.hpp"
#include "outlier_crosses.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::render::detail {

MethodRows method_rows(const std::vector<std::string>& methods,
                       const std::vector<MethodResult>& results,
                       const std::vector<bool>& included) {
  MethodRows rows;
  int layer = 0;
  const bool hinge_drawn = std::find(methods.begin(), methods.end(), "hinge-axis") != methods.end();
  for (const auto& id : methods) {
    const auto* m = find_result(results, id);
    if (!m) continue;
    ++layer;
    const auto* info = find_method(id);
    const std::string eq = info ? " (" + info->equation + ")" : "";
    if (m->status == Status::failed) {
      rows.legend.push_back({id + eq + ": failed", method_color(id)});
      rows.results += id + ": failed";
      if (!m->message.empty()) rows.results += " (" + m->message + ")";
      rows.results += "\n";
      continue;
    }
    if (m->axis_only) {  // a line through the origin, its own legend entry, no angle
      rows.drawn.push_back({id, m->rotation, layer, 0, 1, m->axis_only});
      const Vec3& a = *m->axis_only;
      rows.legend.push_back({id + eq + ": axis only", method_color(id)});
      rows.results += id + ": axis [" + fixed(a.x(), 4) + ", " + fixed(a.y(), 4) + ", " +
                      fixed(a.z(), 4) + "] (no angle)\n";
      continue;
    }
    rows.drawn.push_back({id, m->rotation, layer, 0, 1, std::nullopt, m->axis_undefined});
    const AxisAngle aa = axis_angle_from_quat(m->rotation);
    // With the hinge axis drawn, each average's legend says how far its axis is from it.
    const std::optional<double> to_hinge =
        hinge_drawn ? angle_to_hinge_axis(results, *m) : std::nullopt;
    rows.legend.push_back(
        {id + eq + (m->status == Status::ok ? "" : ": not converged") +
             (to_hinge ? ", " + fixed(to_degrees(*to_hinge), 3) + "° to hinge" : std::string()),
         method_color(id)});
    rows.results +=
        id + ": " + fixed(aa.angle, 4) + " rad (" + fixed(aa.angle * 180 / kPi, 2) + " deg) " +
        (m->axis_undefined ? std::string("axis undefined (the identity within 95%)")
                           : "about [" + fixed(aa.axis.x(), 4) + ", " + fixed(aa.axis.y(), 4) +
                                 ", " + fixed(aa.axis.z(), 4) + "]") +
        "\n";
  }
  if (!rows.results.empty()) rows.results.pop_back();
  share_coinciding(rows);
  if (const std::string note = confidence_note(rows, results); !note.empty())
    rows.legend.push_back({note, {}, false});
  if (!included.empty()) {
    const std::size_t k = std::size_t(std::count(included.begin(), included.end(), true));
    rows.legend.push_back({std::to_string(k) + " of " + std::to_string(included.size()) +
                               " samples averaged; grey: the " +
                               std::to_string(included.size() - k) + " left out",
                           excluded_color()});
  }
  return rows;
}

void share_coinciding(MethodRows& rows) {
  auto& drawn = rows.drawn;
  const std::size_t n = drawn.size();
  std::vector<Vec3> axis;
  for (const auto& a : drawn)
    axis.push_back(a.axis_only ? *a.axis_only : axis_angle_from_quat(a.rotation).axis);
  // The members of group g: their ids, or "all N" (and "" for one alone).
  auto names = [&](const std::vector<int>& group, int g) {
    std::string out;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (group[i] == g) out += (count++ ? ", " : "") + drawn[i].id;
    if (count < 2) return std::string();
    return count == n && n > 2 ? "all " + std::to_string(n) : out;
  };
  // Lines through the origin: +axis and -axis are one line.
  const std::vector<int> lines = groups_within(n, kSameAxisDeg, [&](auto i, auto j) {
    return to_degrees(std::acos(std::min(1.0, std::abs(axis[i].dot(axis[j])))));
  });
  std::vector<std::string> notes;
  for (int g = 0; g < int(n); ++g) {
    int share = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (lines[i] == g) ++share;
    if (share < 2) continue;
    int slot = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (lines[i] == g) drawn[i].slot = slot++, drawn[i].share = share;
    notes.push_back("Axes within " + fixed(kSameAxisDeg, 1) +
                    "°, dashed in turn: " + names(lines, g));
  }
  const std::vector<int> same = groups_within(n, kSameAverageDeg, [&](auto i, auto j) {
    // An axis-only result has no rotation: it shares no marker.
    if (drawn[i].axis_only || drawn[j].axis_only) return 360.0;
    return to_degrees(geodesic_distance(drawn[i].rotation, drawn[j].rotation));
  });
  std::string groups;
  for (int g = 0; g < int(n); ++g) {
    const std::string members = names(same, g);
    if (!members.empty()) groups += (groups.empty() ? "" : "; ") + members;
  }
  if (!groups.empty())
    notes.push_back("Same average within " + fixed(kSameAverageDeg, 2) + "°: " + groups);
  for (const auto& note : notes) rows.legend.push_back({note, {}, false});
}

std::string confidence_note(const MethodRows& rows, const std::vector<MethodResult>& results) {
  const Confidence* any = nullptr;
  std::string without, wide, largest_id;
  double largest = 0;
  for (const Average& a : rows.drawn) {
    const MethodResult* m = find_result(results, a.id);
    if (m && m->confidence) {
      any = &*m->confidence;
      if (any->semi_axes(0) >= largest) largest = any->semi_axes(0), largest_id = a.id;
      if (to_degrees(any->axis_cone) > kWidestConeDeg) wide += (wide.empty() ? "" : ", ") + a.id;
    } else {
      without += (without.empty() ? "" : ", ") + a.id;
    }
  }
  if (!any) return {};
  std::string note = "Shaded: " + fixed(100 * any->level, 0) + "% " + to_string(any->kind) +
                     " confidence regions of the averages (largest semi-axis " +
                     significant(to_degrees(largest), 2) + "°, " + largest_id +
                     "); thin lines: the cones of their axes";
  if (!without.empty()) note += "; none for " + without;
  if (!wide.empty()) note += "; axis cone > " + fixed(kWidestConeDeg, 0) + "° not drawn: " + wide;
  return note;
}

LegendEntry thinning_note(std::size_t every, std::size_t of, std::size_t drawn) {
  return {"Every " + ordinal(every) + " of the " + std::to_string(of) + " samples drawn (" +
              std::to_string(drawn) + "); the averages are of all",
          {},
          false};
}

std::vector<LegendEntry> outlier_rows(std::size_t count, std::size_t crossed,
                                      const std::string& test) {
  // Short beside the swatch (the legend fits its widest entry); the test in a note.
  return {{std::to_string(count) + (count == 1 ? " outlier" : " outliers") +
               (crossed < count ? ", " + std::to_string(crossed) + " crossed" : ", crossed"),
           outlier_color()},
          {"Outliers: " + test, {}, false}};
}

std::string outlier_test(const OutlierFlags& flags) {
  char test[160];
  std::snprintf(test, sizeof test, "Mahalanobis distance at %s > %.3g, set level %g",
                flags.method.c_str(), flags.threshold, flags.level);
  return test;
}

}  // namespace rotavg::render::detail
