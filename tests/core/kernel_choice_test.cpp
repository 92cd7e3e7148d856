// The AVX2 and baseline builds of the per-sample kernels give the same bits
// (issue 14: the same answer on every machine): each kernel, and every
// method's result, compared bit for bit over seeded sets from 1e-9 rad to
// beyond pi/2, weighted and not, for every tail length.
#include "methods/kernel_choice.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "methods/l1_stats.hpp"
#include "methods/log_stats.hpp"
#include "methods/moments.hpp"
#include "methods/rotvec_stats.hpp"
#include "methods/rotvec_sum.hpp"
#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

using detail::Kernels;

// Restores the build in use when a test ends.
struct KernelScope {
  Kernels saved = detail::active_kernels();
  ~KernelScope() { detail::set_active_kernels(saved); }
};

struct Case {
  RotationSet set;
  std::string what;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::mt19937_64 rng(14);
  for (double sigma : {1e-9, 1e-4, 0.05, 0.5, 1.6, 3.0}) {
    for (int n : {1, 5, 8, 13, 2048 + 3, 40000}) {
      Case c{test::clustered(rng, test::random_rotation(rng), n, sigma), ""};
      const bool weighted = (n % 2) == 1;
      std::uniform_real_distribution<double> u(0.0, 4.0);
      if (weighted)
        for (int i = 0; i < n; ++i) c.set.weights.push_back(u(rng));
      c.what = "sigma " + std::to_string(sigma) + ", n " + std::to_string(n) +
               (weighted ? ", weighted" : "");
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<std::uint64_t> bits(const std::vector<double>& values) {
  std::vector<std::uint64_t> out;
  for (double v : values) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    out.push_back(b);
  }
  return out;
}

std::vector<double> kernel_outputs(const RotationSet& set) {
  const detail::RotvecSum r = detail::weighted_rotvec_sum(
      set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, 0, set.size());
  const detail::QuatMoments m = detail::quaternion_moments(set);
  std::vector<double> out = {r.sum.x(), r.sum.y(), r.sum.z(), r.near_pi, m.ww, m.wx,
                             m.wy,      m.wz,      m.xx,      m.xy,      m.xz, m.yy,
                             m.yz,      m.zz,      m.sum_w,   m.sum_w2};
  // ri-rv's, ri-m's and ri-l1's sums at the first sample (some samples near it) and at a point
  // antipodal to it (the first on the cut locus).
  const Vec3 first = rotvec_from_quat(set.rotations[0]);
  const Vec3 antipode = rotvec_from_quat(set.rotations[0] * quat_from_rotvec(kPi * Vec3::UnitY()));
  for (const Vec3& phi : {first, antipode, Vec3(first + Vec3(0.01, -0.02, 0.03))}) {
    const detail::RvStats s =
        detail::rotvec_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, 0,
                             set.size(), quat_from_rotvec(phi), estimate_terms(phi));
    out.insert(out.end(), {s.eq18.x(), s.eq18.y(), s.eq18.z(), s.cut_sum.x(), s.cut_sum.y(),
                           s.cut_sum.z(), s.cost, s.max_angle, static_cast<double>(s.at_pi)});
    out.insert(out.end(), s.hessian.data(), s.hessian.data() + 9);
    const detail::LogStats l =
        detail::log_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, 0,
                          set.size(), quat_from_rotvec(phi));
    out.insert(out.end(), {l.log_sum.x(), l.log_sum.y(), l.log_sum.z(), l.cost, l.max_angle,
                           static_cast<double>(l.at_pi), static_cast<double>(l.at_pi_index)});
    out.insert(out.end(), l.hessian.data(), l.hessian.data() + 9);
    const detail::L1Stats m1 =
        detail::l1_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, 0,
                         set.size(), quat_from_rotvec(phi));
    out.insert(out.end(),
               {m1.unit_sum.x(), m1.unit_sum.y(), m1.unit_sum.z(), m1.inverse_sum, m1.cost,
                m1.coincident_weight, m1.max_angle, static_cast<double>(m1.at_pi)});
    out.insert(out.end(), m1.hessian.data(), m1.hessian.data() + 9);
  }
  return out;
}

std::vector<double> method_outputs(const RotationSet& set) {
  std::vector<std::string> ids;
  for (const MethodInfo& m : method_catalog()) ids.push_back(m.id);
  std::vector<double> out;
  for (const MethodResult& r : average_all(ids, set)) {
    out.push_back(static_cast<double>(r.status));
    for (int k = 0; k < 4; ++k) out.push_back(r.rotation.coeffs()[k]);
    out.push_back(r.residual.rms);
    out.push_back(static_cast<double>(r.iterations));
  }
  return out;
}

TEST(KernelChoice, BaselineCanAlwaysBeChosen) {
  KernelScope scope;
  EXPECT_TRUE(detail::set_active_kernels(Kernels::baseline));
  EXPECT_EQ(detail::active_kernels(), Kernels::baseline);
  EXPECT_EQ(detail::set_active_kernels(Kernels::avx2), detail::avx2_kernels_available());
}

TEST(KernelChoice, Avx2AndBaselineKernelsGiveTheSameBits) {
  if (!detail::avx2_kernels_available()) GTEST_SKIP() << "this processor has no AVX2 build to run";
  KernelScope scope;
  for (const Case& c : cases()) {
    detail::set_active_kernels(Kernels::baseline);
    const std::vector<double> baseline = kernel_outputs(c.set);
    detail::set_active_kernels(Kernels::avx2);
    const std::vector<double> avx2 = kernel_outputs(c.set);
    EXPECT_EQ(bits(avx2), bits(baseline)) << c.what;
  }
}

TEST(KernelChoice, EveryMethodGivesTheSameBitsWithEitherBuild) {
  if (!detail::avx2_kernels_available()) GTEST_SKIP() << "this processor has no AVX2 build to run";
  KernelScope scope;
  for (const Case& c : cases()) {
    if (c.set.size() > 5000) continue;  // the kernels are checked at that size above
    detail::set_active_kernels(Kernels::baseline);
    const std::vector<double> baseline = method_outputs(c.set);
    detail::set_active_kernels(Kernels::avx2);
    const std::vector<double> avx2 = method_outputs(c.set);
    EXPECT_EQ(bits(avx2), bits(baseline)) << c.what;
  }
}

}  // namespace
}  // namespace rotavg
