#include "array_input.hpp"

#include <pybind11/stl.h>

#include "rotavg/core/io/input_error.hpp"

namespace py = pybind11;

namespace rotavg::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

py::array vector_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return std::move(out);
}

ArrayInput array_input(const py::array& rotations, const py::object& weights) {
  ArrayInput in;
  in.rotations = memory_array(rotations, "rotations");
  if (!weights.is_none()) {
    in.weights_array = float_array(weights, "weights");
    in.weights = memory_array(in.weights_array, "weights");
  }
  in.rows = rotations.ndim() > 0 ? std::size_t(rotations.shape(0)) : 0;
  return in;
}

io::ReadResult read_array(const ArrayInput& in, const io::ReadOptions& options,
                          const std::atomic<bool>& cancel) {
  io::ReadControl read;
  read.cancel = &cancel;
  io::ReadResult input = io::read_memory_rotations(in.rotations, "rotations", options, read);
  if (input.set.size() == 0) {
    std::string shape = "(";
    for (std::size_t i = 0; i < in.rotations.shape.size(); ++i)
      shape += (i ? ", " : "") + std::to_string(in.rotations.shape[i]);
    throw io::InputError("rotations", 0, 0,
                         "no rotations: the array has shape " + shape +
                             (in.rotations.shape.size() == 1 ? ",)" : ")"));
  }
  if (in.weights) {
    input.set.weights = io::read_memory_weights(*in.weights, input.set.size(), "weights");
    input.weights_column = "weights";
  }
  return input;
}

io::MemoryArray memory_array(const py::array& a, const std::string& name) {
  const py::dtype dt = a.dtype();
  if (dt.kind() != 'f' || (dt.itemsize() != 8 && dt.itemsize() != 4))
    throw io::InputError(name, 0, 0,
                         "dtype " + std::string(py::str(py::handle(dt))) + " of shape " +
                             shape_text(a) +
                             ": rotavg reads float64 or float32 arrays (convert with "
                             ".astype(float))");
  if (!py::cast<bool>(dt.attr("isnative")))
    throw io::InputError(
        name, 0, 0,
        "dtype " + std::string(py::str(py::handle(dt))) + ": not this machine's byte order");
  const bool c = (a.flags() & py::array::c_style) != 0;
  const bool f = (a.flags() & py::array::f_style) != 0;
  if (!c && !f)
    throw io::InputError(name, 0, 0, "shape " + shape_text(a) + ": not a contiguous array");
  if (a.ndim() == 0)
    throw io::InputError(name, 0, 0,
                         "a scalar: rotations are an array (N, 4), (N, 3, 3) or (N, 3)");
  io::MemoryArray m;
  m.data = a.data();
  for (py::ssize_t i = 0; i < a.ndim(); ++i) m.shape.push_back(std::size_t(a.shape(i)));
  m.item_size = std::size_t(dt.itemsize());
  m.fortran_order = !c;
  return m;
}

py::array float_array(const py::handle& value, const std::string& name) {
  py::module_ np = py::module_::import("numpy");
  py::array a = np.attr("ascontiguousarray")(value);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw io::InputError(
        name, 0, 0,
        "dtype " + std::string(py::str(py::handle(a.dtype()))) + ": weights are numbers");
  return np.attr("ascontiguousarray")(a, "float64");
}

void check_array_read_options(const io::ReadOptions& read) {
  const io::ReadOptions none;
  const auto refuse = [](const std::string& key) {
    throw py::type_error(key +
                         " names a column or array of a file: average(path, ...) reads files");
  };
  if (read.weights_column != none.weights_column) refuse("weights as a column name");
  if (read.label_column != none.label_column) refuse("label");
  if (read.time_column != none.time_column) refuse("time_column");
  if (read.variable != none.variable) refuse("variable");
  if (read.markers != none.markers) refuse("markers");
  if (read.group_by != none.group_by) refuse("group_by (use groups=)");
  if (read.group != none.group) refuse("group");
}

py::tuple sample_arrays(const io::ReadResult& input) {
  const RotationSet& set = input.set;
  py::array_t<double> q({py::ssize_t(set.size()), py::ssize_t(4)});
  double* d = q.mutable_data();
  for (const Quat& r : set.rotations) {
    *d++ = r.w();
    *d++ = r.x();
    *d++ = r.y();
    *d++ = r.z();
  }
  py::object weights = set.weighted() ? py::object(vector_array(set.weights)) : py::none();
  py::object times = set.times.empty() ? py::none() : py::object(vector_array(set.times));
  py::object labels = set.labels.empty() ? py::none() : py::object(py::cast(set.labels));
  return py::make_tuple(std::move(q), weights, times, labels);
}

}  // namespace rotavg::python
