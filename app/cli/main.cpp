// `rotavg`: average 3D rotations from the command line, headless. `render`,
// `compare` and `plot` run in their own executable, `rotavg-render` (render/main.cpp).
#include <cstdio>
#include <cstring>

#include "cli/cli_app.hpp"
#include "cli/commands.hpp"
#include "cli/mat_twin.hpp"

int main(int argc, char** argv) {
  // `--version` alone is answered before the command tree is built: building
  // it touches most of the program's pages, which is most of the start-up
  // time (issue 9: under 5 ms). The text is the one describe_app() gives CLI11.
  if (argc == 2 && std::strcmp(argv[1], "--version") == 0)
    return std::puts(rotavg::cli::version_text().c_str()) >= 0 ? 0 : 1;
#ifdef ROTAVG_STATIC
  rotavg::cli::run_twin_for_mat_files(argc, argv);  // it needs the dynamic loader
#endif
  CLI::App app;
  rotavg::cli::describe_app(app);
  rotavg::cli::add_average_command(app);
  rotavg::cli::add_generate_command(app);
  rotavg::cli::add_markers_command(app);
#ifdef ROTAVG_HAVE_RENDER
  rotavg::cli::add_render_launcher(app, argv);
#endif
  return rotavg::cli::run_app(app, argc, argv);
}
