// `rotavg average --expect`: a run's results checked against a stored
// `--json` document. What is compared is what a result pins down: the input's
// count and weighting, and each method's status and rotation (by geodesic
// angle, so q and -q agree). Times, iterations and messages are not compared.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/results_json.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg {

struct RecordedMethod {
  std::string id;
  std::string status;            // as to_string(Status)
  std::optional<Quat> rotation;  // none when failed or axis-only
  std::optional<Vec3> axis;      // an axis-only result (hinge-axis) that is not failed
};

struct GroupRecord;

// The comparable part of one results document. Of a --group-by document:
// `count` is the rows read and `groups` each group's record (group_results.hpp).
struct ResultsRecord {
  std::size_t count = 0;
  bool weighted = false;
  std::string weights_column;  // empty when unweighted
  std::vector<RecordedMethod> methods;
  std::vector<GroupRecord> groups;
};

struct GroupRecord {
  std::string key;  // "COL=text, ..."
  ResultsRecord record;
};

ResultsRecord record_of(const InputSummary& input, const std::vector<MethodResult>& results);

// Throws std::invalid_argument naming the member that is missing or malformed.
ResultsRecord record_from_json(const nlohmann::json& doc);

// Reads and parses the file; throws io::InputError naming it (with line and
// column for a JSON syntax error).
ResultsRecord read_results_record(const std::string& path);

struct ResultDifference {
  std::string method;  // empty: the input
  std::string field;   // "count", "weighting", "result", "status", "rotation", "axis"
  std::string expected, got;
  std::string note;  // e.g. how far apart two rotations are
};

// Every difference, input first, then the expected methods in their order,
// then methods that were not expected. Rotations differ when their geodesic
// angle exceeds `tolerance_deg`; groups are compared in order, group by group, axes when the angle
// between their lines does (throws std::invalid_argument if negative or NaN).
std::vector<ResultDifference> differences(const ResultsRecord& expected, const ResultsRecord& got,
                                          double tolerance_deg = 1e-9);

// "rva rotation: expected [...], got [...] (2e-05° apart)".
std::string describe(const ResultDifference& d);

}  // namespace rotavg
