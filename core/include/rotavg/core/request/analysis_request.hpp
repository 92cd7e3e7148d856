// What to analyse, as a value: the data set and how to read it, the samples
// to average, the methods, the confidence regions. Every front end (rotavg
// average/render/plot, the window, later Python) fills one and hands it to
// analyse() (analyse.hpp); the command line is one way of writing it down
// (to_arguments / from_arguments), made from the option tables below.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/request/option_table.hpp"

namespace rotavg::request {

// The samples to average, as the options give them ("" / false: not given).
// Each text is checked when it is set (the tables' set), so a request holds
// only forms select() can read.
struct SelectionRequest {
  std::string rows;         // "A:B"
  std::string time;         // "T0:T1"
  std::string angle_about;  // "X,Y,Z" or a method id, with positive or negative
  bool positive = false;
  bool negative = false;
  bool invert = false;
  bool exclude_outliers = false;
  std::optional<double> outlier_level;  // of the flags; unset: kDefaultOutlierLevel
  std::string exclude_rows;             // "3,17,20:25"

  static constexpr double kDefaultOutlierLevel = 0.01;
  double level() const { return outlier_level.value_or(kDefaultOutlierLevel); }
  bool active() const {
    return !rows.empty() || !time.empty() || !angle_about.empty() || positive || negative ||
           invert || exclude_outliers || !exclude_rows.empty();
  }
};

struct MethodsRequest {
  std::string methods = "all";  // comma-separated ids, "all", "none"
  int max_iterations = 100;
};

struct ConfidenceRequest {
  std::optional<double> level;   // --confidence: regions at this level; unset: none
  std::optional<int> bootstrap;  // replicates; unset: asymptotic regions
  std::uint64_t seed = 1;        // of the bootstrap
};

struct AnalysisRequest {
  std::string path;  // "-": standard input
  io::ReadOptions read;
  SelectionRequest selection;
  MethodsRequest methods;
  ConfidenceRequest confidence;
};

// The tables (one per group), in the order --help lists them.
const OptionTable<io::ReadOptions>& read_option_table();
const OptionTable<SelectionRequest>& selection_option_table();
const OptionTable<MethodsRequest>& methods_option_table();
const OptionTable<ConfidenceRequest>& confidence_option_table();

// The request written down: PATH, then every option away from its default,
// group by group in table order. from_arguments reads it back (the same
// request: a property test); it throws std::invalid_argument naming the
// first argument it cannot take.
std::vector<std::string> to_arguments(const AnalysisRequest& r);
AnalysisRequest from_arguments(const std::vector<std::string>& args);

// Whether two requests say the same (their arguments are equal).
bool same_request(const AnalysisRequest& a, const AnalysisRequest& b);

// The selection options as given, e.g. "--rows 0:100 --angle-about ri-rv
// --positive"; "all" when there are none (the JSON's input.selection).
std::string selection_text(const SelectionRequest& s);

// The selection that keeps exactly the samples `kept` marks (true: kept), in
// the form the window writes it: --exclude-rows of the others.
SelectionRequest selection_keeping(const std::vector<bool>& kept);

}  // namespace rotavg::request
