// Sub-commands of `rotavg`. Each registers itself on the CLI11 app; its
// callback throws UsageError, io::InputError or std::invalid_argument (a
// generator's bad parameter) for exit code 2.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>

namespace rotavg::cli {

// Bad usage or bad input: exit code 2 with the message.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_average_command(CLI::App& app);
void add_generate_command(CLI::App& app);
#ifdef ROTAVG_HAVE_RENDER
void add_render_command(CLI::App& app);
#endif

}  // namespace rotavg::cli
