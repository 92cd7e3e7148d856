#include "rotavg/core/group_results.hpp"

#include "rotavg/core/results_csv.hpp"
#include "rotavg/core/results_json.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
namespace {

InputSummary group_summary(const io::ReadResult& input, const request::GroupResult& g,
                           const std::string& selection) {
  return {input.path,           input.format, g.count,  input.set.weighted(),
          input.weights_column, g.selected(), selection};
}

std::size_t rows_read(const io::ReadResult& input) {
  return input.set.size() + input.dropped.total();
}

}  // namespace

nlohmann::json dropped_to_json(const io::DroppedRows& d) {
  return {{"missing", d.missing}, {"invalid", d.invalid}};
}

nlohmann::json grouped_input_to_json(const io::ReadResult& input) {
  return {{"path", input.path},
          {"format", input.format},
          {"rows", rows_read(input)},
          {"groups", input.groups->size()},
          {"key_columns", input.groups->columns},
          {"dropped", dropped_to_json(input.dropped)}};
}

nlohmann::json group_to_json(const io::ReadResult& input, const request::GroupResult& g,
                             const std::string& selection) {
  const std::vector<std::string>& columns = input.groups->columns;
  nlohmann::json j = results_to_json(group_summary(input, g, selection), g.results,
                                     g.failure.empty() ? &g.dispersion : nullptr);
  if (!g.failure.empty()) j["dispersion"] = nullptr;
  j["input"]["dropped"] = {{"missing", g.missing}, {"invalid", g.invalid}};
  nlohmann::json key = nlohmann::json::object();
  for (std::size_t k = 0; k < columns.size(); ++k) key[columns[k]] = g.key[k];
  j["key"] = std::move(key);
  j["outliers"] = outliers_to_json(g.outliers);
  return j;
}

nlohmann::json grouped_results_to_json(const request::GroupedAnalysis& a,
                                       const std::string& selection) {
  nlohmann::json doc;
  doc["input"] = grouped_input_to_json(a.input);
  nlohmann::json groups = nlohmann::json::array();
  for (const request::GroupResult& g : a.groups)
    groups.push_back(group_to_json(a.input, g, selection));
  doc["groups"] = std::move(groups);
  return doc;
}

std::string grouped_csv_header(const io::ReadResult& input) {
  std::string head;
  for (const std::string& c : input.groups->columns) head += csv_field(c) + ",";
  const std::string table = results_csv_text({});
  return head + "count," + table;
}

std::string group_csv_rows(const request::GroupResult& g) {
  std::string prefix;
  for (const std::string& cell : g.key) prefix += csv_field(cell) + ",";
  prefix += std::to_string(g.selected()) + ",";
  const std::string table = results_csv_text(g.results);
  std::string out;
  for (std::size_t at = table.find('\n') + 1; at < table.size();) {
    const std::size_t end = table.find('\n', at);
    out += prefix + table.substr(at, end + 1 - at);
    at = end + 1;
  }
  return out;
}

std::string grouped_results_csv(const request::GroupedAnalysis& a) {
  std::string out = grouped_csv_header(a.input);
  for (const request::GroupResult& g : a.groups) out += group_csv_rows(g);
  return out;
}

GroupRecord group_record(const io::ReadResult& input, const request::GroupResult& g,
                         const std::string& selection) {
  std::string key;
  for (std::size_t k = 0; k < g.key.size(); ++k)
    key += (k ? ", " : "") + input.groups->columns[k] + "=" + g.key[k];
  return {key, record_of(group_summary(input, g, selection), g.results)};
}

ResultsRecord record_of(const request::GroupedAnalysis& a, const std::string& selection) {
  ResultsRecord r;
  r.count = rows_read(a.input);
  for (const request::GroupResult& g : a.groups)
    r.groups.push_back(group_record(a.input, g, selection));
  return r;
}

}  // namespace rotavg
