// What the module's calls share: the core's AnalysisControl wired to the
// cancel flag and the Ctrl-C checkpoint (interruptible.hpp), and the JSON
// document of an analysis with the reader's warnings, as Python values.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotavg/core/request/analyse.hpp"

namespace rotavg::python {

// The option groups average() takes.
extern const std::vector<std::string> kAllGroups;

request::AnalysisControl control_of(const std::atomic<bool>& cancel,
                                    const std::function<void()>& checkpoint);

// {"doc": the document as Python values, "warnings": [str]}.
pybind11::dict document(const nlohmann::json& doc, const std::vector<std::string>& warnings);

}  // namespace rotavg::python
