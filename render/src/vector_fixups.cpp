#include "vector_fixups.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <stdexcept>
#include <string_view>

#include "rotavg/core/text.hpp"

namespace rotavg::render::detail {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spill(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

std::string base64(const std::string& data) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t n = data.size();
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v = (unsigned(p[i]) << 16) | (i + 1 < n ? unsigned(p[i + 1]) << 8 : 0u) |
                       (i + 2 < n ? unsigned(p[i + 2]) : 0u);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < n ? digits[v & 63] : '=';
  }
  return out;
}

}  // namespace

std::string escape_svg_text(const std::string& svg) {
  std::string out;
  out.reserve(svg.size());
  std::size_t pos = 0;
  while (true) {
    const std::size_t open = svg.find("<text", pos);
    const std::size_t body = open == std::string::npos ? open : svg.find('>', open);
    const std::size_t close = body == std::string::npos ? body : svg.find("</text>", body);
    if (close == std::string::npos) break;
    out.append(svg, pos, body + 1 - pos);
    // Text that is not UTF-8, or holds characters XML forbids, is repaired
    // too: the file must parse whatever the title was.
    const std::string content =
        repair_text(std::string_view(svg).substr(body + 1, close - body - 1));
    for (const char c : content) {
      if (c == '&')
        out += "&amp;";
      else if (c == '<')
        out += "&lt;";
      else if (c == '>')
        out += "&gt;";
      else
        out += c;
    }
    pos = close;
  }
  out.append(svg, pos, std::string::npos);
  return out;
}

std::string svg_size_in_pixels(std::string svg, int width, int height) {
  const auto open = svg.find("<svg");
  const auto close = open == std::string::npos ? open : svg.find('>', open);
  if (close == std::string::npos) return svg;
  // GL2PS gives the root's size in points: a viewer would draw a W-pixel PNG's
  // SVG at 4/3 of W pixels. The viewBox (the drawing's units) stays.
  std::string root = svg.substr(open, close - open);
  const auto set = [&root](const std::string& name, int value) {
    const std::regex attribute("(\\s)" + name + "=\"[^\"]*\"");
    root = std::regex_replace(root, attribute, "$1" + name + "=\"" + std::to_string(value) + "px\"",
                              std::regex_constants::format_first_only);
  };
  set("width", width);
  set("height", height);
  return svg.replace(open, close - open, root);
}

void repair_svg(const std::string& svg_path, const std::string& png, const unsigned char solid[3],
                int width, int height) {
  std::string svg = svg_size_in_pixels(escape_svg_text(slurp(svg_path)), width, height);
  const auto at = svg.find("<g>");
  if (at == std::string::npos)
    throw std::runtime_error("'" + svg_path +
                             "': GL2PS wrote no drawing group to put the background under");
  const std::string size =
      "width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) + "\"";
  const std::string under =
      png.empty() ? "<rect x=\"0\" y=\"0\" " + size + " fill=\"rgb(" + std::to_string(solid[0]) +
                        "," + std::to_string(solid[1]) + "," + std::to_string(solid[2]) + ")\"/>\n"
                  : "<image x=\"0\" y=\"0\" " + size + " xlink:href=\"data:image/png;base64," +
                        base64(png) + "\"/>\n";
  svg.insert(at + 3, "\n" + under);
  spill(svg_path, svg);
}

void repair_pdf(const std::string& pdf_path) {
  std::string pdf = slurp(pdf_path);
  std::set<std::string> declared;  // "/GSa 7 0 R" in the page's ExtGState dictionary
  const std::regex declaration(R"(/(GS\w+) \d+ 0 R)");
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), declaration);
       it != std::sregex_iterator(); ++it)
    declared.insert((*it)[1].str());
  // Lines are checked by hand: a figure of 10^5 points has millions.
  auto undeclared_gs = [&](std::string_view line) {
    if (line.size() < 7 || line.substr(0, 3) != "/GS" || line.substr(line.size() - 3) != " gs")
      return false;
    return declared.count(std::string(line.substr(1, line.size() - 4))) == 0;
  };
  auto alpha_operator = [](std::string_view line) {
    if (line.size() < 4) return false;
    const std::string_view op = line.substr(line.size() - 3);
    if (op != " CA" && op != " ca") return false;
    const std::string_view number = line.substr(0, line.size() - 3);
    return !number.empty() && number.find_first_not_of("0123456789.") == std::string_view::npos;
  };
  std::size_t start = 0;
  while (start < pdf.size()) {
    std::size_t end = pdf.find('\n', start);
    if (end == std::string::npos) end = pdf.size();
    const std::string_view line(pdf.data() + start, end - start);
    if (undeclared_gs(line) || alpha_operator(line))
      std::fill(pdf.begin() + std::ptrdiff_t(start), pdf.begin() + std::ptrdiff_t(end), ' ');
    start = end + 1;
  }
  spill(pdf_path, pdf);
}

}  // namespace rotavg::render::detail
