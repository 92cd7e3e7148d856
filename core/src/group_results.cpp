#include "rotavg/core/group_results.hpp"

#include "rotavg/core/results_csv.hpp"
#include "rotavg/core/results_json.hpp"

namespace rotavg {
namespace {

InputSummary group_summary(const request::GroupedAnalysis& a, const request::GroupResult& g,
                           const std::string& selection) {
  return {a.input.path,           a.input.format, g.count,  a.input.set.weighted(),
          a.input.weights_column, g.selected(),   selection};
}

std::string key_text(const std::vector<std::string>& columns, const std::vector<std::string>& key) {
  std::string text;
  for (std::size_t k = 0; k < columns.size(); ++k)
    text += (k ? ", " : "") + columns[k] + "=" + key[k];
  return text;
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

nlohmann::json dropped_to_json(const io::DroppedRows& d) {
  return {{"missing", d.missing}, {"invalid", d.invalid}};
}

nlohmann::json grouped_results_to_json(const request::GroupedAnalysis& a,
                                       const std::string& selection) {
  const std::vector<std::string>& columns = a.input.groups->columns;
  nlohmann::json doc;
  doc["input"] = {{"path", a.input.path},   {"format", a.input.format},
                  {"rows", a.rows()},       {"groups", a.groups.size()},
                  {"key_columns", columns}, {"dropped", dropped_to_json(a.input.dropped)}};
  nlohmann::json groups = nlohmann::json::array();
  for (const request::GroupResult& g : a.groups) {
    nlohmann::json j = results_to_json(group_summary(a, g, selection), g.results,
                                       g.failure.empty() ? &g.dispersion : nullptr);
    if (!g.failure.empty()) j["dispersion"] = nullptr;
    j["input"]["dropped"] = {{"missing", g.missing}, {"invalid", g.invalid}};
    nlohmann::json key = nlohmann::json::object();
    for (std::size_t k = 0; k < columns.size(); ++k) key[columns[k]] = g.key[k];
    j["key"] = std::move(key);
    j["outliers"] = outliers_to_json(g.outliers);
    groups.push_back(std::move(j));
  }
  doc["groups"] = std::move(groups);
  return doc;
}

std::string grouped_results_csv(const request::GroupedAnalysis& a) {
  std::string head;
  for (const std::string& c : a.input.groups->columns) head += csv_cell(c) + ",";
  head += "count,";
  std::string out;
  bool first = true;
  for (const request::GroupResult& g : a.groups) {
    std::string prefix;
    for (const std::string& cell : g.key) prefix += csv_cell(cell) + ",";
    prefix += std::to_string(g.selected()) + ",";
    const std::string table = results_csv_text(g.results);
    const std::size_t body = table.find('\n') + 1;
    if (first) out += head + table.substr(0, body);
    first = false;
    for (std::size_t at = body; at < table.size();) {
      const std::size_t end = table.find('\n', at);
      out += prefix + table.substr(at, end + 1 - at);
      at = end + 1;
    }
  }
  if (first) out = head + results_csv_text({});
  return out;
}

ResultsRecord record_of(const request::GroupedAnalysis& a, const std::string& selection) {
  ResultsRecord r;
  r.count = a.rows();
  for (const request::GroupResult& g : a.groups) {
    r.groups.push_back({key_text(a.input.groups->columns, g.key),
                        record_of(group_summary(a, g, selection), g.results)});
  }
  return r;
}

}  // namespace rotavg
