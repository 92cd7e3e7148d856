// The shared damped Newton driver of ri-m, ri-rv and ri-l1, and the starts
// average_all computes once for all of them: running methods together must
// give exactly what running each alone gives.
#include "methods/damped_newton.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg {
namespace {

const char* const kIterative[] = {"ri-m", "ri-rv", "ri-l1"};

struct NamedSet {
  std::string name;
  RotationSet set;
};

std::vector<NamedSet> sets() {
  std::vector<NamedSet> out;
  out.push_back({"case2 sigma 0.05", generate_case2(300, 0.05, case2_default_mean(), 7)});
  out.push_back({"case2 sigma 2.5", generate_case2(200, 2.5, case2_default_mean(), 8)});
  out.push_back({"case3", generate_case3()});
  out.push_back({"pendulum", generate_pendulum()});
  RotationSet weighted = generate_case2(150, 0.9, case2_default_mean(), 9);
  for (std::size_t i = 0; i < weighted.size(); ++i) weighted.weights.push_back((i % 5) * 0.5);
  out.push_back({"case2 weighted", weighted});
  return out;
}

void expect_same(const MethodResult& a, const MethodResult& b, const std::string& where) {
  EXPECT_EQ(a.id, b.id) << where;
  EXPECT_EQ(a.status, b.status) << where;
  EXPECT_EQ(a.message, b.message) << where;
  EXPECT_EQ(a.iterations, b.iterations) << where;
  EXPECT_LT((a.rotation.coeffs() - b.rotation.coeffs()).norm(), 1e-12) << where;
  EXPECT_NEAR(a.residual.rms, b.residual.rms, 1e-12) << where;
  EXPECT_NEAR(a.residual.max, b.residual.max, 1e-12) << where;
}

TEST(SharedStarts, AverageAllEqualsEachMethodAlone) {
  for (const NamedSet& s : sets()) {
    const std::vector<std::string> all = parse_method_list("all");
    const std::vector<MethodResult> together = average_all(all, s.set);
    ASSERT_EQ(together.size(), all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
      expect_same(together[i], average(all[i], s.set), s.name + " " + all[i]);
    }
  }
}

TEST(SharedStarts, ReportsEachResultAsItIsDone) {
  const RotationSet set = generate_case3();
  const std::vector<std::string> ids = {"ri-l1", "eu-svd", "rva"};
  std::vector<std::string> seen;
  const std::vector<MethodResult> results =
      average_all(ids, set, {}, [&](const MethodResult& r) { seen.push_back(r.id); });
  EXPECT_EQ(seen, ids);
  ASSERT_EQ(results.size(), ids.size());
}

TEST(SharedStarts, IterativeMethodsFirstFillTheStartsThemselves) {
  // Here no estimate is run as a method before the iterative ones need it.
  const std::vector<std::string> ids = {"ri-l1", "ri-rv", "ri-m", "qaa", "rva", "eu-svd"};
  for (const NamedSet& s : sets()) {
    const std::vector<MethodResult> together = average_all(ids, s.set);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      expect_same(together[i], average(ids[i], s.set), s.name + " " + ids[i]);
    }
  }
}

TEST(SharedStarts, IterationLimitsAgreeAndAreReported) {
  const RotationSet set = generate_case2(120, 1.2, case2_default_mean(), 10);
  for (int limit : {0, 1, 2, 3}) {
    SolverOptions o;
    o.max_iterations = limit;
    const std::vector<MethodResult> together = average_all({"ri-m", "ri-rv", "ri-l1"}, set, o);
    for (std::size_t i = 0; i < 3; ++i) {
      const MethodResult alone = average(kIterative[i], set, o);
      expect_same(together[i], alone,
                  std::string(kIterative[i]) + " limit " + std::to_string(limit));
      // Each start runs at most `limit` iterations: rva, eu-svd, qaa, 16 samples.
      EXPECT_LE(alone.iterations, limit * 19) << kIterative[i];
      if (limit == 0) {
        EXPECT_EQ(alone.status, Status::not_converged) << kIterative[i];
        EXPECT_NE(alone.message.find(" after 0 iterations: "), std::string::npos) << alone.message;
      }
    }
  }
}

TEST(SharedStarts, CancelStopsEveryIterativeMethod) {
  std::atomic<bool> stop{true};
  SolverOptions o;
  o.cancel = &stop;
  const RotationSet set = generate_case2(200, 2.5, case2_default_mean(), 11);
  const std::vector<MethodResult> together = average_all({"ri-m", "ri-rv", "ri-l1"}, set, o);
  for (std::size_t i = 0; i < 3; ++i) {
    for (const MethodResult& r : {together[i], average(kIterative[i], set, o)}) {
      EXPECT_EQ(r.status, Status::failed) << kIterative[i];  // as methods.hpp documents
      EXPECT_EQ(r.message, "cancelled") << kIterative[i];
      EXPECT_EQ(r.iterations, 0) << kIterative[i];
    }
  }
  // The non-iterative methods ignore the flag.
  EXPECT_EQ(average("eu-svd", set, o).status, Status::ok);
}

// The GUI's Cancel during ri-l1 on 10^6 samples: the flag is checked before
// every pass over the data (each iteration and each line-search trial), so the
// solve returns within about one pass (~10 ms here; sanitizer builds are
// several times slower, hence their wider bound). On a loaded machine a pass
// itself takes longer, so the bound is also at least one whole iteration (with
// its starts) as timed here.
TEST(SharedStarts, CancelDuringTheMedianOfAMillionSamplesReturnsQuickly) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr double kBoundMs = 1000;
#else
  constexpr double kBoundMs = 100;
#endif
  const RotationSet set = generate_case2(1000000, 2.0, case2_default_mean(), 12);  // not certified
  // One iteration of the median (with its starts) as this machine runs it now:
  // a loaded or sanitized build slows the passes, not the cancel check.
  SolverOptions one;
  one.max_iterations = 1;
  const auto t0 = std::chrono::steady_clock::now();
  average("ri-l1", set, one);
  const double pass_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // The whole solve, uncancelled, to cancel at a third of it.
  const auto t1 = std::chrono::steady_clock::now();
  average("ri-l1", set, SolverOptions{});
  const auto whole = std::chrono::steady_clock::now() - t1;
  std::atomic<bool> stop{false};
  SolverOptions o;
  o.cancel = &stop;
  std::chrono::steady_clock::time_point stopped;
  std::thread canceller([&] {
    std::this_thread::sleep_for(whole / 3);  // well inside the solve
    stopped = std::chrono::steady_clock::now();
    stop = true;
  });
  const MethodResult r = average("ri-l1", set, o);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  ASSERT_EQ(r.status, Status::failed) << "finished before the cancel: " << r.message;
  EXPECT_EQ(r.message, "cancelled");
  const double ms = std::chrono::duration<double, std::milli>(returned - stopped).count();
  EXPECT_LT(ms, std::max(kBoundMs, pass_ms)) << "one iteration takes " << pass_ms << " ms";
}

// A toy method for the driver alone: cost d(q, target)^2, whose exact
// Newton step is the log of the relative rotation.
struct ToyStats {
  Vec3 log = Vec3::Zero();
  double cost = 0;
  double max_angle = 0;
};

struct Toy : detail::QuatCoordinates {
  Quat target;
  detail::LineSearch line_search{60, 1e-6, true};
  bool ascend = false;       // propose the wrong direction, with the right one as fallback
  int fail_at = -1;          // report failure at this iteration
  bool no_fallback = false;  // with `ascend`: nothing to fall back on
  mutable detail::LoopEnd end = detail::LoopEnd::iteration_limit;

  ToyStats evaluate(const Quat& q) const {
    const detail::Relative r = detail::relative(q, target);
    ToyStats s;
    s.log = detail::relative_log(r);
    s.cost = r.angle * r.angle;
    s.max_angle = r.angle;
    return s;
  }
  detail::Proposal propose(const Quat&, const ToyStats& s, int it) const {
    using Kind = detail::Proposal::Kind;
    if (it == fail_at) return detail::Proposal::stop(Kind::failed, "toy failure");
    if (s.log.norm() <= 1e-14) return detail::Proposal::stop(Kind::stationary);
    detail::Proposal p = detail::Proposal::descend(ascend ? Vec3(-s.log) : s.log, s.log, 2.0);
    if (ascend && !no_fallback) {
      p.fallback = s.log;
      p.fallback_after = 4;
    }
    return p;
  }
  detail::Verdict verdict(const ToyStats& s, detail::LoopEnd e) const {
    end = e;
    return {s.max_angle < 1e-12, "toy did not converge", "angle", s.max_angle, "; toy note"};
  }
};

Toy toy() {
  Toy t;
  t.target = quat_from_rotvec(Vec3(0.3, -1.1, 0.7));
  return t;
}

TEST(DampedNewton, NewtonStepsReachTheMinimumQuickly) {
  const Toy t = toy();
  const detail::LocalSolution s = detail::damped_newton(t, Quat::Identity(), SolverOptions{});
  EXPECT_EQ(s.status, Status::ok) << s.message;
  EXPECT_LT(geodesic_distance(s.rotation, t.target), 1e-12);
  EXPECT_LE(s.iterations, 3);  // the exact step lands at once; then it only confirms
  EXPECT_NEAR(s.objective, 0.0, 1e-24);
  EXPECT_EQ(t.end, detail::LoopEnd::stationary);
}

TEST(DampedNewton, BadStepFallsBackAfterItsHalvings) {
  Toy t = toy();
  t.ascend = true;
  const detail::LocalSolution s = detail::damped_newton(t, Quat::Identity(), SolverOptions{});
  EXPECT_EQ(s.status, Status::ok) << s.message;
  EXPECT_LT(geodesic_distance(s.rotation, t.target), 1e-12);
}

TEST(DampedNewton, LineSearchThatFindsNoDecreaseStopsOrMovesAsConfigured) {
  Toy t = toy();
  t.ascend = true;
  t.no_fallback = true;
  t.line_search = {40, 1e-300, false};  // never accept: stop where we are
  const detail::LocalSolution stopped = detail::damped_newton(t, Quat::Identity(), SolverOptions{});
  EXPECT_EQ(stopped.status, Status::not_converged);
  EXPECT_EQ(t.end, detail::LoopEnd::stalled);
  EXPECT_EQ(stopped.iterations, 0);
  EXPECT_LT(geodesic_distance(stopped.rotation, Quat::Identity()), 1e-15);
  const double start_angle = geodesic_distance(Quat::Identity(), t.target);
  std::ostringstream want;
  want << "toy did not converge after 0 iterations: angle = " << start_angle << "; toy note";
  EXPECT_EQ(stopped.message, want.str());

  t.line_search = {40, 1e-300, true};  // move to the shortest trial: away from the target
  SolverOptions few;
  few.max_iterations = 3;
  const detail::LocalSolution moved = detail::damped_newton(t, Quat::Identity(), few);
  EXPECT_EQ(moved.status, Status::not_converged);
  EXPECT_EQ(t.end, detail::LoopEnd::iteration_limit);
  EXPECT_EQ(moved.iterations, 3);
  EXPECT_GT(geodesic_distance(moved.rotation, t.target), start_angle);
}

TEST(DampedNewton, FailureAndCancelReportTheIteration) {
  Toy t = toy();
  t.ascend = true;  // slow, so that iteration 2 comes before convergence
  t.no_fallback = true;
  t.line_search = {40, 1e-300, true};
  t.fail_at = 2;
  const detail::LocalSolution failed = detail::damped_newton(t, Quat::Identity(), SolverOptions{});
  EXPECT_EQ(failed.status, Status::failed);
  EXPECT_EQ(failed.message, "toy failure");
  EXPECT_EQ(failed.iterations, 2);

  std::atomic<bool> stop{true};
  SolverOptions o;
  o.cancel = &stop;
  const detail::LocalSolution cancelled = detail::damped_newton(toy(), Quat::Identity(), o);
  EXPECT_EQ(cancelled.status, Status::failed);
  EXPECT_EQ(cancelled.message, "cancelled");
  EXPECT_EQ(cancelled.iterations, 0);
}

}  // namespace
}  // namespace rotavg
