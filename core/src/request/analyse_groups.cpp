#include "rotavg/core/request/analyse_groups.hpp"

#include <omp.h>

#include <atomic>
#include <exception>
#include <stdexcept>

#include "rotavg/core/cancelled.hpp"

namespace rotavg::request {

GroupRows group_rows(const io::RowGroups& groups) {
  GroupRows r;
  r.offsets.assign(groups.size() + 1, 0);
  for (std::uint32_t g : groups.of_sample) ++r.offsets[g + 1];
  for (std::size_t g = 0; g < groups.size(); ++g) r.offsets[g + 1] += r.offsets[g];
  r.order.resize(groups.of_sample.size());
  std::vector<std::size_t> next(r.offsets.begin(), r.offsets.end() - 1);
  for (std::size_t i = 0; i < groups.of_sample.size(); ++i)
    r.order[next[groups.of_sample[i]]++] = static_cast<std::uint32_t>(i);
  return r;
}

RotationSet subset_of(const RotationSet& set, const std::uint32_t* rows, std::size_t n) {
  RotationSet s;
  s.rotations.reserve(n);
  for (std::size_t i = 0; i < n; ++i) s.rotations.push_back(set.rotations[rows[i]]);
  if (set.weighted())
    for (std::size_t i = 0; i < n; ++i) s.weights.push_back(set.weights[rows[i]]);
  if (!set.labels.empty())
    for (std::size_t i = 0; i < n; ++i) s.labels.push_back(set.labels[rows[i]]);
  if (!set.times.empty())
    for (std::size_t i = 0; i < n; ++i) s.times.push_back(set.times[rows[i]]);
  return s;
}

std::vector<MethodResult> failed_results(const std::vector<std::string>& ids,
                                         const std::string& reason) {
  std::vector<MethodResult> out(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    out[k].id = ids[k];
    out[k].status = Status::failed;
    out[k].message = reason;
  }
  return out;
}

namespace {

// One group: its own set (a copy of its rows only, freed when done), then analyse_set.
GroupResult analyse_group(const AnalysisRequest& request, const std::vector<std::string>& ids,
                          const io::ReadResult& input, const GroupRows& rows, std::size_t g,
                          const AnalysisControl& control) {
  GroupResult r;
  const io::RowGroups& groups = *input.groups;
  r.key = groups.keys[g];
  r.count = rows.offsets[g + 1] - rows.offsets[g];
  r.missing = groups.missing[g];
  r.invalid = groups.invalid[g];
  if (r.count == 0) {
    r.failure = "no samples";
  } else {
    const RotationSet set = subset_of(input.set, rows.order.data() + rows.offsets[g], r.count);
    try {
      static_cast<SetAnalysis&>(r) = analyse_set(request, set, control);
      return r;
    } catch (const std::invalid_argument& e) {  // the selection does not fit this group
      r.failure = e.what();
    }
  }
  r.results = failed_results(ids, r.failure);
  return r;
}

}  // namespace

GroupedAnalysis analyse_groups(const AnalysisRequest& request, const AnalysisControl& control) {
  if (request.read.group_by.empty()) throw std::invalid_argument("analyse_groups: no --group-by");
  const std::vector<std::string> ids = method_ids(request.methods);
  GroupedAnalysis a;
  a.confidence = confidence_options(request.confidence);
  io::ReadControl read;
  read.progress = control.read_progress;
  read.cancel = control.cancel;
  a.input = io::read_rotations(request.path, request.read, read);
  if (!a.input.groups)
    throw std::invalid_argument(a.input.path +
                                ": --group-by needs a text table (CSV, TSV or "
                                "whitespace-separated), not " +
                                a.input.format);
  const GroupRows rows = group_rows(*a.input.groups);
  const std::size_t n = a.input.groups->size();
  a.groups.resize(n);
  std::vector<std::exception_ptr> errors(n);
  AnalysisControl each;  // per group: the cancel flag only (progress is by group)
  each.cancel = control.cancel;
  each.flag_outliers = control.flag_outliers;
  std::atomic<std::size_t> done{0};
  if (control.method_progress) control.method_progress(0.0);
  const long long count = static_cast<long long>(n);
  // Dynamic: groups differ in size. Each group's sums run in fixed blocks
  // (parallel_sum.hpp), so neither the schedule nor the thread count changes a bit.
#pragma omp parallel for schedule(dynamic, 8) if (n > 1)
  for (long long g = 0; g < count; ++g) {
    if (control.cancel && control.cancel->load()) continue;
    const auto i = static_cast<std::size_t>(g);
    try {
      a.groups[i] = analyse_group(request, ids, a.input, rows, i, each);
    } catch (...) {
      errors[i] = std::current_exception();
    }
    const std::size_t finished = ++done;
    if (control.method_progress && omp_get_thread_num() == 0)
      control.method_progress(double(finished) / double(n));
  }
  if (control.cancel && control.cancel->load()) throw Cancelled();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  if (control.method_progress) control.method_progress(1.0);
  return a;
}

}  // namespace rotavg::request
