// The real captures of ../shared/data/capture (README there: sources,
// licences, what is odd in each) and their copies in tests/data/capture:
// each file's size as that README states it, and where to find the files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace capture {

struct CaptureFile {
  std::string name;
  std::size_t points, frames;  // as the capture README's table gives them
};

// The README's table, in its order.
inline const std::vector<CaptureFile>& table() {
  static const std::vector<CaptureFile> files = {
      {"Eb015pi.c3d", 26, 450},
      {"Eb015pr.c3d", 26, 450},
      {"Eb015si.c3d", 26, 450},
      {"Eb015sr.c3d", 26, 450},
      {"Eb015vi.c3d", 26, 450},
      {"Eb015vr.c3d", 26, 450},
      {"btk_Gait_MotionAnalysis_DEC.c3d", 33, 487},
      {"btk_gait-bilateral-1997-kistlerx1_Codamotion.c3d", 24, 512},
      {"btk_mocap36_OptiTrack.c3d", 36, 1380},
      {"btk_parameterOverflow_ViconWorkstation_DEC.c3d", 142, 101},
      {"ezc3d_Optotrak.c3d", 54, 29},
      {"ezc3d_Qualisys.c3d", 55, 340},
      {"ezc3d_Vicon.c3d", 51, 580},
      {"opensim_jogging_ViconNexus_277points.c3d", 277, 406},
      {"opensim_sideCutting_MotionAnalysisCortex.c3d", 33, 115},
      {"opensim_walking2_ViconNexus.c3d", 44, 1249},
      {"opensim-models_subject01_walk1.trc", 41, 151},
      {"opensim-models_Rajagopal_motion_capture_walk.trc", 41, 238},
      {"opensim-core_dataWithBlanksForMissingMarkers.trc", 40, 464},
      {"opensim-core_dataWithEformat.trc", 14, 5},
      {"opensim-core_dataWithNaNsOfDifferentCases.trc", 14, 5},
  };
  return files;
}

// The shared folder (CMake cache variable ROTAVG_CAPTURE_DATA); empty when it
// was absent at configure time (then only the copies are tested, and CMake
// said so).
inline std::filesystem::path shared_dir() { return ROTAVG_CAPTURE_DIR; }
inline std::filesystem::path copies_dir() { return ROTAVG_CAPTURE_COPIES; }

// Where `name` is: the shared folder if configured, else the copy (or empty).
inline std::filesystem::path find(const std::string& name) {
  if (!shared_dir().empty() && std::filesystem::exists(shared_dir() / name))
    return shared_dir() / name;
  if (std::filesystem::exists(copies_dir() / name)) return copies_dir() / name;
  return {};
}

// Every capture file present (the table's files found in either folder).
// Fails the calling test when the shared folder was configured and is gone.
inline std::vector<CaptureFile> present() {
  if (!shared_dir().empty()) {
    EXPECT_TRUE(std::filesystem::is_directory(shared_dir()))
        << "the capture folder " << shared_dir() << " (ROTAVG_CAPTURE_DATA) is gone";
  }
  std::vector<CaptureFile> out;
  for (const CaptureFile& f : table())
    if (!find(f.name).empty()) out.push_back(f);
  return out;
}

}  // namespace capture
