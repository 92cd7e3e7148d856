// The one outcome of work stopped on request (a reader's cancel flag, the
// window's Cancel button, a superseding job): not an error.
#pragma once

#include <stdexcept>

namespace rotavg {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace rotavg
