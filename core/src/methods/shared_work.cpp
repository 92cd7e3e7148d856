// SharedWork: what several methods need of one set, computed once.
#include "methods/method_impl.hpp"
#include "methods/spread.hpp"

namespace rotavg::detail {

const RawResult& SharedWork::get(std::optional<RawResult>& slot, RawResult (*method)(SharedWork&)) {
  if (!slot) slot = method(*this);
  return *slot;
}

const QuatMoments& SharedWork::moments() {
  if (!moments_) moments_ = quaternion_moments(set_);
  return *moments_;
}

const std::vector<std::string>& SharedWork::spread_warnings() {
  if (!spread_warnings_) {
    Spread s = quaternion_spread(moments());
    s.weighted_count = 0;
    if (set_.weighted())
      for (double w : set_.weights) s.weighted_count += w > 0 ? 1 : 0;
    spread_warnings_ = detail::spread_warnings(s);
  }
  return *spread_warnings_;
}

void SharedWork::offer(std::string_view id, const RawResult& result) {
  std::optional<RawResult>* slot = id == "rva"      ? &rva_
                                   : id == "eu-svd" ? &eu_svd_
                                   : id == "qaa"    ? &qaa_
                                                    : nullptr;
  if (slot && !*slot) *slot = result;
}

}  // namespace rotavg::detail
