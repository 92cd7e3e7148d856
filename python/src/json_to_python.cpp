#include "json_to_python.hpp"

namespace py = pybind11;

namespace rotavg::python {
namespace {

// A str of UTF-8 bytes; file names need not be UTF-8: invalid bytes are
// replaced, as the CLI's dump does.
PyObject* text(const std::string& s) {
  return PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
}

// A new reference (nullptr with a Python error set), through the C API: the
// document of a 3-row call is converted in a few microseconds.
PyObject* convert(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      Py_RETURN_NONE;
    case nlohmann::json::value_t::boolean:
      return PyBool_FromLong(j.get<bool>() ? 1 : 0);
    case nlohmann::json::value_t::number_integer:
      return PyLong_FromLongLong(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return PyLong_FromUnsignedLongLong(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return PyFloat_FromDouble(j.get<double>());
    case nlohmann::json::value_t::string:
      return text(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      PyObject* list = PyList_New(static_cast<Py_ssize_t>(j.size()));
      if (list == nullptr) return nullptr;
      Py_ssize_t i = 0;
      for (const nlohmann::json& e : j) {
        PyObject* item = convert(e);
        if (item == nullptr) {
          Py_DECREF(list);
          return nullptr;
        }
        PyList_SET_ITEM(list, i++, item);  // steals the reference
      }
      return list;
    }
    case nlohmann::json::value_t::object: {
      PyObject* dict = PyDict_New();
      if (dict == nullptr) return nullptr;
      for (auto it = j.begin(); it != j.end(); ++it) {
        PyObject* key = text(it.key());
        PyObject* value = key != nullptr ? convert(*it) : nullptr;
        const int failed = value == nullptr || PyDict_SetItem(dict, key, value) != 0;
        Py_XDECREF(key);
        Py_XDECREF(value);
        if (failed) {
          Py_DECREF(dict);
          return nullptr;
        }
      }
      return dict;
    }
    default:
      Py_RETURN_NONE;
  }
}

}  // namespace

py::object to_python(const nlohmann::json& j) {
  PyObject* out = convert(j);
  if (out == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(out);
}

}  // namespace rotavg::python
