// average(..., groups=...): one analysis per group of samples by the core's
// request::analyse_groups, as `rotavg average --group-by ... --json` gives it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace rotavg::python {

// A file's table grouped by the key columns of options["group_by"].
pybind11::dict average_groups_path(const std::string& path, const pybind11::dict& options);

// An array grouped by `keys`: one list of N cells (str) per key column named
// `columns`; groups in the order of their first sample, as a table's.
pybind11::dict average_groups_array(const pybind11::array& rotations,
                                    const pybind11::object& weights,
                                    const std::vector<std::string>& columns,
                                    const std::vector<std::vector<std::string>>& keys,
                                    const pybind11::dict& options);

}  // namespace rotavg::python
