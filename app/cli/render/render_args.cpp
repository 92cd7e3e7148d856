// Parsing and checks of `rotavg render`'s option values.
#include "cli/render/render_args.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <stdexcept>

#include "cli/render/image_check.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::cli::render_args {

namespace {

bool is_figure_format(const std::string& s) {
  return s == "png" || s == "svg" || s == "pdf" || s == "eps";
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
