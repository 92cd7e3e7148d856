#include "analysis_call.hpp"

#include <pybind11/stl.h>

#include "json_to_python.hpp"

namespace py = pybind11;

namespace rotavg::python {

const std::vector<std::string> kAllGroups = {"read", "selection", "methods", "confidence"};

request::AnalysisControl control_of(const std::atomic<bool>& cancel,
                                    const std::function<void()>& checkpoint) {
  request::AnalysisControl control;
  control.cancel = &cancel;
  control.read_progress = [checkpoint](double) { checkpoint(); };
  control.method_progress = [checkpoint](double) { checkpoint(); };
  return control;
}

py::dict document(const nlohmann::json& doc, const std::vector<std::string>& warnings) {
  py::dict d;
  d["doc"] = to_python(doc);
  d["warnings"] = warnings;
  return d;
}

}  // namespace rotavg::python
