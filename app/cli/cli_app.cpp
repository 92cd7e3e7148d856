#include "cli/cli_app.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "cli/request_options.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::cli {

std::string version_text() { return std::string("rotavg ") + ROTAVG_VERSION; }

void describe_app(CLI::App& app) {
  app.description(
      "rotavg: the average of a set of 3D rotations by every method of Sharf, Wolf & Rubin,\n"
      "\"Arithmetic and geometric solutions for average rigid-body rotation\" (2010).");
  app.set_version_flag("--version", version_text());
  app.require_subcommand(0, 1);
  app.footer(
      "Exit codes: 0 done (a method that failed says so in its status), 2 bad usage or\n"
      "bad input, 1 a reference check found a difference (or an internal error).\n"
      "Run `rotavg COMMAND --help` for a command's options.");
}

namespace {

// What a command printed is its result: a write to standard output that
// failed (a full disk, /dev/full) is not a success, whichever command wrote.
// errno is left as the failed write set it (later successful calls keep it).
int finish_stdout() {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return 0;
  const int err = errno != 0 ? errno : EIO;
  std::cerr << "rotavg: standard output: write failed: " << std::strerror(err) << "\n";
  return 1;
}

}  // namespace

int run_app(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const OptionRefused& e) {  // names the option and the value: enough said
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "rotavg: " << e.what() << "\nRun `rotavg --help` for usage.\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const CheckFailed& e) {
    std::cerr << "rotavg: " << e.what() << "\n";
    return 1;
  } catch (const io::OutputError& e) {  // an output path that cannot be written
    std::cerr << "rotavg: " << e.what() << "\n";
    return 2;
  } catch (const io::InputError& e) {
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
    std::string names;
    for (const CLI::App* cmd :
         app.get_subcommands([](CLI::App* c) { return !c->get_name().empty(); }))
      names += (names.empty() ? "" : ", ") + cmd->get_name();
    std::cerr << "rotavg: a command is required (" << names
              << ")\nRun `rotavg --help` for usage.\n";
    return 2;
  }
  return finish_stdout();
}

}  // namespace rotavg::cli
