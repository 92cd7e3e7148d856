// The reading options of a data set (io::ReadOptions), one entry each.
#include <algorithm>
#include <cctype>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::request {
namespace {

using io::ReadOptions;
using Entry = Option<ReadOptions>;

Entry text(std::string key, std::string flag, std::string type_name, std::string help,
           std::string ReadOptions::*field) {  // "": the default
  return text_option<ReadOptions>(std::move(key), std::move(flag), std::move(type_name),
                                  std::move(help), field);
}

Entry flag(std::string key, std::string flag_name, std::string help, bool ReadOptions::*field) {
  return flag_option<ReadOptions>(std::move(key), std::move(flag_name), std::move(help), field);
}

// Only Euler sequences are case-sensitive (upper case intrinsic, lower extrinsic).
std::string normalised_format(const std::string& value) {
  const std::string low = lower_ascii(value);
  return low.rfind("euler-", 0) == 0 ? value : low;
}

Entry format_entry() {
  return value_option<ReadOptions>(
      "format", "--format", "FORMAT",
      "Rotation format: auto (from the header names, or 9 columns: matrix, 3: rotvec), matrix "
      "(r11..r33 row-major), quat-wxyz, quat-xyzw, rotvec, axis-angle (ax,ay,az,angle), "
      "euler-<seq> (12 sequences; upper case euler-ZYX intrinsic, lower case euler-zyx "
      "extrinsic)",
      [](const ReadOptions& o) { return o.format; },
      [](ReadOptions& o, const std::string& v) {
        const std::string value = normalised_format(v);
        static const std::vector<std::string> formats = io::supported_formats();
        if (std::find(formats.begin(), formats.end(), value) == formats.end())
          throw std::invalid_argument("--format: unknown format '" + value +
                                      "' (auto, matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle "
                                      "or euler-<seq> such as euler-ZYX or euler-zyx)");
        o.format = value;
      });
}

Entry reference_entry() {
  return value_option<ReadOptions>(
      "marker_reference", "--marker-reference", "SHAPE",
      "Marker files: the reference shape of the fit, mean (generalised Procrustes: the mean "
      "shape in the mean pose, so rotations are relative to the capture's mean pose) or first "
      "(the first frame that sees every marker, in its pose)",
      [](const ReadOptions& o) { return o.reference; },
      [](ReadOptions& o, const std::string& v) {
        if (v != "mean" && v != "first")
          throw std::invalid_argument("--marker-reference " + v + ": mean or first");
        o.reference = v;
      });
}

OptionTable<ReadOptions> make_table() {
  return {
      format_entry(),
      flag("degrees", "--degrees",
           "Angles (euler-*, axis-angle, rotvec) are in degrees, not radians",
           &ReadOptions::degrees),
      text("weights", "--weights", "COL",
           "Column of non-negative sample weights: a header name or a 1-based number (default: "
           "a column named weight or weights; none: unweighted); in a .mat or .npz the name of a "
           "weight vector; of a marker file: fit (1/RMS^2 of each frame's rigid fit, an RMS "
           "below the median counted as the median) or none",
           &ReadOptions::weights_column),
      text("label", "--label", "COL",
           "Column of sample labels or times (default: a column named label or time); in a .mat "
           "or .npz the name of a vector of times",
           &ReadOptions::label_column),
      text("time_column", "--time-column", "COL",
           "Column of each sample's time in seconds, for --time: a header name or a 1-based "
           "number (default: a column named time or t; else frame, frame numbers; none: no "
           "times, --time then uses the row index); a marker file has its frame times",
           &ReadOptions::time_column),
      text("variable", "--variable", "NAME",
           "The .mat variable or .npz entry that holds the rotations (default: the only one "
           "shaped 3x3xN, Nx3x3, Nx4, Nx3 or Nx9)",
           &ReadOptions::variable),
      flag("orthonormalize", "--orthonormalize",
           "Project matrices that are not orthonormal (beyond 1e-6) onto the nearest rotation "
           "instead of rejecting them",
           &ReadOptions::orthonormalize),
      text("markers", "--markers", "M1,M2,...",
           "Marker files: the markers of the rigid cluster, M1,M2,... (at least 3; default: "
           "every marker of the file)",
           &ReadOptions::markers),
      reference_entry(),
      text("columns", "--columns", "C1,C2,...",
           "Text tables: the rotation columns in the format's order, header names or 1-based "
           "numbers (e.g. --columns Q1,Q2,Q3,Q4 --format quat-wxyz); every other column can then "
           "be a weight, label, time or group column",
           &ReadOptions::columns),
      flag("drop_missing", "--drop-missing",
           "Text tables: drop rows with an empty, NA, NaN or nan cell in a rotation or weight "
           "column (counted, the first lines named) instead of refusing the file",
           &ReadOptions::drop_missing),
      flag("skip_invalid", "--skip-invalid",
           "Text tables: drop rows that are not rotations (a matrix with det <= 0 or far from "
           "orthonormal, a zero or non-unit quaternion, ...) instead of refusing the file",
           &ReadOptions::skip_invalid),
      text("group_by", "--group-by", "COL[,COL...]",
           "Text tables: the columns whose cells (as written) make a row's group; average gives "
           "one result per group, in the order of first appearance, the selection applied "
           "within each",
           &ReadOptions::group_by),
      text("group", "--group", "COL=VALUE[,...]",
           "Text tables: only the rows whose cells in these columns are these values (one group)",
           &ReadOptions::group),
      text("relative_to", "--relative-to", "M1,M2,M3",
           "Marker files: a second (parent) cluster; each frame's rotation is then the "
           "cluster's in the parent's frame, R_parent^T R_child (the knee as thigh -> shank: "
           "--markers the shank, --relative-to the thigh), relative to the joint's mean or "
           "first pose",
           &ReadOptions::relative_to),
      flag("allow_nonrigid", "--allow-nonrigid",
           "Marker files: fit a cluster even when it is not rigid (median fit RMS above 5% of "
           "its RMS radius, as a whole body); every result then carries a caveat",
           &ReadOptions::allow_nonrigid),
  };
}

}  // namespace

const OptionTable<ReadOptions>& read_option_table() {
  static const OptionTable<ReadOptions> table = make_table();
  return table;
}

}  // namespace rotavg::request
