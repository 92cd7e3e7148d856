// Writing marker trajectories: C3D (c3d.org's format description; any of the
// three processor formats, float or scaled 16-bit integer storage) and TRC
// (OpenSim's marker text). What the readers (read_markers.hpp) read back.
#pragma once

#include <string>

#include "rotavg/core/markers.hpp"

namespace rotavg::io {

struct C3dWriteOptions {
  enum class Processor { intel, dec, mips } processor = Processor::intel;
  bool floats = true;       // false: 16-bit integers times `scale`
  double scale_mm = 0.05;   // mm per integer step (integer storage)
  int parameter_block = 2;  // 1-based block of the parameter section (>= 2)
  // Over 65535 frames: the count as POINT:FRAMES float, as TRIAL
  // ACTUAL_START_FIELD/ACTUAL_END_FIELD (Vicon) or as POINT:LONG_FRAMES (C-Motion).
  enum class LongFrames {
    point_frames_float,
    trial_fields,
    long_frames
  } long_frames = LongFrames::trial_fields;
};

// The bytes of a C3D file. Throws std::invalid_argument when a coordinate
// does not fit the integer storage or there are more than 65535 markers.
std::string c3d_bytes(const MarkerTrajectories& data, const C3dWriteOptions& options = {});

// The text of a TRC file (tab-separated, Units mm); `file_name` goes on its first line.
std::string trc_text(const MarkerTrajectories& data, const std::string& file_name);

}  // namespace rotavg::io
