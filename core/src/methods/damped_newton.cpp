#include "methods/damped_newton.hpp"

#include <sstream>

namespace rotavg::detail {

void apply_verdict(const Verdict& v, LocalSolution& out) {
  if (v.converged) {
    out.status = Status::ok;
    return;
  }
  std::ostringstream msg;
  msg << v.what << " after " << out.iterations << " iterations: " << v.measure << " = " << v.value
      << v.note;
  out.status = Status::not_converged;
  out.message = msg.str();
}

}  // namespace rotavg::detail
