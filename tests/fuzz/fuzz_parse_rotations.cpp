// libFuzzer entry: any bytes, with reading options chosen by the first byte,
// must give unit rotations or an InputError, nothing else.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rotavg/core/io/read_rotations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kFormats[] = {"auto",   "matrix",     "quat-wxyz", "quat-xyzw",
                                         "rotvec", "axis-angle", "euler-ZYX", "euler-xzx"};
  const std::uint8_t pick = data[0];
  rotavg::io::ReadOptions options;
  options.format = kFormats[pick & 7];
  options.degrees = pick & 8;
  options.orthonormalize = pick & 16;
  if (pick & 32) options.weights_column = (pick & 64) ? "weight" : "1";
  if (pick & 128) options.label_column = "label";
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const rotavg::io::ReadResult r = rotavg::io::parse_rotations(text, "fuzz", options);
    if (r.set.size() == 0) std::abort();  // empty input is an error, not a result
    for (const auto& q : r.set.rotations) {
      if (!(std::abs(q.norm() - 1.0) < 1e-9)) std::abort();
    }
    if (r.set.weighted() && r.set.weights.size() != r.set.size()) std::abort();
    for (double w : r.set.weights) {
      if (!(w >= 0.0) || !std::isfinite(w)) std::abort();
    }
    if (!r.set.labels.empty() && r.set.labels.size() != r.set.size()) std::abort();
  } catch (const rotavg::io::InputError&) {
    // Bad input, reported: fine.
  }
  return 0;
}
