// The fixed list of method ids, their names, equations and one-line advice.
#include <sstream>
#include <stdexcept>

#include "rotavg/core/methods.hpp"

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

const std::vector<MethodInfo>& method_catalog() {
  static const std::vector<MethodInfo> catalog = {
      {"eu-svd", "Euclidean mean by SVD", "Eq. 4",
       "Projection of the arithmetic mean of the rotation matrices on SO(3) (Eq. 2). Closed "
       "form, fast, bi-invariant; the paper's preferred Euclidean method."},
      {"eu-pd", "Euclidean mean by polar decomposition", "Eq. 3",
       "The same projection by polar decomposition; fails when the mean has det <= 0."},
      {"ri-m", "Riemannian mean from the matrix logarithm", "Eq. 10-11",
       "Root of sum log(Ri^T R) = 0 with the principal log; fails where a relative rotation "
       "reaches pi."},
      {"ri-rv", "Riemannian mean from rotation-vector equations", "Eq. 14-18",
       "Minimiser of the sum of squared rotation angles (Eq. 14), solved from the paper's "
       "gradient (Eq. 16-18); the paper's recommended Riemannian method."},
      {"qaa", "Normalised quaternion mean", "Eq. 7",
       "Hemisphere-aligned arithmetic mean of quaternions, normalised. Not bi-invariant; very "
       "close to the Riemannian mean for clustered data."},
      {"rva", "Rotation-vector mean", "Eq. 19",
       "Arithmetic mean of rotation vectors. Not bi-invariant; first-order approximation of the "
       "Riemannian mean (Section 3)."},
      {"ri-l1", "Geodesic L1 median", "Hartley et al. 2011",
       "Minimiser of the sum of rotation angles (not squared) by Weiszfeld iteration; robust to "
       "outliers."},
  };
  return catalog;
}

const MethodInfo* find_method(std::string_view id) {
  for (const MethodInfo& m : method_catalog()) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

std::vector<std::string> parse_method_list(std::string_view list) {
  std::vector<std::string> ids;
  if (list == "all") {
    for (const MethodInfo& m : method_catalog()) ids.push_back(m.id);
    return ids;
  }
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string_view::npos) end = list.size();
    const std::string id(list.substr(start, end - start));
    if (id == "all") {
      for (const MethodInfo& m : method_catalog()) {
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
