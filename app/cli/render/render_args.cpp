// Parsing and checks of `rotavg render`'s option values.
#include "cli/render/render_args.hpp"

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "cli/render/image_check.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::cli::render_args {

namespace {

bool is_figure_format(const std::string& s) {
  return s == "png" || s == "svg" || s == "pdf" || s == "eps";
}

// Whole-string integer in [min_snapshot_size, max_snapshot_size].
int parse_dimension(const std::string& text, const std::string& whole) {
  // Digits only (strtol would take blanks, a sign and overflow quietly).
  const bool digits = !text.empty() && text.size() <= 9 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  const long v = digits ? std::strtol(text.c_str(), nullptr, 10) : -1;
  if (v < render::min_snapshot_size || v > render::max_snapshot_size)
    throw std::invalid_argument("--size " + whole + ": each side must be a whole number from " +
                                std::to_string(render::min_snapshot_size) + " to " +
                                std::to_string(render::max_snapshot_size));
  return static_cast<int>(v);
}

}  // namespace

Figure figure_format(const std::vector<std::string>& values, const std::string& output) {
  Figure figure;
  bool have_figure = false;
  const std::vector<std::string> rotation_formats = io::supported_formats();
  for (const auto& v : values) {
    if (is_figure_format(v)) {
      if (have_figure) throw std::invalid_argument("--format: two figure formats given");
      figure.format = render::parse_figure_format(v);
      have_figure = true;
    } else if (std::find(rotation_formats.begin(), rotation_formats.end(), v) !=
               rotation_formats.end()) {
      if (!figure.rotation_format.empty())
        throw std::invalid_argument("--format: two rotation formats given");
      figure.rotation_format = v;
    } else {
      throw std::invalid_argument("--format " + v +
                                  ": neither a figure format (png, svg, pdf, eps) nor a "
                                  "rotation format (see `rotavg average --help`)");
    }
  }
  const std::string ext = io::file_extension(output);
  if (!have_figure) {
    if (is_figure_format(ext))
      figure.format = render::parse_figure_format(ext);
    else if (!ext.empty())  // a PNG named .jpg would not be what it says
      throw std::invalid_argument("-o " + output + ": '." + ext +
                                  "' is not a figure format (png, svg, pdf, eps); give --format "
                                  "to write it anyway");
  } else if (is_figure_format(ext) && ext != render::extension(figure.format)) {
    throw std::invalid_argument(std::string("--format ") + render::extension(figure.format) +
                                " does not match the extension of " + output);
  }
  return figure;
}

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
    throw std::invalid_argument("--size " + text + ": expected WxH, for example 1600x1200");
  const int width = parse_dimension(text.substr(0, x), text);
  const int height = parse_dimension(text.substr(x + 1), text);
  if (long(width) * long(height) > render::max_snapshot_pixels)
    throw std::invalid_argument("--size " + text + ": at most " +
                                std::to_string(render::max_snapshot_pixels) +
                                " pixels in all (4096x4096, or e.g. 8192x2048)");
  return {width, height};
}

std::vector<std::string> parse_methods(const std::string& text) {
  if (text.empty() || text == "none") return {};
  try {
    return parse_method_list(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--methods: ") + e.what());
  }
}

Camera parse_camera(const std::string& text) {
  double v[9];
  const char* p = text.c_str();
  for (int i = 0; i < 9; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(p, &end);
    const bool last = i == 8;
    if (end == p || !std::isfinite(v[i]) || (last ? *end != '\0' : *end != ','))
      throw std::invalid_argument("--camera " + text +
                                  ": expected nine finite numbers px,py,pz,fx,fy,fz,ux,uy,uz");
    p = end + 1;
  }
  return {Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]), Vec3(v[6], v[7], v[8])};
}

Lens parse_lens(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  Lens lens;
  lens.parallel = kind == "parallel";
  char* end = nullptr;
  const char* number = colon == std::string::npos ? "" : text.c_str() + colon + 1;
  lens.value = std::strtod(number, &end);
  const bool read = end != number && *end == '\0' && std::isfinite(lens.value);
  const bool valid =
      lens.parallel ? lens.value > 0 && lens.value <= 1e6 : lens.value > 0 && lens.value < 180;
  if ((kind != "perspective" && !lens.parallel) || !read || !valid)
    throw std::invalid_argument(
        "--lens " + text +
        ": expected perspective:DEG (0 < DEG < 180) or parallel:H (0 < H <= 1e6)");
  return lens;
}

void check_output(const std::string& path) {
  try {
    io::check_output_path(path);
  } catch (const io::OutputError& e) {
    throw std::invalid_argument(std::string("-o ") + e.what());
  }
}

void check_reference_output(const std::string& output, render::FigureFormat format,
                            const std::string& reference) {
  if (format != render::FigureFormat::png)
    throw std::invalid_argument(std::string("--reference compares PNG figures, not ") +
                                render::extension(format));
  struct stat st {};
  if (output == "-" || (::stat(output.c_str(), &st) == 0 && !S_ISREG(st.st_mode)))
    throw std::invalid_argument("--reference: -o " + output +
                                " is not a file the figure can be read back from");
  const std::string diff = image_check::diff_path_for(output);
  if (image_check::same_file(output, reference))
    throw std::invalid_argument("-o " + output + ": is the reference " + reference +
                                " (the figure would replace it)");
  if (image_check::same_file(diff, reference))
    throw std::invalid_argument("--reference " + reference + ": is " + diff +
                                ", where a difference image would be written");
  try {  // the difference image may replace no input either
    io::check_output_path(diff);
  } catch (const io::OutputError& e) {
    throw std::invalid_argument(std::string("--reference: the difference image ") + e.what());
  }
}

std::string check_title(const std::string& title) {
  if (const auto fault = find_text_fault(title))
    throw std::invalid_argument("--title: " + fault->what + " at byte " +
                                std::to_string(fault->offset) +
                                " (a title is UTF-8 text; line breaks and tabs are allowed)");
  return title;
}

std::string default_title(const std::string& path, std::size_t count, std::size_t total) {
  const auto slash = path.find_last_of('/');
  const std::string name = path == "-"                  ? std::string("standard input")
                           : slash == std::string::npos ? path
                                                        : path.substr(slash + 1);
  const std::string shown = count == total ? std::to_string(count)
                                           : std::to_string(count) + " of " + std::to_string(total);
  return name + " (" + shown + (total == 1 ? " rotation)" : " rotations)");
}

}  // namespace rotavg::cli::render_args
