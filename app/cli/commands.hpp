// Sub-commands of `rotavg`. Each registers itself on the CLI11 app; its
// callback throws UsageError, io::InputError or std::invalid_argument (a
// generator's bad parameter) for exit code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "rotavg/core/io/protected_inputs.hpp"

namespace rotavg::cli {

// Bad usage or bad input: exit code 2 with the message.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A reference check (render --reference, compare, average --expect) found a
// difference: exit code 1 with the message, which says what differs.
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Marks the file `option` names as read as data: no output of the command may
// replace it (io::protect_input, checked by every io::OutputFile). Recorded as
// the option is parsed, so the early output checks see it.
inline CLI::Option* read_as_data(CLI::Option* option, std::string role) {
  return option->each([role](const std::string& path) { io::protect_input(path, role); });
}

void add_average_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_markers_command(CLI::App& app);
// The render command itself (links VTK): only in the `rotavg-render` executable.
void add_render_command(CLI::App& app);
// `render`'s one-line description: `rotavg --help` (the launcher) and
// `rotavg render --help` (rotavg-render) show the same words.
inline constexpr const char* kRenderDescription =
    "Render FILE (or - for stdin) and its averages to a figure: the rotation-vector cloud in "
    "the ball of radius pi, each method's average and axis, legend and colour bar.";
// The compare command (reads PNG through VTK): also only in `rotavg-render`.
void add_compare_command(CLI::App& app);
inline constexpr const char* kCompareDescription =
    "Compare two PNG images with the perceptual metric of render --reference: exit 0 when they "
    "match, 1 when they differ.";
// The plot command (VTK's charts): also only in `rotavg-render`.
void add_plot_command(CLI::App& app);
inline constexpr const char* kPlotDescription =
    "Plot one value per sample of FILE (or - for stdin) against time or index: the rotation "
    "angle, the angle about an axis or a method's average axis, or the residual to an average.";
// `render`, `compare` and `plot` in `rotavg`'s help; running either execs
// `rotavg-render` with the same arguments (render_launcher.cpp), so `rotavg`
// itself never loads VTK or GL.
void add_render_launcher(CLI::App& app, char** argv);

}  // namespace rotavg::cli
