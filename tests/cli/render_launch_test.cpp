// `rotavg` loads no VTK, GL or OSMesa: `rotavg render` and `rotavg compare` exec
// rotavg-render, found next to rotavg (or in ../libexec/rotavg), with the same arguments.
// Their help is their own, and rotavg's lists them in the same words.
#include <elf.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

// Whether the ELF file at `path` names a program interpreter (the dynamic
// loader): a statically linked program has none and maps no library at all.
bool has_interpreter(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  Elf64_Ehdr header{};
  in.read(reinterpret_cast<char*>(&header), sizeof header);
  EXPECT_TRUE(in && std::memcmp(header.e_ident, ELFMAG, SELFMAG) == 0) << path;
  for (int k = 0; k < header.e_phnum; ++k) {
    Elf64_Phdr segment{};
    in.seekg(static_cast<std::streamoff>(header.e_phoff + k * header.e_phentsize));
    in.read(reinterpret_cast<char*>(&segment), sizeof segment);
    if (in && segment.p_type == PT_INTERP) return true;
  }
  return false;
}

// rotavg is linked statically (ROTAVG_STATIC_CLI, for its start-up time) or,
// when not, the libraries the dynamic loader maps for it (what ldd prints)
// hold no VTK, GL, X11 or Qt.
TEST(RenderLaunch, RotavgLoadsNoVtkGlOrX11) {
  EXPECT_EQ(has_interpreter(ROTAVG_EXE), !ROTAVG_STATIC);
  if (!has_interpreter(ROTAVG_EXE)) return;
  const RunResult r = run_program(ROTAVG_EXE, {}, {"LD_TRACE_LOADED_OBJECTS=1"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("libc.so"), std::string::npos) << r.out;  // it did list them
  for (const char* lib : {"vtk", "libGL", "OSMesa", "libX11", "libQt", "rotavg_render"})
    EXPECT_EQ(r.out.find(lib), std::string::npos) << lib << " in\n" << r.out;
}

#ifdef ROTAVG_HAVE_RENDER
// The text after `name` on its line of `text` (CLI11's subcommand list).
std::string listed_description(const std::string& text, const std::string& name) {
  const std::string key = "\n  " + name + " ";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  const auto end = text.find('\n', at + 1);
  const std::string line = text.substr(at + key.size(), end - at - key.size());
  return line.substr(line.find_first_not_of(' '));
}

// `rotavg --help` lists `command` with the first line of `rotavg COMMAND --help`
// (rotavg-render's), which holds `words`; returns that help.
std::string expect_listed_in_its_own_words(const std::string& command, const std::string& words) {
  const RunResult top = run_rotavg({"--help"});
  const RunResult own = run_rotavg({command, "--help"});
  EXPECT_EQ(top.exit_code, 0) << top.err;
  EXPECT_EQ(own.exit_code, 0) << own.err;
  const std::string listed = listed_description(top.out, command);
  EXPECT_NE(listed.find(words), std::string::npos) << top.out;
  EXPECT_EQ(listed, own.out.substr(0, own.out.find('\n')));
  return own.out;
}

TEST(RenderLaunch, HelpListsRenderInTheWordsOfItsOwnHelp) {
  expect_listed_in_its_own_words("render", "Render FILE");
}

TEST(RenderLaunch, HelpListsCompareInTheWordsOfItsOwnHelp) {
  const std::string help = expect_listed_in_its_own_words("compare", "Compare two PNG images");
  EXPECT_NE(help.find(" compare [OPTIONS] A B"), std::string::npos) << help;
  for (const char* opt : {"--diff", "--threshold", "--radius", "--max-differing"})
    EXPECT_NE(help.find(opt), std::string::npos) << opt;
}

TEST(RenderLaunch, RenderHelpIsTheWholeHelp) {
  const RunResult r = run_rotavg({"render", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find(" render [OPTIONS] FILE"), std::string::npos) << r.out;
  for (const char* opt : {"--output", "--size", "--camera", "--backend", "--format", "--weights"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  for (const char* other : {"-h", "--help"}) {  // before `render`: still its help
    const RunResult before = run_rotavg({other, "render"});
    EXPECT_EQ(before.exit_code, 0) << other << ": " << before.err;
    EXPECT_EQ(before.out, r.out) << other;
  }
}

TEST(RenderLaunch, RendersUsageErrorsAreItsOwn) {
  const RunResult r = run_rotavg({"render", dataset("case1.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err, "rotavg: --output is required\nRun `rotavg --help` for usage.\n");
}

// A rotavg without rotavg-render beside it averages, and says what render lacks.
TEST(RenderLaunch, WithoutTheRenderProgramRenderSaysSoAndExits2) {
  const TempDir dir;
  const std::filesystem::path lone = dir.path() / "rotavg";
  std::filesystem::copy_file(ROTAVG_EXE, lone);
  const RunResult r = run_program(lone.string(), {"render", dataset("case1.csv"), "-o", "x.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("rotavg-render is not installed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir.path() / "rotavg-render").string()), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x.png"));
  const RunResult compare = run_program(lone.string(), {"compare", "a.png", "b.png"});
  EXPECT_EQ(compare.exit_code, 2);
  EXPECT_NE(compare.err.find("compare: this rotavg has no renderer"), std::string::npos)
      << compare.err;
  const RunResult average = run_program(lone.string(), {"average", dataset("case1.csv")});
  EXPECT_EQ(average.exit_code, 0) << average.err;
  EXPECT_NE(average.out.find("eu-svd"), std::string::npos) << average.out;
}
#endif

}  // namespace
}  // namespace rotavg::cli_test
