// Reading marker trajectories: C3D (binary, c3d.org's format description),
// TRC (OpenSim's marker text) and CSV of marker columns (NAME_x, NAME_y,
// NAME_z or NAME:X, ... plus a time column). Coordinates come out in mm
// whatever the file's unit. Every problem is an InputError naming the file
// and the byte offset, line or parameter.
#pragma once

#include <string>
#include <string_view>

#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/markers.hpp"

namespace rotavg::io {

enum class MarkerFormat { none, c3d, trc, csv };

// What `bytes` (the start of a file, at least its first line or 512 bytes) hold:
// C3D by its key byte 0x50 and a .c3d name or parameter pointer, TRC by its
// "PathFileType" first line, marker CSV by a header of NAME_x/NAME_y/NAME_z or
// NAME:X/NAME:Y/NAME:Z triples; none for anything else.
MarkerFormat detect_marker_format(const std::string& path, std::string_view start);

// Parses a whole file already in memory; `name` stands for it in messages.
MarkerTrajectories parse_markers(std::string_view bytes, const std::string& name,
                                 MarkerFormat format);
MarkerTrajectories parse_c3d(std::string_view bytes, const std::string& name);
MarkerTrajectories parse_trc(std::string_view text, const std::string& name);
MarkerTrajectories parse_marker_csv(std::string_view text, const std::string& name);

// Reads and parses `path` (a file; the format from detect_marker_format).
MarkerTrajectories read_markers(const std::string& path);

}  // namespace rotavg::io
