// An AnalysisRequest written down as arguments, and read back.
#include <stdexcept>

#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::request {
namespace {

template <typename R>
void append(std::vector<std::string>& out, const OptionTable<R>& table, const R& r) {
  const std::vector<std::string> args = arguments(table, r);
  out.insert(out.end(), args.begin(), args.end());
}

// Takes args[i] (and its value) when it is an option of `table`; false otherwise.
template <typename R>
bool take(const OptionTable<R>& table, R& r, const std::vector<std::string>& args, std::size_t& i) {
  const Option<R>* o = find_option(table, args[i]);
  if (o == nullptr) return false;
  if (o->kind == OptionKind::flag) {
    o->set(r, "true");
    return true;
  }
  if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + ": needs a value");
  o->set(r, args[++i]);
  return true;
}

}  // namespace

std::vector<std::string> to_arguments(const AnalysisRequest& r) {
  std::vector<std::string> out{r.path};
  append(out, read_option_table(), r.read);
  append(out, selection_option_table(), r.selection);
  append(out, methods_option_table(), r.methods);
  append(out, confidence_option_table(), r.confidence);
  return out;
}

AnalysisRequest from_arguments(const std::vector<std::string>& args) {
  AnalysisRequest r;
  bool have_path = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (take(read_option_table(), r.read, args, i) ||
        take(selection_option_table(), r.selection, args, i) ||
        take(methods_option_table(), r.methods, args, i) ||
        take(confidence_option_table(), r.confidence, args, i))
      continue;
    if (have_path || (args[i].size() > 1 && args[i][0] == '-'))
      throw std::invalid_argument(args[i] + ": not an option of the analysis");
    r.path = args[i];
    have_path = true;
  }
  return r;
}

bool same_request(const AnalysisRequest& a, const AnalysisRequest& b) {
  return to_arguments(a) == to_arguments(b);
}

}  // namespace rotavg::request
