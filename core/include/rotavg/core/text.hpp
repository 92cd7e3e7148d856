// Text that rotavg puts into files meant for other programs (figure titles in
// SVG, PDF and EPS): valid UTF-8 holding only characters XML 1.0 allows.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rotavg {

struct TextFault {
  std::size_t offset = 0;  // byte offset of the fault
  std::string what;        // "invalid UTF-8 byte 0xFF", "control character U+0001"
};

// The first byte sequence that is not strict UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included), or a character XML 1.0
// forbids: C0 controls other than tab, line feed and carriage return, U+FFFE
// and U+FFFF. Nothing when the text is fine.
std::optional<TextFault> find_text_fault(std::string_view text);

// `text` with every such fault replaced by U+FFFD (one per invalid sequence).
std::string repair_text(std::string_view text);

}  // namespace rotavg
