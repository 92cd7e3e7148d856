// `rotavg render`, `compare` and `plot`: listed in rotavg's help, run by
// `rotavg-render`. VTK, GL and OSMesa are some 80 shared libraries; loading
// them is most of the start-up time of a process, so only the render
// executable links them.
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/sibling_program.hpp"

namespace rotavg::cli {
namespace {

constexpr const char* kRenderProgram = "rotavg-render";

// Replaces this process with rotavg-render and the same argv; returns only
// when no candidate could be run.
[[noreturn]] void exec_render(const std::string& command, char** argv) {
  const std::string problem = exec_sibling(kRenderProgram, argv);
  if (!problem.empty()) throw UsageError(command + ": " + problem);
  const std::vector<std::string> candidates = sibling_candidates(argv[0], kRenderProgram);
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
  add_launcher(app, "plot", kPlotDescription, argv);
}

}  // namespace rotavg::cli
