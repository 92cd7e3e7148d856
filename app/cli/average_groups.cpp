#include "cli/average_groups.hpp"

#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/confidence_output.hpp"
#include "cli/input_options.hpp"
#include "cli/results_table.hpp"
#include "rotavg/core/group_results.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/request/analyse_groups.hpp"

namespace rotavg::cli {
namespace {

void print_groups(const request::GroupedAnalysis& a) {
  const io::ReadResult& in = a.input;
  std::string by;
  for (const std::string& c : in.groups->columns) by += (by.empty() ? "" : ",") + c;
  std::printf("%s: %zu rows, %zu groups by %s, format %s", in.path.c_str(), a.rows(),
              a.groups.size(), by.c_str(), in.format.c_str());
  std::printf("; dropped %zu missing, %zu not rotations\n", in.dropped.missing, in.dropped.invalid);
  for (std::size_t g = 0; g < a.groups.size(); ++g) {
    const request::GroupResult& r = a.groups[g];
    std::printf("\ngroup %zu of %zu: %s: %zu rotations", g + 1, a.groups.size(),
                io::key_text(*in.groups, g).c_str(), r.count);
    if (r.selection) std::printf(", %zu selected", r.selection->subset.size());
    if (r.missing + r.invalid > 0)
      std::printf(" (dropped %zu missing, %zu not rotations)", r.missing, r.invalid);
    std::printf("\n\n");
    print_results_table(r.results);
    if (r.failure.empty()) print_dispersion(r.dispersion);
  }
}

}  // namespace

void run_grouped_average(const request::AnalysisRequest& req, const GroupedOutput& output) {
  const request::GroupedAnalysis a = request::analyse_groups(req);
  print_warnings(a.input);
  const std::string selection = request::selection_text(req.selection);
  if (!output.results_csv.empty()) {
    try {
      io::write_output_file(output.results_csv, grouped_results_csv(a));
    } catch (const io::OutputError& e) {
      throw UsageError(std::string("--results-csv ") + e.what());
    }
  }
  if (output.json) {
    std::cout << grouped_results_to_json(a, selection)
                     .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
  } else {
    print_groups(a);
  }
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw std::runtime_error("writing the results to standard output failed");
  if (output.expect) output.expect(record_of(a, selection));
}

}  // namespace rotavg::cli
