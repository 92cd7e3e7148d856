// The rotavg Python module's native part, _rotavg: the core's analyse() and
// reader on NumPy arrays and files, with the request's option tables as
// keywords. rotavg/__init__.py is the public face (Results, Result).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "analysis_call.hpp"
#include "array_input.hpp"
#include "groups.hpp"
#include "interruptible.hpp"
#include "markers.hpp"
#include "request_options.hpp"
#include "rotavg/core/io/read_memory.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/core/request/analysis_json.hpp"

namespace py = pybind11;
using namespace rotavg;

namespace {

// From this many samples (or with a bootstrap) the work runs on a worker
// thread and Ctrl-C is watched for every 20 ms; below it, between the reading
// and the methods.
constexpr std::size_t kWatchedSamples = 1 << 16;

// average() of an array (N,4), (N,3,3), (N,3) with optional weights.
py::dict average_array(const py::array& rotations, const py::object& weights,
                       const py::dict& options) {
  request::AnalysisRequest req;
  python::apply_options(req, options, python::kAllGroups);
  python::check_array_read_options(req.read);
  const python::ArrayInput in = python::array_input(rotations, weights);
  nlohmann::json doc;
  std::vector<std::string> warnings;
  python::run_interruptible(
      in.rows >= kWatchedSamples || req.confidence.bootstrap.has_value(),
      [&](const std::atomic<bool>& cancel, const std::function<void()>& checkpoint) {
        const request::Analysis a = request::analyse(req, python::read_array(in, req.read, cancel),
                                                     python::control_of(cancel, checkpoint));
        doc = request::analysis_to_json(req, a);
        warnings = a.input.warnings;
      });
  return python::document(doc, warnings);
}

// average() of a file, read as `rotavg average PATH` reads it.
py::dict average_path(const std::string& path, const py::dict& options) {
  request::AnalysisRequest req;
  req.path = path;
  python::apply_options(req, options, python::kAllGroups);
  request::method_ids(req.methods);
  nlohmann::json doc;
  std::vector<std::string> warnings;
  python::run_interruptible(
      true, [&](const std::atomic<bool>& cancel, const std::function<void()>& checkpoint) {
        const request::Analysis a = request::analyse(req, python::control_of(cancel, checkpoint));
        doc = request::analysis_to_json(req, a);
        warnings = a.input.warnings;
      });
  return python::document(doc, warnings);
}

// read(): the samples of a file as arrays.
py::tuple read_file(const std::string& path, const py::dict& options) {
  request::AnalysisRequest req;
  python::apply_options(req, options, {"read"});
  io::ReadResult input;
  python::run_interruptible(true,
                            [&](const std::atomic<bool>& cancel, const std::function<void()>&) {
                              io::ReadControl control;
                              control.cancel = &cancel;
                              input = io::read_rotations(path, req.read, control);
                            });
  return python::sample_arrays(input);
}

py::list method_catalog_list() {
  py::list out;
  for (const MethodInfo& m : method_catalog()) {
    py::dict d;
    d["id"] = m.id;
    d["name"] = m.name;
    d["equation"] = m.equation;
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_rotavg, m) {
  m.doc() = "rotavg's native part; use the rotavg package.";
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      py::object err = py::handle(input_error)(e.what());
      err.attr("file") = e.file;
      err.attr("line") = e.line;
      err.attr("column") = e.column;
      err.attr("message") = e.message;
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
  m.def("average_array", &average_array, py::arg("rotations"), py::arg("weights"),
        py::arg("options"));
  m.def("average_path", &average_path, py::arg("path"), py::arg("options"));
  m.def("read", &read_file, py::arg("path"), py::arg("options"));
  m.def("markers", &python::marker_fit, py::arg("path"), py::arg("options"));
  m.def("average_groups_path", &python::average_groups_path, py::arg("path"), py::arg("options"));
  m.def("average_groups_array", &python::average_groups_array, py::arg("rotations"),
        py::arg("weights"), py::arg("columns"), py::arg("keys"), py::arg("options"));
  m.def("option_entries", &python::option_entries);
  m.def("method_catalog", &method_catalog_list);
  m.attr("__version__") = ROTAVG_VERSION;
}
