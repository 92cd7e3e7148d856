// `rotavg`: average 3D rotations from the command line, headless. `render`
// runs in its own executable, `rotavg-render` (render/main.cpp).
#include "cli/cli_app.hpp"
#include "cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  rotavg::cli::describe_app(app);
  rotavg::cli::add_average_command(app);
  rotavg::cli::add_generate_command(app);
#ifdef ROTAVG_HAVE_RENDER
  rotavg::cli::add_render_launcher(app, argv);
#endif
  return rotavg::cli::run_app(app, argc, argv);
}
