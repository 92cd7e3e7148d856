// `rotavg-render`: `rotavg render`, `compare` and `plot` in a process of their
// own, the only one of the command line's that loads VTK, GL and OSMesa.
// `rotavg render ARGS` execs it with its own argv (`rotavg render ARGS`), so
// the help, messages and exit codes are those of `rotavg` with the command.
#include "cli/cli_app.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  rotavg::cli::describe_app(app);
  rotavg::cli::add_render_command(app);
  rotavg::cli::add_compare_command(app);
  rotavg::cli::add_plot_command(app);
  return rotavg::cli::run_app(app, argc, argv);
}
