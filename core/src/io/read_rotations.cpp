// Entry points of the reader: a data set file's kind from its first bytes,
// then the array, marker or text reader.
#include "rotavg/core/io/read_rotations.hpp"

#include <memory>
#include <optional>

#include "io/arrays/array_shape.hpp"
#include "io/arrays/read_mat.hpp"
#include "io/arrays/read_npy.hpp"
#include "io/binary_magic.hpp"
#include "io/markers/read_marker_set.hpp"
#include "io/output/temporary_copy.hpp"
#include "io/read_input.hpp"
#include "io/read_monitor.hpp"
#include "io/text/read_format.hpp"
#include "io/text/read_table.hpp"

namespace rotavg::io {
namespace {

// A NumPy or MAT-file by its first bytes, whatever its name; nullopt for text.
// MAT-files are read by libmatio from `path`, or from a private copy when the
// bytes are in memory (`path` empty, or `streamed` from a pipe).
std::optional<ReadResult> read_array_input(const detail::Input& input, const std::string& path,
                                           bool streamed, const std::string& name,
                                           const ReadOptions& options, detail::Monitor* monitor) {
  std::string scratch;
  const std::string_view head = input.peek(0, 128, scratch);
  if (detail::is_npy(head)) return detail::read_npy(input, name, options, monitor);
  if (detail::is_npz(head)) return detail::read_npz(input, name, options, monitor);
  if (detail::is_mat(head)) {
    if (path.empty() || streamed) {
      std::string bytes_scratch;
      const detail::TemporaryCopy copy(input.peek(0, input.size(), bytes_scratch), name);
      return detail::read_mat(copy.path(), name, options, monitor);
    }
    // Standard input here is a regular file: libmatio opens it anew.
    return detail::read_mat(path == "-" ? "/dev/stdin" : path, name, options, monitor);
  }
  if (detail::is_hdf5(head)) {
    throw InputError(name, 0, 0,
                     "an HDF5 file without a MAT-file header: rotavg reads HDF5 as MAT-files "
                     "v7.3 (MATLAB's save -v7.3), which start with a 128-byte text header");
  }
  if (!options.variable.empty()) {
    throw InputError(name, 0, 0,
                     "--variable " + options.variable +
                         ": a text file has no variables (it names an array of a .mat or .npz)");
  }
  return std::nullopt;
}

// Arrays (.npy, .npz, .mat: their first bytes), then marker trajectories
// (C3D, TRC, marker CSV, fitted into rotations), then text. `path` is empty
// for text in memory.
ReadResult read_any(detail::Input& input, const std::string& path, bool streamed,
                    const std::string& name, const ReadOptions& options, detail::Monitor* monitor) {
  if (std::optional<ReadResult> arrays =
          read_array_input(input, path, streamed, name, options, monitor))
    return std::move(*arrays);
  if (std::optional<ReadResult> markers =
          detail::read_marker_set(input, path.empty() ? name : path, name, options, monitor))
    return std::move(*markers);
  return detail::read_table(input, name, options, monitor);
}

}  // namespace

ReadResult parse_rotations(std::string_view text, const std::string& name,
                           const ReadOptions& options) {
  const std::unique_ptr<detail::Input> input = detail::memory_input(text);
  ReadResult r = read_any(*input, "", false, name, options, nullptr);
  r.path = name;
  return r;
}

ReadResult read_rotations(const std::string& path, const ReadOptions& options,
                          const ReadControl& control) {
  const std::string name = path == "-" ? "<stdin>" : path;
  detail::Monitor monitor(control);
  monitor.check();
  detail::OpenedInput opened = detail::open_input(path, name, &monitor);
  if (opened.problem) {
    // A stream that turned bad: a problem in the lines before it comes first.
    const detail::Diag& p = *opened.problem;
    try {
      detail::read_table(*opened.input, name, options, &monitor);
    } catch (const InputError& e) {
      if (e.line > 0 && e.line < p.line) throw;
    }
    throw InputError(name, p.line, p.column, p.message);
  }
  ReadResult r = read_any(*opened.input, path, opened.streamed, name, options, &monitor);
  monitor.finish();
  r.path = path;
  return r;
}

std::optional<std::vector<ArrayVariable>> list_arrays(const std::string& path) {
  const std::string name = path == "-" ? "<stdin>" : path;
  const detail::OpenedInput opened = detail::open_input(path, name, nullptr);
  const detail::Input& input = *opened.input;
  std::string scratch;
  const std::string_view head = input.peek(0, 128, scratch);
  std::vector<detail::ArrayEntry> entries;
  if (detail::is_npy(head)) {
    entries.push_back(detail::npy_entry(input, name));
  } else if (detail::is_npz(head)) {
    entries = detail::npz_entries(input, name);
  } else if (detail::is_mat(head)) {
    if (opened.streamed) {
      std::string bytes_scratch;
      const detail::TemporaryCopy copy(input.peek(0, input.size(), bytes_scratch), name);
      entries = detail::mat_entries(copy.path(), name);
    } else {
      entries = detail::mat_entries(path == "-" ? "/dev/stdin" : path, name);
    }
  } else {
    return std::nullopt;
  }
  std::vector<ArrayVariable> out;
  for (const detail::ArrayEntry& e : entries) {
    ArrayVariable v;
    v.name = e.name;
    v.shape = e.shape;
    v.shape_text = detail::shape_text(e.shape);
    v.refusal = e.refusal;
    v.reads_as = array_reads_as(e.shape);
    v.rotations = detail::rotation_shape(e.shape);
    v.vector = v.reads_as == "vector";
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<std::string> supported_formats() { return detail::format_names(); }

}  // namespace rotavg::io
