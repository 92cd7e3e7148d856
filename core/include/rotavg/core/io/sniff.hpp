// What a file holds, told from its first bytes: the one place that knows the
// magic of every kind of file rotavg reads (the reader, the stream reader's
// raw-or-checked choice, marker detection and the CLI's MAT-file twin ask it).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rotavg::io {

enum class FileKind {
  text,        // none of the below: read as a table of numbers
  npy,         // NumPy .npy: "\x93NUMPY"
  npz,         // ZIP archive (.npz): "PK\3\4", or an empty one's "PK\5\6"
  mat,         // MAT-file v5 or v7.3: "MATLAB" and the byte order mark "IM"/"MI" at 126
  hdf5,        // HDF5 without a MAT-file header
  c3d,         // C3D: key byte 0x50, and a .c3d name or the processor type 84-86
  trc,         // TRC: first line "PathFileType"
  marker_csv,  // CSV whose first content line is a header of marker triples
};

// Enough bytes for every decision: a C3D's parameter block may start as far
// as 254 blocks of 512 bytes in. Fewer (a short file) are fine.
inline constexpr std::size_t kSniffBytes = 256 * 512 + 4;
// A MAT-file's header, all that tells one.
inline constexpr std::size_t kMatHeaderBytes = 128;

// `first_bytes` is the start of the file (up to kSniffBytes of it);
// `path_for_extension_hints` only lets a .c3d name skip the processor check.
FileKind sniff(std::string_view first_bytes, const std::string& path_for_extension_hints = "");

// How many first bytes sniff() wants before it can tell a binary kind from
// text (at most kSniffBytes); 0: these bytes are no binary kind's start.
std::size_t sniff_bytes_needed(std::string_view first_bytes);

// NumPy arrays and MAT-files, which io::list_arrays lists.
bool is_array(FileKind kind);
// Marker trajectories (C3D, TRC, marker CSV).
bool is_markers(FileKind kind);
// Binary kinds: read whole and raw from a pipe, never checked as text lines.
bool is_binary(FileKind kind);

}  // namespace rotavg::io
