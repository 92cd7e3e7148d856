// `rotavg compare A.png B.png`: two images made elsewhere, compared as
// `render --reference` compares a figure with its reference (A is expected).
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/render/image_check.hpp"
#include "rotavg/core/io/output_file.hpp"

namespace rotavg::cli {

void add_compare_command(CLI::App& app) {
  struct Options {
    std::string expected, actual, diff;
    render::CompareOptions compare;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("compare", kCompareDescription);
  read_as_data(cmd->add_option("A", opt->expected, "The expected image (the reference), PNG"),
               "the image")
      ->required()
      ->type_name("PNG");
  read_as_data(cmd->add_option("B", opt->actual, "The image to check, PNG"), "the image")
      ->required()
      ->type_name("PNG");
  cmd->add_option("--diff", opt->diff,
                  "On a difference, write D.png: A faded, the differing pixels in red")
      ->type_name("D.png");
  image_check::add_threshold_options(*cmd, opt->compare);
  cmd->footer(
      "A pixel differs when no pixel within --radius of it in the other image is within\n"
      "--threshold of its colour (both ways). Images of different sizes differ.\n"
      "Exit codes: 0 they match, 1 they differ, 2 bad usage or an unreadable or non-PNG file.");
  cmd->callback([opt]() {
    if (!opt->diff.empty()) {
      try {
        io::check_output_path(opt->diff);
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("--diff ") + e.what());
      }
    }
    const render::Image expected = image_check::read_image(opt->expected, "");
    const render::Image actual = image_check::read_image(opt->actual, "");
    image_check::check(expected, opt->expected, actual, opt->actual, opt->diff, opt->compare);
  });
}

}  // namespace rotavg::cli
