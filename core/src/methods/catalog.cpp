// The fixed list of method ids, their names, equations and one-line advice.
#include <sstream>
#include <stdexcept>

#include "methods/method_impl.hpp"

namespace rotavg {

const char* to_string(Status s) {
  switch (s) {
    case Status::ok:
      return "ok";
    case Status::failed:
      return "failed";
    case Status::not_converged:
      return "not-converged";
  }
  return "unknown";
}

namespace detail {
namespace {

RawResult run_eu_svd(const RotationSet&, const SolverOptions&, SharedWork& w) {
  return eu_svd(w.moments());
}
RawResult run_eu_pd(const RotationSet&, const SolverOptions&, SharedWork& w) {
  return eu_pd(w.moments());
}
RawResult run_qaa(const RotationSet& set, const SolverOptions&, SharedWork&) { return qaa(set); }
RawResult run_rva(const RotationSet& set, const SolverOptions&, SharedWork&) { return rva(set); }

}  // namespace

// The one list of methods: id, description and the function that runs it.
const std::vector<MethodEntry>& method_table() {
  static const std::vector<MethodEntry> table = {
      {{"eu-svd", "Euclidean mean by SVD", "Eq. 4",
        "Projection of the arithmetic mean of the rotation matrices on SO(3) (Eq. 2). Closed "
        "form, fast, bi-invariant; the paper's preferred Euclidean method."},
       &run_eu_svd},
      {{"eu-pd", "Euclidean mean by polar decomposition", "Eq. 3",
        "The same projection by polar decomposition; fails when the mean has det <= 0."},
       &run_eu_pd},
      {{"ri-m", "Riemannian mean from the matrix logarithm", "Eq. 10-11",
        "Root of sum log(Ri^T R) = 0 with the principal log; fails where a relative rotation "
        "reaches pi."},
       &ri_m},
      {{"ri-rv", "Riemannian mean from rotation-vector equations", "Eq. 14-18",
        "Minimiser of the sum of squared rotation angles (Eq. 14), solved from the paper's "
        "gradient (Eq. 16-18); the paper's recommended Riemannian method."},
       &ri_rv},
      {{"qaa", "Normalised quaternion mean", "Eq. 7",
        "Hemisphere-aligned arithmetic mean of quaternions, normalised. Bi-invariant up to the "
        "hemisphere choice; very close to the Riemannian mean for clustered data."},
       &run_qaa},
      {{"rva", "Rotation-vector mean", "Eq. 19",
        "Arithmetic mean of rotation vectors. Not bi-invariant; first-order approximation of "
        "the Riemannian mean (Section 3)."},
       &run_rva},
      {{"ri-l1", "Geodesic L1 median", "Hartley et al. 2011",
        "Minimiser of the sum of rotation angles (not squared) by Weiszfeld iteration; robust "
        "to outliers."},
       &ri_l1},
      {{"ri-trim", "Robust geodesic mean, trimmed at an estimated scale", "Lee & Civera 2023",
        "Geodesic mean of the inliers: the sample with the tightest 10% core starts, residuals "
        "beyond 4.03 sigma (sigma estimated) are rejected. Trust it with up to 90% outliers "
        "spread away from a Gaussian core; use ri-rv when there are none."},
       &ri_trim},
      {{"hinge-axis", "Fixed-axis fit (hinge)", "beyond the paper",
        "The axis every sample moves least: the unit a minimising sum w_i |(R_i - I) a|^2, the "
        "least eigenvector of sum w_i (2I - R_i - R_i^T). An axis, no angle: the pendulum's "
        "hinge (test case 4). Not part of all; ask for it by name.",
        true},
       &hinge_axis},
  };
  return table;
}

const MethodEntry* find_entry(std::string_view id) {
  for (const MethodEntry& m : method_table()) {
    if (m.info.id == id) return &m;
  }
  return nullptr;
}

}  // namespace detail

const std::vector<MethodInfo>& method_catalog() {
  static const std::vector<MethodInfo> catalog = [] {
    std::vector<MethodInfo> infos;
    for (const detail::MethodEntry& m : detail::method_table()) infos.push_back(m.info);
    return infos;
  }();
  return catalog;
}

const MethodInfo* find_method(std::string_view id) {
  const detail::MethodEntry* m = detail::find_entry(id);
  return m ? &method_catalog()[static_cast<std::size_t>(m - detail::method_table().data())]
           : nullptr;
}

std::vector<std::string> parse_method_list(std::string_view list) {
  std::vector<std::string> ids;
  if (list == "all") {
    for (const MethodInfo& m : method_catalog())
      if (!m.axis_only) ids.push_back(m.id);
    return ids;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string_view::npos) end = list.size();
    const std::string id(list.substr(start, end - start));
    if (id == "all") {
      for (const MethodInfo& m : method_catalog()) {
        if (m.axis_only) continue;
        bool seen = false;
        for (const std::string& s : ids) seen = seen || s == m.id;
        if (!seen) ids.push_back(m.id);
      }
    } else if (!id.empty()) {
      if (!find_method(id)) {
        std::ostringstream msg;
        msg << "unknown method '" << id << "'; known: all";
        for (const MethodInfo& m : method_catalog()) msg << ", " << m.id;
        throw std::invalid_argument(msg.str());
      }
      bool seen = false;
      for (const std::string& s : ids) seen = seen || s == id;
      if (!seen) ids.push_back(id);
    }
    start = end + 1;
  }
  return ids;
}

}  // namespace rotavg
