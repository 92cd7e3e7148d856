// `rotavg`: average 3D rotations from the command line, headless.
#include <iostream>

#include "cli/commands.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/read_rotations.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "rotavg: the average of a set of 3D rotations by every method of Sharf, Wolf & Rubin,\n"
      "\"Arithmetic and geometric solutions for average rigid-body rotation\" (2010)."};
  app.set_version_flag("--version", std::string("rotavg ") + ROTAVG_VERSION);
  app.require_subcommand(0, 1);
  app.footer(
      "Exit codes: 0 done (a method that failed says so in its status), 2 bad usage or\n"
      "bad input, 1 internal error. Run `rotavg COMMAND --help` for a command's options.");
  rotavg::cli::add_average_command(app);
  rotavg::cli::add_generate_command(app);
#ifdef ROTAVG_HAVE_RENDER
  rotavg::cli::add_render_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rotavg: " << e.what() << "\nRun `rotavg --help` for usage.\n";
    return 2;
  } catch (const rotavg::cli::UsageError& e) {
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const rotavg::io::OutputError& e) {  // an output path that cannot be written
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const rotavg::io::InputError& e) {
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rotavg: internal error: " << e.what() << "\n";
    return 1;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << "rotavg: a command is required (average, generate"
#ifdef ROTAVG_HAVE_RENDER
              << ", render"
#endif
              << ")\nRun `rotavg --help` for usage.\n";
    return 2;
  }
  return 0;
}
