// A table of many sets (--group-by): one analysis per group, as analyse()
// does for a whole file. Groups come in the order of their first row;
// each group's result is the same bits as its rows averaged alone, and the
// same for any thread count. Every front end (rotavg average/render/plot,
// later the window's Groups panel and the Python module) calls this.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/request/analyse.hpp"

namespace rotavg::request {

struct GroupResult : SetAnalysis {
  std::vector<std::string> key;  // the key cells' text, one per key column
  std::size_t count = 0;         // its samples read
  std::size_t missing = 0;       // its rows dropped by --drop-missing
  std::size_t invalid = 0;       // and by --skip-invalid
  // Why nothing was averaged ("no samples", or the selection's refusal); then
  // every method is `failed` with it as its message.
  std::string failure;
  std::size_t selected() const { return selection ? selection->subset.size() : count; }
};

struct GroupedAnalysis {
  io::ReadResult input;  // the whole table; input.groups holds each sample's group
  std::optional<ConfidenceOptions> confidence;
  std::vector<GroupResult> groups;  // in the order of first appearance
  // The rows of the file: samples read plus rows dropped.
  std::size_t rows() const { return input.set.size() + input.dropped.total(); }
};

// The samples of each group, in file order: offsets[g]..offsets[g + 1] of `order`.
struct GroupRows {
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> order;
};
GroupRows group_rows(const io::RowGroups& groups);

// The samples `rows` of `set` as a set of their own (weights, labels, times).
RotationSet subset_of(const RotationSet& set, const std::uint32_t* rows, std::size_t n);

// Reads the table with request.read.group_by set (std::invalid_argument when
// it is empty or the file is not a text table), then analyse_set() on each
// group, in parallel. control.method_progress gets the fraction of groups done.
GroupedAnalysis analyse_groups(const AnalysisRequest& request, const AnalysisControl& control = {});

// The same, streamed: `read` gets the table once read (its groups known),
// then `group` each group's result in group order, on the calling thread.
// Groups are analysed in parallel a block at a time, so only a block's
// results are held (10^5 groups need not all be in memory).
struct GroupSink {
  std::function<void(const io::ReadResult&)> read;
  std::function<void(std::size_t g, GroupResult&& result)> group;
};
io::ReadResult analyse_groups(const AnalysisRequest& request, const AnalysisControl& control,
                              const GroupSink& sink);
// The same for an input already read whose input.groups is set (an array in
// memory with the Python module's keys): request.path and request.read are not used.
io::ReadResult analyse_groups(const AnalysisRequest& request, io::ReadResult input,
                              const AnalysisControl& control, const GroupSink& sink);

// One result per method id, each `failed` with `reason` (a group with no samples).
std::vector<MethodResult> failed_results(const std::vector<std::string>& ids,
                                         const std::string& reason);

}  // namespace rotavg::request
