// Entry points of the reader: a data set file's kind from its first bytes,
// then the array, marker or text reader.
#include "rotavg/core/io/read_rotations.hpp"

#include <algorithm>
#include <memory>
#include <optional>

#include "io/arrays/array_shape.hpp"
#include "io/arrays/read_mat.hpp"
#include "io/arrays/read_npy.hpp"
#include "io/markers/read_marker_set.hpp"
#include "io/output/temporary_copy.hpp"
#include "io/read_input.hpp"
#include "io/read_monitor.hpp"
#include "io/text/read_table.hpp"
#include "rotavg/core/io/rotation_format.hpp"
#include "rotavg/core/io/sniff.hpp"

namespace rotavg::io {
namespace {

FileKind sniff_input(const detail::Input& input, const std::string& hint) {
  std::string scratch;
  return sniff(input.peek(0, std::min(input.size(), kSniffBytes), scratch), hint);
}

// libmatio reads a MAT-file from `path`, or from a private copy when the bytes
// are in memory (`path` empty, or `streamed` from a pipe).
template <class Read>
auto with_mat_path(const detail::Input& input, const std::string& path, bool streamed,
                   const std::string& name, Read read) {
  if (path.empty() || streamed) {
    std::string bytes_scratch;
    const detail::TemporaryCopy copy(input.peek(0, input.size(), bytes_scratch), name);
    return read(copy.path());
  }
  // Standard input here is a regular file: libmatio opens it anew.
  return read(path == "-" ? "/dev/stdin" : path);
}

// By the first bytes, whatever the name: arrays (.npy, .npz, .mat), then
// marker trajectories (C3D, TRC, marker CSV, fitted into rotations), then
// text. `path` is empty for text in memory.
ReadResult read_any(detail::Input& input, const std::string& path, bool streamed,
                    const std::string& name, const ReadOptions& options, detail::Monitor* monitor) {
  const FileKind kind = sniff_input(input, path.empty() ? name : path);
  switch (kind) {
    case FileKind::npy:
      return detail::read_npy(input, name, options, monitor);
    case FileKind::npz:
      return detail::read_npz(input, name, options, monitor);
    case FileKind::mat:
      return with_mat_path(input, path, streamed, name, [&](const std::string& mat_path) {
        return detail::read_mat(mat_path, name, options, monitor);
      });
    case FileKind::hdf5:
      throw InputError(name, 0, 0,
                       "an HDF5 file without a MAT-file header: rotavg reads HDF5 as MAT-files "
                       "v7.3 (MATLAB's save -v7.3), which start with a 128-byte text header");
    default:
      break;
  }
  if (!options.variable.empty()) {
    throw InputError(name, 0, 0,
                     "--variable " + options.variable +
                         ": a text file has no variables (it names an array of a .mat or .npz)");
  }
  if (is_markers(kind)) return detail::read_marker_set(input, kind, name, options, monitor);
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
  std::vector<detail::ArrayEntry> entries;
  switch (sniff_input(input, path)) {
    case FileKind::npy:
      entries.push_back(detail::npy_entry(input, name));
      break;
    case FileKind::npz:
      entries = detail::npz_entries(input, name);
      break;
    case FileKind::mat:
      entries = with_mat_path(input, path, opened.streamed, name, [&](const std::string& mat_path) {
        return detail::mat_entries(mat_path, name);
      });
      break;
    default:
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

std::vector<std::string> supported_formats() { return rotation_format_names(); }

}  // namespace rotavg::io
