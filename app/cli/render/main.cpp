// `rotavg-render`: `rotavg render` in a process of its own, the only one of the
// command line's that loads VTK, GL and OSMesa. `rotavg render ARGS` execs it
// with its own argv (`rotavg render ARGS`), so the help, messages and exit
// codes are those of `rotavg` with the render command.
#include "cli/cli_app.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  rotavg::cli::describe_app(app);
  rotavg::cli::add_render_command(app);
  return rotavg::cli::run_app(app, argc, argv);
}
