#include "rotavg/core/io/read_memory.hpp"

#include <memory>
#include <string_view>

#include "io/arrays/array_rotations.hpp"
#include "io/read_input.hpp"
#include "io/read_monitor.hpp"

namespace rotavg::io {
namespace {

// The bytes of `m` as an Input (no copy) and the array over them.
struct MemoryArrayInput {
  MemoryArrayInput(const MemoryArray& m, const std::string& what, const std::string& name) {
    const std::size_t n = detail::element_count(m.shape);
    if (n == 0 && !m.shape.empty()) {
      bool zero = false;
      for (std::size_t d : m.shape) zero = zero || d == 0;
      if (!zero) throw InputError(name, 0, 0, what + " is too large");
    }
    if (m.item_size != 4 && m.item_size != 8)
      throw InputError(name, 0, 0,
                       what + ": elements of " + std::to_string(m.item_size) +
                           " bytes: float64 or float32 only");
    input = detail::memory_input(
        std::string_view(n == 0 ? "" : static_cast<const char*>(m.data), n * m.item_size));
    info.shape = m.shape;
    info.item_size = m.item_size;
    info.fortran_order = m.fortran_order;
    info.bytes = input.get();
    info.name = what;
  }
  std::unique_ptr<detail::Input> input;
  detail::ArrayInfo info;
};

}  // namespace

ReadResult read_memory_rotations(const MemoryArray& rotations, const std::string& name,
                                 const ReadOptions& options, const ReadControl& control) {
  const MemoryArrayInput in(rotations, "array", name);
  detail::Monitor monitor(control);
  detail::Warnings warnings;
  ReadResult result =
      detail::read_array_rotations(in.info, name, "array", options, warnings, &monitor);
  result.warnings = warnings.format(name);
  result.path = name;
  monitor.finish();
  return result;
}

std::vector<double> read_memory_weights(const MemoryArray& weights, std::size_t samples,
                                        const std::string& name) {
  const MemoryArrayInput in(weights, "array", name);
  return detail::read_array_weights(in.info, samples, name);
}

}  // namespace rotavg::io
