// Writing rotation data sets as CSV in the formats the reader accepts (see
// /work/format-contract.md): a `# rotavg <version>` comment line, a header of
// canonical names, 17 significant digits, then `weight`, `time` (seconds, the
// shortest exact text) and `label` columns when the set has them. Read back, a written file gives
// the same rotations.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "rotavg/core/rotation_set.hpp"

namespace rotavg::io {

// "matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle" and the 24
// "euler-<seq>" (radians; SciPy's convention, e.g. "euler-ZYX" intrinsic).
std::vector<std::string> writable_formats();
bool is_writable_format(const std::string& format);

// `comment` (may be empty, may hold several lines) follows the version on the
// first comment line; further lines become comment lines of their own.
// Throws std::invalid_argument for an unknown format or weights/times/labels whose
// count differs from the rotations', std::runtime_error if the stream fails.
void write_rotations_csv(std::ostream& out, const RotationSet& set, const std::string& format,
                         const std::string& comment);

// Writes `path` through io::OutputFile (output_file.hpp): atomically for a
// file, through a symbolic link, in place for a FIFO or character device; an
// error never leaves a partial file. Throws io::OutputError (a
// std::runtime_error) naming the path when it cannot be written (and
// std::invalid_argument as above).
void write_rotations_file(const std::string& path, const RotationSet& set,
                          const std::string& format, const std::string& comment);

}  // namespace rotavg::io
