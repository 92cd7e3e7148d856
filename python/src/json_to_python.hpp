// nlohmann::json as Python values: dict, list, str, int, float (the same
// double, so bit for bit), bool, None.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace rotavg::python {

pybind11::object to_python(const nlohmann::json& j);

}  // namespace rotavg::python
