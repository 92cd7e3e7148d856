// The snapshot scenes: the paper's Figs. 1 and 4, test case 2 by residual, with
// its outliers left out (dimmed, crossed), confidence regions of case 2 and of
// the pendulum, a single rotation, no methods, and the six axis views of one set.
#include "snapshot_cases.hpp"

#include <cmath>
#include <stdexcept>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::render::testing {

namespace {

std::vector<std::string> all_ids() {
  return parse_method_list("all");  // the averages: hinge-axis is asked for by name
}

void show(Scene& scene, const RotationSet& set, SceneOptions options) {
  const std::vector<std::string> ids = all_ids();
  scene.set_data(set, average_all(ids, set));
  scene.set_options(options);
}

SceneOptions with(std::vector<std::string> methods, std::string title, double point_size = 4) {
  SceneOptions o;
  o.methods = std::move(methods);
  o.title = std::move(title);
  o.point_size = point_size;
  return o;
}

RotationSet case2() { return generate_case2(100, 0.2, case2_default_mean(), 7); }

// Test case 2 with eight far samples planted, the outlier flags' samples left
// out: averaged without them, drawn dimmed and crossed.
void case2_excluded(Scene& scene) {
  RotationSet set = case2();
  for (int k = 0; k < 8; ++k)
    set.rotations.push_back(quat_from_rotvec(
        2.2 * Vec3(std::cos(0.8 * k), std::sin(0.8 * k), k % 2 ? -0.5 : 0.3).normalized()));
  const OutlierFlags flags = flag_outliers(set, 0.01);
  SampleSelection sel;
  sel.excluded.assign(flags.flagged.begin(), flags.flagged.end());
  const SelectionResult kept = select_samples(set, sel);
  const std::vector<std::string> ids = {"eu-svd", "ri-rv", "ri-l1", "rva"};
  scene.set_data(set, average_all(ids, kept.subset));
  std::vector<bool> included(set.size(), false);
  for (std::size_t i : kept.index) included[i] = true;
  scene.set_included(included);
  scene.set_outliers(flags);
  scene.set_options(with(ids, "Test case 2 with planted outliers, flagged ones left out", 6));
}

}  // namespace

const std::vector<SnapshotCase>& snapshot_cases() {
  static const std::vector<SnapshotCase> cases = [] {
    std::vector<SnapshotCase> c;
    c.push_back({"case3-all-methods", [](Scene& s) {
                   show(s, generate_case3(), with(all_ids(), "Test case 3, all methods", 10));
                 }});
    c.push_back({"pendulum-all-methods", [](Scene& s) {
                   auto o = with(all_ids(), "Pendulum (test case 4), all methods", 3);
                   o.show_ball = false;  // frame the cloud, as the paper's Fig. 4
                   o.color_by = ColorBy::index;
                   show(s, generate_pendulum(), o);
                 }});
    c.push_back({"case2-residual", [](Scene& s) {
                   auto o = with(all_ids(), "Test case 2, residual to ri-rv", 6);
                   o.color_by = ColorBy::residual;
                   o.residual_method = "ri-rv";
                   o.show_ball = false;  // as `rotavg render` draws a cloud this small
                   show(s, case2(), o);
                 }});
    c.push_back({"single-rotation", [](Scene& s) {
                   RotationSet one;
                   one.rotations.push_back(quat_from_rotvec(Vec3(0.9, -0.6, 1.2)));
                   auto o = with(all_ids(), "One rotation", 10);
                   o.show_results_text = true;
                   show(s, one, o);
                 }});
    c.push_back({"case2-confidence", [](Scene& s) {
                   const RotationSet set = case2();
                   const std::vector<std::string> ids = {"eu-svd", "ri-rv", "ri-l1", "rva"};
                   std::vector<MethodResult> results = average_all(ids, set);
                   add_confidence(results, set, ConfidenceOptions{});
                   s.set_data(set, results);
                   s.set_options(with(ids, "Test case 2, 95% confidence regions", 6));
                   // Close to the averages: the regions span a few degrees.
                   s.set_camera(Vec3(0.75, 0.55, 0.75), Vec3(0.37, 0.37, 0.37), Vec3(0, 0, 1));
                 }});
    c.push_back({"case2-excluded", case2_excluded});
    c.push_back({"pendulum-confidence", [](Scene& s) {
                   const RotationSet set = generate_pendulum();
                   const std::vector<std::string> ids = {"eu-svd", "ri-rv", "ri-l1", "rva"};
                   std::vector<MethodResult> results = average_all(ids, set);
                   add_confidence(results, set, ConfidenceOptions{});
                   s.set_data(set, results);
                   s.set_outliers(flag_outliers(set, 0.01));
                   auto o = with(ids, "Pendulum (test case 4), 95% confidence regions", 3);
                   o.show_ball = false;
                   s.set_options(o);
                   // From the side of the axis, close: the regions are needles
                   // along it, 1 deg long (the angle) and 0.02 deg across.
                   const Vec3 at = rotvec_from_quat(results[1].rotation);
                   s.set_camera(at + Vec3(0.04, 0, 0), at, Vec3(0, 0, 1));
                 }});
    c.push_back({"no-methods", [](Scene& s) {
                   show(s, case2(), with({}, "Test case 2, no methods selected", 6));
                 }});
    for (const char* view : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
      std::string name = std::string("view") + (view[0] == '+' ? "-plus-" : "-minus-") + view[1];
      c.push_back({name, [view](Scene& s) {
                     show(s, case2(), with(all_ids(), std::string("Test case 2, view ") + view, 6));
                     s.apply_view(view);
                   }});
    }
    return c;
  }();
  return cases;
}

const SnapshotCase& snapshot_case(const std::string& name) {
  for (const auto& c : snapshot_cases())
    if (c.name == name) return c;
  throw std::invalid_argument("no snapshot case " + name);
}

}  // namespace rotavg::render::testing
