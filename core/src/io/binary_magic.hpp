// Whether the first bytes of a stream are those of a binary file rotavg reads
// (io::sniff: NumPy .npy, .npz/ZIP, MAT-file v5 or v7.3, a bare HDF5 file,
// C3D), so a pipe carrying one is read whole and raw instead of checked as text.
#pragma once

#include <string_view>

namespace rotavg::io::detail {

enum class Sniff { undecided, text, binary };

// `head` is all of the stream so far; `final` when no more will come. Needs at
// most the C3D parameter section's first block (< 131 KiB) to decide.
Sniff sniff_binary(std::string_view head, bool final);

}  // namespace rotavg::io::detail
