// rotavg.markers(): a marker capture (C3D, TRC, marker CSV) as the rotations
// of its rigid cluster, one least-squares fit per frame, as `rotavg markers`
// writes them (the core's fit_markers / relative_fit through the reader).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace rotavg::python {

// {"rotations" (N, 4) wxyz, "weights" (N,) or None, "times" (N,), "rms_mm" (N,),
// "markers", "relative_to" (list or None), "reference" ("mean"/"first"),
// "frames", "dropped", "rigidity", "caveat" (str or None), "warnings"}; the
// read options as keywords (markers, marker_reference, relative_to, ...).
// InputError for a file that is not a marker file, or the reader's.
pybind11::dict marker_fit(const std::string& path, const pybind11::dict& options);

}  // namespace rotavg::python
