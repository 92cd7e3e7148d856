#include "rotavg/core/request/analyse_groups.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <system_error>
#include <thread>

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

io::ReadResult analyse_groups(const AnalysisRequest& request, const AnalysisControl& control,
                              const GroupSink& sink) {
  if (request.read.group_by.empty()) throw std::invalid_argument("analyse_groups: no --group-by");
  method_ids(request.methods);  // an unknown id fails before the read
  io::ReadControl read;
  read.progress = control.read_progress;
  read.cancel = control.cancel;
  io::ReadResult input = io::read_rotations(request.path, request.read, read);
  if (!input.groups)
    throw std::invalid_argument(input.path +
                                ": --group-by needs a text table (CSV, TSV or "
                                "whitespace-separated), not " +
                                input.format);
  return analyse_groups(request, std::move(input), control, sink);
}

io::ReadResult analyse_groups(const AnalysisRequest& request, io::ReadResult input,
                              const AnalysisControl& control, const GroupSink& sink) {
  if (!input.groups) throw std::invalid_argument(input.path + ": no groups");
  const std::vector<std::string> ids = method_ids(request.methods);
  if (sink.read) sink.read(input);
  const GroupRows rows = group_rows(*input.groups);
  const std::size_t n = input.groups->size();
  AnalysisControl each;  // per group: the cancel flag only (progress is by group)
  each.cancel = control.cancel;
  each.flag_outliers = control.flag_outliers;
  if (control.method_progress) control.method_progress(0.0);
  constexpr std::size_t kBlock = 4096;  // groups held at a time
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  std::vector<GroupResult> block;
  std::vector<std::exception_ptr> errors;
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t size = std::min(kBlock, n - first);
    block.resize(size);  // kept from block to block: each element is assigned below
    errors.assign(size, nullptr);
    // Threads of our own, each taking the next group (groups differ in size):
    // an OpenMP team here would make every parallel_sum inside a nested region,
    // whose set-up costs more than a group of 10. Each group's sums run in
    // fixed blocks (parallel_sum.hpp), so neither the order nor the thread
    // count changes a bit.
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      // One thread per group: the methods' own teams (global_minimum's starts)
      // would only wait on each other here.
      const int inner = omp_get_max_threads();
      omp_set_num_threads(1);
      for (std::size_t i; (i = next++) < size;) {
        if (control.cancel && control.cancel->load()) continue;
        try {
          block[i] = analyse_group(request, ids, input, rows, first + i, each);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
      omp_set_num_threads(inner);
    };
    std::vector<std::thread> helpers;
    for (std::size_t t = 1; t < threads && t < size; ++t) {
      try {
        helpers.emplace_back(work);
      } catch (const std::system_error&) {
        break;  // no more threads to be had: fewer do the work
      }
    }
    work();
    for (std::thread& t : helpers) t.join();
    if (control.cancel && control.cancel->load()) throw Cancelled();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    for (std::size_t i = 0; i < size; ++i) {
      if (sink.group) sink.group(first + i, std::move(block[i]));
    }
    if (control.method_progress) control.method_progress(double(first + size) / double(n));
  }
  return input;
}

GroupedAnalysis analyse_groups(const AnalysisRequest& request, const AnalysisControl& control) {
  GroupedAnalysis a;
  a.confidence = confidence_options(request.confidence);
  GroupSink sink;
  sink.read = [&](const io::ReadResult& input) { a.groups.reserve(input.groups->size()); };
  sink.group = [&](std::size_t, GroupResult&& g) { a.groups.push_back(std::move(g)); };
  a.input = analyse_groups(request, control, sink);
  return a;
}

}  // namespace rotavg::request
