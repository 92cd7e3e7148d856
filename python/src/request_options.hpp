// Keyword options of the Python module from the request's option tables
// (core/include/rotavg/core/request/): the same keys, texts, checks and help
// as the command line, so a new entry in a table is a new keyword at once.
#pragma once

#include <pybind11/pybind11.h>

#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::python {

// Sets each keyword of `options` (key -> value; None: the default) on
// `request` through its table's `set`: True/False for a flag, a str, int or
// float for a value. `groups` limits the tables ("read", "selection",
// "methods", "confidence"). TypeError for an unknown key or a value of the
// wrong type, ValueError (the table's message) for a value refused.
void apply_options(request::AnalysisRequest& request, const pybind11::dict& options,
                   const std::vector<std::string>& groups);

// Every entry of every table: [{"group", "key", "flag", "kind" ("flag"/"value"),
// "type_name", "help", "default", "needs"}], in --help's order.
pybind11::list option_entries();

}  // namespace rotavg::python
