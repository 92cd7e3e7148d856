// `rotavg average`: every selected method on one data set, as a table or JSON.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/average_groups.hpp"
#include "cli/commands.hpp"
#include "cli/confidence_options.hpp"
#include "cli/confidence_output.hpp"
#include "cli/input_options.hpp"
#include "cli/request_options.hpp"
#include "cli/results_table.hpp"
#include "cli/samples_output.hpp"
#include "cli/selection_options.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/confidence.hpp"
#include "rotavg/core/group_results.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/core/request/analysis_json.hpp"
#include "rotavg/core/results_csv.hpp"
#include "rotavg/core/results_expect.hpp"
#include "rotavg/core/results_json.hpp"

namespace rotavg::cli {
namespace {

struct AverageOptions {
  request::AnalysisRequest request;  // FILE, reading, selection, methods, confidence
  bool json = false;
  std::string expect;  // a stored --json output to check the results against
  double tolerance_deg = 1e-9;
  std::string samples;      // --samples OUT.csv (the flags' level: selection.outlier_level)
  std::string results_csv;  // --results-csv OUT.csv
};

// "column 'weight'" for a header name, "column 5" as the reader names a number.
std::string quoted_column(const std::string& name) {
  return name.rfind("column ", 0) == 0 ? name : "column '" + name + "'";
}

// Where the weights came from: a column, or an array of a MAT-file or an .npz.
std::string weights_source(const io::ReadResult& input) {
  const std::string& f = input.format;
  if (f.rfind("mat ", 0) == 0) return "variable '" + input.weights_column + "'";
  if (f.rfind("npz ", 0) == 0) return "entry '" + input.weights_column + "'";
  return quoted_column(input.weights_column);
}

std::string method_help() {
  std::ostringstream out;
  out << "Methods (ids for --methods):\n";
  for (const MethodInfo& m : method_catalog()) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-10s %-16s %s\n", m.id.c_str(), m.equation.c_str(),
                  m.name.c_str());
    out << line;
  }
  return out.str();
}

void print_table(const io::ReadResult& input, const SelectionResult* chosen,
                 const std::vector<MethodResult>& results) {
  const std::string weights = input.set.weighted() ? ", weighted by " + weights_source(input) : "";
  std::printf("%s: %zu rotations, format %s%s\n", input.path.c_str(), input.set.size(),
              input.format.c_str(), weights.c_str());
  if (chosen != nullptr)
    std::printf("%zu of %zu samples selected (%s)\n", chosen->subset.size(), input.set.size(),
                chosen->description.c_str());
  std::printf("\n");
  print_results_table(results);
}

// --expect: after the results are printed (stdout stays the results), the
// verdict on stderr; a difference is exit code 1.
void check_expected(const AverageOptions& opt, const ResultsRecord& expected,
                    const ResultsRecord& got) {
  const std::vector<ResultDifference> found = differences(expected, got, opt.tolerance_deg);
  if (found.empty()) {
    if (got.groups.empty())
      std::fprintf(stderr, "rotavg: the results match %s (%zu methods; rotations within %g°)\n",
                   opt.expect.c_str(), got.methods.size(), opt.tolerance_deg);
    else
      std::fprintf(stderr, "rotavg: the results match %s (%zu groups; rotations within %g°)\n",
                   opt.expect.c_str(), got.groups.size(), opt.tolerance_deg);
    return;
  }
  std::string text = std::to_string(found.size()) +
                     (found.size() == 1 ? " difference" : " differences") + " from " + opt.expect +
                     ":";
  for (const ResultDifference& d : found) text += "\n  " + describe(d);
  throw CheckFailed(text);
}

}  // namespace

void add_average_command(CLI::App& app) {
  auto opt = std::make_shared<AverageOptions>();
  request::AnalysisRequest& req = opt->request;
  CLI::App* cmd = app.add_subcommand(
      "average", "Average the rotations of FILE (or - for stdin) by each selected method.");
  add_input_file(*cmd, req.path);
  add_table_options(*cmd, request::read_option_table(), req.read);
  add_selection_options(*cmd, req.selection);
  add_table_options(*cmd, request::methods_option_table(), req.methods, {{"methods"}, {}});
  cmd->add_flag("--json", opt->json, "Print the results as JSON instead of a table");
  add_table_options(*cmd, request::methods_option_table(), req.methods, {{"max_iterations"}, {}});
  CLI::Option* expect =
      read_as_data(cmd->add_option("--expect", opt->expect,
                                   "Check the results against EXPECTED.json, a stored --json "
                                   "output: the input count and weighting, each method's "
                                   "status and rotation; exit 1 on a difference"),
                   "the --expect file")
          ->type_name("EXPECTED.json");
  cmd->add_option("--tolerance-deg", opt->tolerance_deg,
                  "With --expect: the geodesic angle in degrees by which rotations may differ")
      ->capture_default_str()
      ->type_name("T")
      ->needs(expect);
  add_confidence_options(*cmd, req.confidence);
  cmd->add_option("--samples", opt->samples,
                  "Write OUT.csv: one row per sample (of the selection) with its label or time, "
                  "its residual to each method (degrees), its outlier score and flag")
      ->type_name("OUT.csv");
  cmd->add_option("--results-csv", opt->results_csv,
                  "Write OUT.csv: one row per method (with --group-by: per group and method, the "
                  "key columns and the count first), as Export Results' CSV")
      ->type_name("OUT.csv");
  cmd->footer(method_help() +
              "\nA method that fails or does not converge says so in its status; the exit code "
              "is still 0\n(with --expect: 1 when the results differ from the expected ones, 2 "
              "when that file is\nmissing or malformed).\nResiduals are geodesic angles from "
              "the average to each sample; the dispersion is the spread\nof the samples about "
              "the ri-rv average (standard deviations along principal axes).\n--confidence: "
              "the region of the error e of each average (truth = average * exp(e)):\n"
              "asymptotic, the M-estimator sandwich of each method; bootstrap, the percentile "
              "region\nof the resampled averages. A method without a region says why in its "
              "message.");
  cmd->callback([opt]() {
    const request::AnalysisRequest& req = opt->request;
    if (request::method_ids(req.methods).empty()) throw UsageError("--methods selects no method");
    if (!(opt->tolerance_deg >= 0))
      throw UsageError("--tolerance-deg: must be a non-negative number of degrees");
    if (!opt->samples.empty()) {
      try {
        io::check_output_path(opt->samples);
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("--samples ") + e.what());
      }
    }
    if (!opt->results_csv.empty()) {
      try {
        io::check_output_path(opt->results_csv);
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("--results-csv ") + e.what());
      }
    }
    // Read first: a malformed expected file fails before any work.
    const ResultsRecord expected =
        opt->expect.empty() ? ResultsRecord{} : read_results_record(opt->expect);
    if (!req.read.group_by.empty()) {
      if (!opt->samples.empty()) throw UsageError("--samples: not with --group-by");
      GroupedOutput out{opt->json, opt->results_csv, nullptr};
      if (!opt->expect.empty())
        out.expect = [&](const ResultsRecord& got) { check_expected(*opt, expected, got); };
      run_grouped_average(req, out);
      return;
    }
    request::AnalysisControl control;
    control.flag_outliers = !opt->samples.empty();
    const request::Analysis a = request::analyse(req, control);
    print_warnings(a.input);
    const RotationSet& set = a.set();
    InputSummary summary = input_summary(a.input);
    summary.selected = set.size();
    summary.selection = selection_text(req.selection);
    if (!opt->samples.empty()) {
      try {
        io::write_output_file(opt->samples, samples_csv(set, a.results, a.outliers));
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("--samples ") + e.what());
      }
    }
    // The flags by the input's rows (a selection's too), as the window exports them.
    const std::optional<OutlierFlags> by_row = a.outliers_by_row();
    if (!opt->results_csv.empty()) {
      try {
        io::write_output_file(opt->results_csv, results_csv_text(a.results));
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("--results-csv ") + e.what());
      }
    }
    if (opt->json) {
      const nlohmann::json doc = request::analysis_to_json(req, a);
      // File names need not be UTF-8: replace invalid bytes rather than fail.
      std::cout << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    } else {
      print_table(a.input, a.selection ? &*a.selection : nullptr, a.results);
      print_dispersion(a.dispersion);
      if (a.outliers_wanted) print_outliers(by_row, a.no_outliers);
      if (a.confidence) print_confidence(a.results, *a.confidence);
    }
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      throw std::runtime_error("writing the results to standard output failed");
    }
    if (!opt->expect.empty()) check_expected(*opt, expected, record_of(summary, a.results));
  });
}

}  // namespace rotavg::cli
