// GL2PS writes PDF and EPS text in Helvetica, one of the standard fonts,
// which has no Greek or maths glyphs, with the UTF-8 bytes copied as they
// are: "°" came out as "Â°" and "φ" as two wrong letters. While such a figure
// is written, every text of the scene is re-encoded for its font: the
// characters the encoding has, the others spelt out ("phi", "<="). SVG text
// stays UTF-8. Internal to rotavg::render.
#pragma once

#include <string>

namespace rotavg::render::detail {

enum class TextEncoding {
  utf8,       // SVG, and every raster
  mac_roman,  // GL2PS's PDF fonts (/Encoding /MacRomanEncoding)
  standard,   // GL2PS's EPS fonts (PostScript's StandardEncoding)
};

// `text` (UTF-8) in `encoding`.
std::string encode_text(const std::string& text, TextEncoding encoding);

// The encoding of the figure being written (utf8 when none is), set for the
// duration of one export by a VectorTextScope.
TextEncoding vector_text_encoding();

class VectorTextScope {
 public:
  explicit VectorTextScope(TextEncoding encoding);
  ~VectorTextScope();
  VectorTextScope(const VectorTextScope&) = delete;
  VectorTextScope& operator=(const VectorTextScope&) = delete;

 private:
  TextEncoding previous_;
};

}  // namespace rotavg::render::detail
