// The global check of the iterative Riemannian methods (ri-m, ri-rv, ri-l1):
// a solution is certified by Afsari's bound, else more starts are tried. On
// large sets the extra starts run on a strided subsample first, and only the
// distinct basins with a competitive cost are refined on every sample: the
// check then costs about one more full solve, not 18 (issue 11).
#include <omp.h>

#include <limits>
#include <sstream>

#include "methods/riemannian_common.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

// Sets larger than kScreenAbove screen their extra starts on kScreenSamples
// strided samples (at 10^6 a start then costs 1/500 of a full solve).
constexpr std::size_t kScreenSamples = 2048;
constexpr std::size_t kScreenAbove = 8 * kScreenSamples;
// Minima of the subsample closer than this (rad, 0.57 deg) are one basin:
// distinct local minima of these costs lie tens of degrees apart.
constexpr double kSameBasin = 0.01;
// A basin is refined on every sample when its subsample cost is within this
// fraction of the lowest: the subsample's cost differences err by far less.
constexpr double kScreenMargin = 0.1;

constexpr const char* kCertifiedMessage = "global minimum (all samples within 90 deg of it)";

// Afsari (2011): within a ball of radius pi/2 (rotation angle) the minimum is unique.

bool certified(const LocalSolution& s) { return s.status == Status::ok && s.max_angle < 0.5 * kPi; }

RawResult certified_result(const LocalSolution& s) {
  RawResult out;
  out.status = s.status;
  out.rotation = s.rotation;
  out.iterations = s.iterations;
  out.message = kCertifiedMessage;
  return out;
}

RotationSet strided_subsample(const RotationSet& set, std::size_t k) {
  RotationSet sub;
  const std::size_t n = set.size();
  sub.rotations.reserve(k);
  if (set.weighted()) sub.weights.reserve(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j * n / k;
    sub.rotations.push_back(set.rotations[i]);
    if (set.weighted()) sub.weights.push_back(set.weights[i]);
  }
  return sub;
}

// What the starts have found so far.
struct Search {
  LocalSolution best;
  std::vector<LocalSolution> reached;  // converged solutions on every sample
  int iterations = 0;                  // of every solve, subsample ones included
  int tried = 1;                       // solves on every sample
  std::string screening;               // how the starts were screened; empty: they were not
  bool cancelled = false;
};

// Offers `s`, a solution on every sample, to the search.
void offer(Search& search, LocalSolution s) {
  ++search.tried;
  search.iterations += s.iterations;
  if (s.status != Status::ok) return;
  if (search.best.status != Status::ok || s.objective < search.best.objective * (1 - 1e-12)) {
    search.best = s;
  }
  search.reached.push_back(std::move(s));
}

void try_every_start(const RotationSet& set, const SolverOptions& options, const LocalSolver& local,
                     const std::vector<Quat>& starts, Search& search) {
  for (const Quat& q : starts) {
    if ((search.cancelled = cancelled(options))) return;
    offer(search, local(set, q));
  }
}

// `sub`: a subsample of `set` with some positive weight.
void screen_starts(const RotationSet& set, const RotationSet& sub, const SolverOptions& options,
                   const LocalSolver& local, const std::vector<Quat>& starts, Search& search) {
  std::vector<LocalSolution> basins;  // distinct minima of the subsample
  const auto add_basin = [&](LocalSolution s) {
    search.iterations += s.iterations;
    if (s.status != Status::ok) return false;
    for (const LocalSolution& b : basins) {
      if (geodesic_distance(b.rotation, s.rotation) < kSameBasin) return false;
    }
    basins.push_back(std::move(s));
    return true;
  };
  // The first start's own basin, already solved on every sample.
  const bool primary_basin =
      search.best.status == Status::ok && add_basin(local(sub, search.best.rotation));
  // The starts are independent and each too small to thread its own passes:
  // solved side by side, then taken in order (the same basins on any thread count).
  std::vector<LocalSolution> solved(starts.size());
  const long long count = static_cast<long long>(starts.size());
#pragma omp parallel for schedule(dynamic, 1) if (omp_get_max_threads() > 1)
  for (long long k = 0; k < count; ++k) {
    if (cancelled(options)) continue;
    solved[static_cast<std::size_t>(k)] = local(sub, starts[static_cast<std::size_t>(k)]);
  }
  if ((search.cancelled = cancelled(options))) return;
  for (LocalSolution& s : solved) add_basin(std::move(s));
  double lowest = std::numeric_limits<double>::infinity();
  for (const LocalSolution& b : basins) lowest = std::min(lowest, b.objective);
  int refined = 0;
  for (std::size_t b = primary_basin ? 1 : 0; b < basins.size(); ++b) {
    if (basins[b].objective > lowest * (1 + kScreenMargin)) continue;
    if ((search.cancelled = cancelled(options))) return;
    ++refined;
    offer(search, local(set, basins[b].rotation));
  }
  std::ostringstream text;
  text << "; the other " << starts.size() << " starts were screened on " << sub.size() << " of the "
       << set.size() << " samples: " << basins.size() << " distinct minima, " << refined
       << " of them refined on all samples";
  search.screening = text.str();
}

}  // namespace

RawResult minimize_globally(const RotationSet& set, const SolverOptions& options,
                            SharedWork& starts, const LocalSolver& local,
                            bool primary_failure_is_final) {
  if (options.start) {  // a start near the answer: enough when it is certified
    const LocalSolution s = local(set, *options.start);
    if (certified(s)) return certified_result(s);
  }
  Search search;
  Quat start = starts.rva().rotation;
  const RotationSet sub =
      set.size() > kScreenAbove ? strided_subsample(set, kScreenSamples) : RotationSet{};
  const bool screen = total_weight(sub) > 0;  // large, and the subsample weighs something
  if (screen) {
    // The paper's start, carried to the subsample's minimum first: from a poor
    // rva (outliers) the full solve then takes a few passes, not dozens.
    const LocalSolution warm = local(sub, start);
    search.iterations += warm.iterations;
    if (warm.status == Status::ok) start = warm.rotation;
  }
  search.best = local(set, start);
  search.iterations += search.best.iterations;
  const bool first_is_final =
      certified(search.best) || (primary_failure_is_final && search.best.status == Status::failed);
  if (!first_is_final) {
    if (search.best.status == Status::ok) search.reached.push_back(search.best);
    if (screen) {
      // Starts to screen need not be exact: the subsample's estimates cost no pass.
      SharedWork sub_work(sub);
      screen_starts(set, sub, options, local, candidate_starts(sub, 16, sub_work), search);
    } else {
      try_every_start(set, options, local, candidate_starts(set, 16, starts), search);
    }
    if (search.cancelled) search.best = failed_solution("cancelled", 0);
  }
  const LocalSolution& best = search.best;
  RawResult out;
  out.status = best.status;
  out.rotation = best.rotation;
  out.iterations = search.iterations;
  out.message = best.message;
  if (certified(best)) {
    out.message = kCertifiedMessage;
  } else if (best.status == Status::ok) {
    out.message.clear();
    int same = 0;
    for (const LocalSolution& s : search.reached) {
      same += geodesic_distance(s.rotation, best.rotation) < 1e-8;
    }
    std::ostringstream caveat;
    caveat << "global minimum not certified (a sample is " << best.max_angle * kDegPerRad
           << " deg away, >= 90): lowest of " << search.reached.size()
           << " converged starts out of " << search.tried << ", " << same << " of them reach it"
           << search.screening;
    out.warnings.push_back(caveat.str());
  }
  // `iterations` counts every start's iterations: say so where a message
  // quotes the count of one of them. A cancel is only that.
  if (!search.cancelled && search.tried > 1 && search.iterations != best.iterations &&
      best.status != Status::ok) {
    out.message += " (" + std::to_string(search.iterations) + " iterations in all over " +
                   std::to_string(search.tried) + " starts)";
  }
  return out;
}

RawResult minimize_from(const RotationSet& set, const Quat& start, const SolverOptions& options,
                        const LocalSolver& local) {
  SolverOptions from = options;
  from.start = start;
  SharedWork work(set);  // its estimates are computed only when asked for
  return minimize_globally(set, from, work, local, false);
}

std::vector<Quat> candidate_starts(const RotationSet& set, std::size_t extra_samples,
                                   SharedWork& estimates) {
  std::vector<Quat> starts;
  for (const RawResult* r : {&estimates.eu_svd(), &estimates.qaa()}) {
    if (r->status == Status::ok) starts.push_back(r->rotation);
  }
  const std::size_t n = set.size();
  const std::size_t k = std::min(n, extra_samples);
  for (std::size_t j = 0; j < k; ++j) starts.push_back(set.rotations[j * n / k]);
  return starts;
}

}  // namespace rotavg::detail
