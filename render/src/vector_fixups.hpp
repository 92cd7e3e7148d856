// Repairs of what Debian's GL2PS and VTK 9.1 write into vector figures.
// Internal to rotavg::render.
#pragma once

#include <string>

namespace rotavg::render::detail {

// Three repairs of an SVG written by GL2PS:
// - its size is in points: it is set in pixels (svg_size_in_pixels), so the
//   SVG shows at the size of the PNG of the same --size.
// - GL2PS here has no PNG support, so it drops the raster background; this
//   puts `png` (the background pass, the size of the figure) under the
//   vector paths and text, as GL2PS does in PDF, or, when `png` is empty (the
//   background is one colour, as with rotavg's own scenes), a rectangle of
//   colour `solid`.
// - GL2PS writes text unescaped: a title with '<' or '&' is not XML. The
//   content of every <text> element is escaped here.
void repair_svg(const std::string& svg_path, const std::string& png, const unsigned char solid[3],
                int width, int height);

// `svg` with its root element's width and height set to WIDTHpx and HEIGHTpx.
std::string svg_size_in_pixels(std::string svg, int width, int height);

// The content of each <text ...>...</text> element with &, < and > escaped,
// invalid UTF-8 and XML-forbidden control characters replaced by U+FFFD.
std::string escape_svg_text(const std::string& svg);

// VTK 9.1 writes each path into an uncompressed PDF with an undeclared
// ExtGState ("/GS340 gs") and a stroke/fill alpha given as an operator
// ("1.00 CA"), which is not PDF: viewers complain and some grey the page.
// The paths are opaque, so these lines are blanked out with spaces, which
// keeps every byte offset (and so the xref table) valid.
void repair_pdf(const std::string& pdf_path);

}  // namespace rotavg::render::detail
