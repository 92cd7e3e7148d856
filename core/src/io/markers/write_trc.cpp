// A TRC writer (OpenSim's marker text format): the three header lines, the
// marker names, X1 Y1 Z1 ..., then one tab-separated row per frame with empty
// cells for gaps.
#include <cstdio>
#include <string>

#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io {
namespace {}  // namespace

std::string trc_text(const MarkerTrajectories& data, const std::string& file_name) {
  const std::size_t m = data.markers();
  const std::string rate = significant(data.rate_hz > 0 ? data.rate_hz : 1.0, 10);
  const std::string frames = std::to_string(data.frames);
  std::string out = "PathFileType\t4\t(X/Y/Z)\t" + file_name + "\n";
  out +=
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n";
  out += rate + "\t" + rate + "\t" + frames + "\t" + std::to_string(m) + "\tmm\t" + rate + "\t1\t" +
         frames + "\n";
  out += "Frame#\tTime";
  for (const std::string& l : data.labels) out += "\t" + l + "\t\t";
  out += "\n\t";
  for (std::size_t k = 1; k <= m; ++k) {
    const std::string n = std::to_string(k);
    out += "\tX" + n + "\tY" + n + "\tZ" + n;
  }
  out += "\n\n";
  out.reserve(out.size() + data.frames * (16 + m * 30));
  for (std::size_t f = 0; f < data.frames; ++f) {
    out += std::to_string(f + 1) + "\t" + significant(f < data.time.size() ? data.time[f] : 0.0, 9);
    for (std::size_t k = 0; k < m; ++k) {
      if (!data.seen(f, k)) {
        out += "\t\t\t";
        continue;
      }
      const Vec3& p = data.at(f, k);
      for (int j = 0; j < 3; ++j) out += "\t" + fixed(p[j], 6);
    }
    out += "\n";
  }
  return out;
}

}  // namespace rotavg::io
