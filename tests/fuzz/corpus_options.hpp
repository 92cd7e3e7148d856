// How a fuzz input (and every file of tests/fuzz/corpus) chooses its reading
// options: the first two bytes, the text after them. Shared by the fuzz target
// and the test that the GUI and `rotavg average` load the same sets.
//   byte 0: bits 0-4 the format (kFormats), bit 5 --degrees, bit 6 --orthonormalize
//   byte 1: low nibble the weights column (kWeights; "fit": a marker file's fit weights),
//           high nibble the label column (kLabels)
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::corpus {

// Every entry is a format the GUI offers (and the command line takes).
inline constexpr const char* kFormats[32] = {
    "auto",      "matrix",    "quat-wxyz", "quat-xyzw", "rotvec",    "axis-angle", "euler-ZYX",
    "euler-xzx", "euler-XYZ", "euler-XZY", "euler-YXZ", "euler-YZX", "euler-ZXY",  "euler-XYX",
    "euler-XZX", "euler-YXY", "euler-YZY", "euler-ZXZ", "euler-ZYZ", "euler-xyz",  "euler-xzy",
    "euler-yxz", "euler-yzx", "euler-zxy", "euler-zyx", "euler-xyx", "euler-yxy",  "euler-yzy",
    "euler-zxz", "euler-zyz", "auto",      "quat-wxyz"};
inline constexpr const char* kWeights[16] = {"",       "weight", "1",     "2",     "4", "5",
                                             "w",      "time",   "label", "10",    "0", "qw",
                                             "WEIGHT", "3",      "fit",   "weight"};
inline constexpr const char* kLabels[16] = {"",       "label", "time",  "1",   "2", "5",
                                            "weight", "",      "Label", "4",   "0", "x",
                                            "",       "label", "time",  "TIME"};

struct Case {
  io::ReadOptions options;
  std::string_view text;
};

inline Case decode(std::string_view bytes) {
  Case c;
  const auto b0 = static_cast<std::uint8_t>(bytes.size() > 0 ? bytes[0] : 0);
  const auto b1 = static_cast<std::uint8_t>(bytes.size() > 1 ? bytes[1] : 0);
  c.options.format = kFormats[b0 & 31];
  c.options.degrees = (b0 & 32) != 0;
  c.options.orthonormalize = (b0 & 64) != 0;
  c.options.weights_column = kWeights[b1 & 15];
  c.options.label_column = kLabels[b1 >> 4];
  c.text = bytes.substr(bytes.size() < 2 ? bytes.size() : 2);
  return c;
}

// The same options as `rotavg average` arguments (after FILE).
inline std::vector<std::string> cli_args(const io::ReadOptions& o) {
  std::vector<std::string> args{"--format", o.format};
  if (o.degrees) args.push_back("--degrees");
  if (o.orthonormalize) args.push_back("--orthonormalize");
  if (!o.weights_column.empty()) args.insert(args.end(), {"--weights", o.weights_column});
  if (!o.label_column.empty()) args.insert(args.end(), {"--label", o.label_column});
  return args;
}

}  // namespace rotavg::corpus
