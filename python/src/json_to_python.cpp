#include "json_to_python.hpp"

namespace py = pybind11;

namespace rotavg::python {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      // File names need not be UTF-8: replace invalid bytes, as the CLI's dump does.
      return py::reinterpret_steal<py::object>(PyUnicode_DecodeUTF8(
          j.get_ref<const std::string&>().data(),
          static_cast<Py_ssize_t>(j.get_ref<const std::string&>().size()), "replace"));
    case nlohmann::json::value_t::array: {
      py::list list(j.size());
      std::size_t i = 0;
      for (const nlohmann::json& e : j) list[i++] = to_python(e);
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (auto it = j.begin(); it != j.end(); ++it) dict[py::str(it.key())] = to_python(*it);
      return std::move(dict);
    }
    default:
      return py::none();
  }
}

}  // namespace rotavg::python
