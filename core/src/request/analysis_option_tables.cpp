// The methods and confidence options of a request, one entry each.
#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/request/whole_number.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::request {
namespace {

// --bootstrap's bound: far above the thousands a region needs. Each replicate reruns
// the method and its result is kept until the end, so a mistyped 10^9 would take
// hours and tens of GB before failing.
constexpr int kMaxBootstrapReplicates = 1'000'000;
constexpr int kMaxIterations = 100000;

OptionTable<MethodsRequest> make_methods_table() {
  return {
      value_option<MethodsRequest>(
          "methods", "--methods", "TEXT",
          "Comma-separated method ids, or all (default: all: the averages; the axis fit "
          "hinge-axis by name, e.g. all,hinge-axis)",
          [](const MethodsRequest& m) { return m.methods; },
          [](MethodsRequest& m, const std::string& v) {
            if (v != "none") {
              try {
                parse_method_list(v);
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(std::string("--methods: ") + e.what());
              }
            }
            m.methods = v;
          }),
      value_option<MethodsRequest>(
          "max_iterations", "--max-iterations", "INT",
          "Iteration limit of the iterative methods (default 100)",
          [](const MethodsRequest& m) { return std::to_string(m.max_iterations); },
          [](MethodsRequest& m, const std::string& v) {
            m.max_iterations = int(parse_whole_number(v, "--max-iterations", 1, kMaxIterations));
          }),
  };
}

OptionTable<ConfidenceRequest> make_confidence_table() {
  const std::string most = std::to_string(kMaxBootstrapReplicates);
  return {
      value_option<ConfidenceRequest>(
          "confidence", "--confidence", "LEVEL",
          "Add to each method a confidence region of its average at LEVEL, in (0, 1), e.g. "
          "0.95: asymptotic unless --bootstrap",
          [](const ConfidenceRequest& c) { return c.level ? exact_number(*c.level) : ""; },
          [](ConfidenceRequest& c, const std::string& v) {
            c.level = fraction_from(
                v, "--confidence: the level must be between 0 and 1 (exclusive), e.g. 0.95");
          }),
      value_option<ConfidenceRequest>(
          "bootstrap", "--bootstrap", "N",
          "With --confidence: bootstrap regions from N resamples of the samples (with their "
          "weights), e.g. 1000; at most " +
              most,
          [](const ConfidenceRequest& c) {
            return c.bootstrap ? std::to_string(*c.bootstrap) : std::string();
          },
          [most](ConfidenceRequest& c, const std::string& v) {
            c.bootstrap = int(parse_whole_number(
                v, "--bootstrap", 1, kMaxBootstrapReplicates,
                "must be a whole number: at least 1 replicate, at most " + most));
          },
          "--confidence"),
      value_option<ConfidenceRequest>(
          "seed", "--seed", "S",
          "With --bootstrap: the seed of the resampling; the same seed gives the same region, "
          "bit for bit (a whole number from 0 to " +
              std::to_string(kMaxSeed) + ")",
          [](const ConfidenceRequest& c) { return std::to_string(c.seed); },
          [](ConfidenceRequest& c, const std::string& v) {
            c.seed = parse_whole_number(v, "--seed", 0, kMaxSeed);
          },
          "--bootstrap"),
  };
}

}  // namespace

const OptionTable<MethodsRequest>& methods_option_table() {
  static const OptionTable<MethodsRequest> table = make_methods_table();
  return table;
}

const OptionTable<ConfidenceRequest>& confidence_option_table() {
  static const OptionTable<ConfidenceRequest> table = make_confidence_table();
  return table;
}

}  // namespace rotavg::request
