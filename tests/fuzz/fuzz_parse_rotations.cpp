// libFuzzer entry: any bytes, with reading options (format, --degrees,
// --orthonormalize, weights and label columns by name or number) chosen by
// the first two bytes (corpus_options.hpp), must give unit rotations or an
// InputError, nothing else. Text, NumPy .npy/.npz (known by their magic
// bytes; corpus/array_* from make-array-corpus.py) and marker trajectories
// (C3D, TRC, marker CSV).
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "corpus_options.hpp"
#include "rotavg/core/io/read_rotations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const rotavg::corpus::Case c =
      rotavg::corpus::decode(std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const rotavg::io::ReadResult r = rotavg::io::parse_rotations(c.text, "fuzz", c.options);
    if (r.set.size() == 0) std::abort();  // empty input is an error, not a result
    for (const auto& q : r.set.rotations) {
      if (!(std::abs(q.norm() - 1.0) < 1e-9)) std::abort();
    }
    // Weighted exactly when a column is named, or (by default) the header has
    // a column called weight or weights (an .npz: an entry named so, if usable);
    // "none" never; and it says which.
    const std::string& spec = c.options.weights_column;
    const bool npz = r.format.rfind("npz ", 0) == 0;
    bool expect_weights = !spec.empty() && spec != "none";
    if (npz && spec.empty()) expect_weights = r.set.weighted();
    if (spec.empty() && !npz) {
      for (std::string name : r.header) {
        for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        expect_weights = expect_weights || name == "weight" || name == "weights";
      }
    }
    if (r.set.weighted() != expect_weights) std::abort();
    if (r.set.weighted() == r.weights_column.empty()) std::abort();
    if (r.set.weighted() && r.set.weights.size() != r.set.size()) std::abort();
    bool some_weight = false;
    for (double w : r.set.weights) {
      if (!(w >= 0.0) || !std::isfinite(w)) std::abort();
      some_weight = some_weight || w > 0.0;
    }
    if (r.set.weighted() && !some_weight) std::abort();  // all zero is an error
    if (!r.set.labels.empty() && r.set.labels.size() != r.set.size()) std::abort();
    if (!c.options.label_column.empty() && r.set.labels.size() != r.set.size()) std::abort();
    // A marker file: one fit RMS and time per rotation, frames kept + dropped = frames.
    if (r.markers &&
        (r.markers->rms_mm.size() != r.set.size() || r.markers->time.size() != r.set.size() ||
         r.markers->frames != r.set.size() + r.markers->dropped))
      std::abort();
  } catch (const rotavg::io::InputError& e) {
    // Bad input, reported: fine, if it says where.
    if (e.file != "fuzz" || std::string_view(e.what()).substr(0, 5) != "fuzz:") std::abort();
  }
  return 0;
}
