// `rotavg render` and `rotavg compare`: listed in rotavg's help, run by
// `rotavg-render`. VTK, GL and OSMesa are some 80 shared libraries; loading
// them is most of the start-up time of a process, so only the render
// executable links them.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace rotavg::cli {
namespace {

constexpr const char* kRenderProgram = "rotavg-render";

// The folder of this executable: /proc/self/exe, else argv[0]'s folder.
std::string own_directory(const char* argv0) {
  std::string path(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size());
  if (n > 0 && static_cast<std::size_t>(n) < path.size())
    path.resize(static_cast<std::size_t>(n));
  else
    path = argv0 ? argv0 : "";
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Next to `rotavg` (the build tree, or an install into bin/), else in
// ../libexec/rotavg/ (an install that keeps it off PATH).
std::vector<std::string> render_program_candidates(const char* argv0) {
  const std::string dir = own_directory(argv0);
  return {dir + "/" + kRenderProgram, dir + "/../libexec/rotavg/" + kRenderProgram};
}

// Replaces this process with rotavg-render and the same argv; returns only
// when no candidate could be run.
[[noreturn]] void exec_render(const std::string& command, char** argv) {
  const std::vector<std::string> candidates = render_program_candidates(argv[0]);
  for (const std::string& path : candidates) {
    ::execv(path.c_str(), argv);
    if (errno != ENOENT && errno != ENOTDIR)
      throw UsageError(command + ": cannot run " + path + ": " + std::strerror(errno));
  }
  throw UsageError(command + ": this rotavg has no renderer: " + kRenderProgram +
                   " is not installed (looked for " + candidates[0] + " and " + candidates[1] +
                   ")");
}

void add_launcher(CLI::App& app, const std::string& command, const char* description, char** argv) {
  CLI::App* cmd = app.add_subcommand(command, description);
  cmd->set_help_flag();   // `COMMAND --help` is rotavg-render's to print
  cmd->prefix_command();  // every argument after the command goes to it unparsed
  // As soon as the command is parsed, before rotavg's own --help or --version
  // (`rotavg --help render` is render's help, as rotavg-render prints it).
  cmd->parse_complete_callback([command, argv] { exec_render(command, argv); });
}

}  // namespace

void add_render_launcher(CLI::App& app, char** argv) {
  add_launcher(app, "render", kRenderDescription, argv);
  add_launcher(app, "compare", kCompareDescription, argv);  // reads PNG through VTK
}

}  // namespace rotavg::cli
