// Reading rotation data sets: CSV, TSV or whitespace-separated text with `#`
// comments and an optional header; NumPy .npy/.npz and MATLAB .mat (v5, v7.3)
// arrays, told apart by their first bytes; and marker trajectories (C3D, TRC,
// marker CSV), fitted frame by frame (see the README's "File formats").
// Formats: matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle, euler-<seq>.
// Every problem with the input is an InputError naming file, line and column
// (arrays: the array, the element and its byte offset).
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/cancelled.hpp"
#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/io/row_groups.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg::io {

struct ReadOptions {
  std::string format = "auto";  // or one of supported_formats()
  bool degrees = false;         // angles of euler-*, axis-angle and rotvec in degrees
  // Header name or 1-based column number; empty: a column named `weight` or
  // `weights` if the header has one; "none": unweighted whatever the file holds.
  // In a MAT-file or an .npz: the name of a vector of weights (default `weight`/`weights`).
  std::string weights_column;
  std::string label_column;  // header name or 1-based number; empty: `label`/`time` if named
  // Text files: the column of each sample's time (RotationSet::times), a header
  // name or 1-based number; empty: a column named `time` or `t` (seconds), else
  // `frame` (frame numbers); "none": no times (consumers use the index).
  // Marker files always have their frame times; "none" drops them.
  std::string time_column;
  // The MAT-file variable or .npz entry of the rotations; empty: the only one
  // of a rotation shape (3x3xN, Nx3x3, Nx4, Nx3, Nx9).
  std::string variable;
  bool orthonormalize = false;  // project non-orthonormal matrices onto the nearest rotation
  // Marker files (C3D, TRC, marker CSV: read_markers.hpp) become one rotation
  // per frame by a rigid fit (markers.hpp); `weights_column` is then "fit"
  // (1 / RMS^2 of each frame's fit), "none" or empty (unweighted).
  std::string markers;             // the cluster, "M1,M2,..."; empty: every marker
  std::string reference = "mean";  // "mean" (generalised Procrustes) or "first"
  // Text tables (row_groups.hpp): the rotation columns, "C1,C2,..." (header
  // names or 1-based numbers, in the format's order); empty: found by name or position.
  std::string columns;
  bool drop_missing = false;  // drop rows with an empty/NA/NaN rotation or weight cell
  bool skip_invalid = false;  // drop rows that are not rotations (det <= 0, zero quaternion, ...)
  std::string group_by;       // "COL[,COL...]": each row's key (ReadResult::groups)
  std::string group;          // "COL=VALUE[,COL=VALUE...]": only the rows of that group
  // A cluster whose fit RMS is a large fraction of its size (markers_rigidity.hpp)
  // is refused unless this is set; then every result carries a caveat.
  bool allow_nonrigid = false;
  // A second cluster "M1,M2,M3": the rotations are then the cluster's in its
  // frame, per frame R_parent^T R_child (markers.hpp, relative_fit).
  std::string relative_to;
};

// Watching a read from another thread (the GUI's loading thread and its
// Cancel button). Both members are optional.
struct ReadControl {
  // The fraction of the input read so far, in [0, 1]; called now and then,
  // only on the thread that called read_rotations. A pipe's size is unknown:
  // it gets 0 until the end.
  std::function<void(double)> progress;
  // Once true (set from any thread), read_rotations stops within a block of
  // the input, or within 0.1 s of waiting on a pipe, and throws ReadCancelled.
  const std::atomic<bool>* cancel = nullptr;
};

// The read was cancelled through ReadControl::cancel. Not an InputError.
using ReadCancelled = rotavg::Cancelled;

struct ReadResult {
  RotationSet set;
  std::string path;  // as given ("-" for stdin)
  // The format used, e.g. "quat-wxyz" (never "auto"); for arrays the container
  // first, e.g. "npy matrix", "mat v7.3 quat-wxyz (variable q)".
  std::string format;
  std::string weights_column;       // the weights' header name or "column N"; empty: unweighted
  std::vector<std::string> header;  // the header's column names as written; empty: none
  // Where set.times came from: a header name, "column N" or "frame times" (a
  // marker file); empty: no times.
  std::string time_column;
  // "s", or "frame" when the times are frame numbers (a `frame` column: no
  // frame rate is known, so times = frame number).
  std::string time_unit;
  std::vector<std::string> warnings;  // "FILE:LINE:COLUMN: ..."; many collapse into a count
  // Of a marker file only (format "markers-c3d", "markers-trc" or "markers-csv"):
  struct MarkerSummary {
    std::vector<std::string> markers;  // the cluster fitted
    std::size_t frames = 0;            // frames in the file
    std::size_t dropped = 0;           // frames with < 3 seen, non-collinear markers
    std::vector<double> rms_mm;        // each kept frame's fit RMS, mm
    std::vector<double> time;          // each kept frame's time, s
    bool reference_first = false;      // relative to the first complete frame, not the mean pose
    std::vector<std::string> parent;   // --relative-to: the parent cluster; empty: none
    double rigidity = 0.0;             // median fit RMS / the cluster's RMS radius (worst)
    std::string nonrigid;  // the rigidity caveats: a cluster let through (--allow-nonrigid),
                           // too few frames to tell (kRigidityMinFrames)
  };
  std::optional<MarkerSummary> markers;
  DroppedRows dropped;              // rows --drop-missing / --skip-invalid left out
  std::optional<RowGroups> groups;  // with --group-by: the key of every sample
};

// Reads a file; "-" reads standard input. Throws InputError (ReadCancelled
// when `control` cancels). This is the one reader: the command line, the GUI
// and the tests all load data sets through it.
ReadResult read_rotations(const std::string& path, const ReadOptions& options = {},
                          const ReadControl& control = {});
// Parses text already in memory; `name` stands for the file in messages.
ReadResult parse_rotations(std::string_view text, const std::string& name,
                           const ReadOptions& options = {});

// One named array of a MAT-file or .npz (or a .npy's one array, "array").
struct ArrayVariable {
  std::string name;  // as --variable, --weights and --label take it
  std::vector<std::size_t> shape;
  std::string shape_text;  // "100x4"
  // What its shape would be read as: "matrices", "matrices (row-major)",
  // "quaternions or axis-angle" (--format gives which and the order),
  // "rotation vectors or Euler angles"; "vector" (one value per row: weights,
  // labels or times); "" for any other shape.
  std::string reads_as;
  bool rotations = false;  // a shape that can hold rotations (reads_as one of the first four)
  bool vector = false;     // N or Nx1 or 1xN
  std::string refusal;     // why its values cannot be read ("complex", "a struct"); empty: they can
};

// The arrays of the MAT-file, .npz or .npy at `path` ("-": standard input), in
// file order; nullopt for any other file. Throws InputError as read_rotations
// does for an unreadable one.
std::optional<std::vector<ArrayVariable>> list_arrays(const std::string& path);
// What an array of this shape would be read as (ArrayVariable::reads_as).
std::string array_reads_as(const std::vector<std::size_t>& shape);

// "auto", "matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", then the
// 24 Euler formats (12 intrinsic "euler-XYZ"..., 12 extrinsic "euler-xyz"...).
std::vector<std::string> supported_formats();

}  // namespace rotavg::io
