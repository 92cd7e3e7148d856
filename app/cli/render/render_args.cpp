// Parsing and checks of `rotavg render`'s option values.
#include "cli/render/render_args.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::cli::render_args {

namespace {

bool is_figure_format(const std::string& s) {
  return s == "png" || s == "svg" || s == "pdf" || s == "eps";
}

std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Whole-string integer in [1, max].
int parse_dimension(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < 1 || v > render::max_snapshot_size)
    throw std::invalid_argument("--size " + whole +
                                ": each side must be a whole number from 1 to " +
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
      figure.format = render::parse_format(v);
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
  const std::string ext = extension_of(output);
  if (!have_figure) {
    if (is_figure_format(ext)) figure.format = render::parse_format(ext);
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
  return {parse_dimension(text.substr(0, x), text), parse_dimension(text.substr(x + 1), text)};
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

void check_output(const std::string& path) {
  if (path.empty() || path.back() == '/')
    throw std::invalid_argument("-o " + path + ": not a file name");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw std::invalid_argument("-o " + path + ": is a directory");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::invalid_argument("-o " + path + ": directory " + dir + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::invalid_argument("-o " + path + ": directory " + dir + " is not writable");
}

}  // namespace rotavg::cli::render_args
