#include "cli/average_groups.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/confidence_output.hpp"
#include "cli/input_options.hpp"
#include "cli/results_table.hpp"
#include "rotavg/core/group_results.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/request/analyse_groups.hpp"

namespace rotavg::cli {
namespace {

void print_head(const io::ReadResult& in) {
  std::string by;
  for (const std::string& c : in.groups->columns) by += (by.empty() ? "" : ",") + c;
  std::printf("%s: %zu rows, %zu groups by %s, format %s", in.path.c_str(),
              in.set.size() + in.dropped.total(), in.groups->size(), by.c_str(), in.format.c_str());
  std::printf("; dropped %zu missing, %zu not rotations\n", in.dropped.missing, in.dropped.invalid);
}

void print_group(const io::ReadResult& in, std::size_t g, const request::GroupResult& r) {
  std::printf("\ngroup %zu of %zu: %s: %zu rotations", g + 1, in.groups->size(),
              io::key_text(*in.groups, g).c_str(), r.count);
  if (r.selection) std::printf(", %zu selected", r.selection->subset.size());
  if (r.missing + r.invalid > 0)
    std::printf(" (dropped %zu missing, %zu not rotations)", r.missing, r.invalid);
  std::printf("\n\n");
  print_results_table(r.results);
  if (r.failure.empty()) print_dispersion(r.dispersion);
}

// A JSON value dumped with 2-space indentation, nested `depth` spaces deep.
std::string nested(const nlohmann::json& j, std::size_t depth) {
  const std::string text = j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (char c : text) {
    out += c;
    if (c == '\n') out.append(depth, ' ');
  }
  return out;
}

// --results-csv, written as the groups come and moved into place at the end.
class CsvOutput {
 public:
  explicit CsvOutput(const std::string& path) {
    if (path.empty()) return;
    try {
      file_.emplace(path);
    } catch (const io::OutputError& e) {
      throw UsageError(std::string("--results-csv ") + e.what());
    }
    out_.open(file_->temp_path(), std::ios::binary | std::ios::trunc);
  }
  bool active() const { return file_.has_value(); }
  void write(const std::string& text) { out_ << text; }
  void commit() {
    if (!file_) return;
    out_.close();
    try {
      if (!out_) throw io::OutputError(file_->path() + ": writing failed");
      file_->commit();
    } catch (const io::OutputError& e) {
      throw UsageError(std::string("--results-csv ") + e.what());
    }
  }

 private:
  std::optional<io::OutputFile> file_;
  std::ofstream out_;
};

}  // namespace

void run_grouped_average(const request::AnalysisRequest& req, const GroupedOutput& output) {
  const std::string selection = request::selection_text(req.selection);
  CsvOutput csv(output.results_csv);
  ResultsRecord record;
  const io::ReadResult* in = nullptr;
  request::GroupSink sink;
  sink.read = [&](const io::ReadResult& input) {
    in = &input;
    print_warnings(input);
    if (csv.active()) csv.write(grouped_csv_header(input));
    record.count = input.set.size() + input.dropped.total();
    if (output.json) {
      std::cout << "{\n  \"input\": " << nested(grouped_input_to_json(input), 2)
                << ",\n  \"groups\": [";
    } else {
      print_head(input);
    }
  };
  sink.group = [&](std::size_t g, request::GroupResult&& r) {
    if (csv.active()) csv.write(group_csv_rows(r));
    if (output.json) {
      std::cout << (g ? ",\n    " : "\n    ") << nested(group_to_json(*in, r, selection), 4);
    } else {
      print_group(*in, g, r);
    }
    if (output.expect) record.groups.push_back(group_record(*in, r, selection));
  };
  const io::ReadResult input = request::analyse_groups(req, {}, sink);
  if (output.json) std::cout << (input.groups->size() ? "\n  ]\n}\n" : "]\n}\n");
  csv.commit();
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw std::runtime_error("writing the results to standard output failed");
  if (output.expect) output.expect(record);
}

}  // namespace rotavg::cli
