#include "markers.hpp"

#include <pybind11/stl.h>

#include "array_input.hpp"
#include "interruptible.hpp"
#include "request_options.hpp"
#include "rotavg/core/io/input_error.hpp"

namespace py = pybind11;

namespace rotavg::python {

py::dict marker_fit(const std::string& path, const py::dict& options) {
  request::AnalysisRequest req;
  apply_options(req, options, {"read"});
  io::ReadResult input;
  run_interruptible(true, [&](const std::atomic<bool>& cancel, const std::function<void()>&) {
    io::ReadControl control;
    control.cancel = &cancel;
    input = io::read_rotations(path, req.read, control);
  });
  if (!input.markers)  // as `rotavg markers` refuses it
    throw io::InputError(path, 0, 0,
                         "not a marker file (C3D, TRC or CSV of NAME_x,NAME_y,NAME_z columns)");
  const io::ReadResult::MarkerSummary& m = *input.markers;
  const py::tuple samples = sample_arrays(input);
  py::dict d;
  d["rotations"] = samples[0];
  d["weights"] = samples[1];
  d["times"] = vector_array(m.time);
  d["rms_mm"] = vector_array(m.rms_mm);
  d["markers"] = m.markers;
  d["relative_to"] = m.parent.empty() ? py::object(py::none()) : py::cast(m.parent);
  d["reference"] = m.reference_first ? "first" : "mean";
  d["frames"] = m.frames;
  d["dropped"] = m.dropped;
  d["rigidity"] = m.rigidity;
  d["caveat"] = m.nonrigid.empty() ? py::object(py::none()) : py::str(m.nonrigid);
  d["warnings"] = input.warnings;
  return d;
}

}  // namespace rotavg::python
