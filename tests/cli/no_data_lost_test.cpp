// No output of any command may be a regular file the command reads as data
// (its input, --expect, --reference, a marker file), whether the output, the
// input or both are reached through symbolic links (io::protect_input,
// checked in io::OutputFile). Streams are not files: /dev/null stays an
// output. A result that cannot be written is an error; a FIFO with no reader
// says it waits.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

namespace fs = std::filesystem;

std::string copy_in(const TempDir& dir, const std::string& dataset_name,
                    const std::string& as = "") {
  const std::string to = (dir.path() / (as.empty() ? dataset_name : as)).string();
  fs::copy_file(dataset(dataset_name), to);
  return to;
}

// A writer of one command: the arguments that read `input` and write `output`.
struct Writer {
  std::string name;
  std::string dataset;  // the file read, copied into the test's directory
  std::string as;       // its name there ("": the same)
  std::function<std::vector<std::string>(const std::string& input, const std::string& output)> args;
};

std::vector<Writer> writers() {
  std::vector<Writer> w = {
      {"average --samples", "case3.csv", "",
       [](const std::string& in, const std::string& out) {
         return std::vector<std::string>{"average", in, "--samples", out};
       }},
      {"markers -o", "pendulum-markers.c3d", "",
       [](const std::string& in, const std::string& out) {
         return std::vector<std::string>{"markers", in, "-o", out};
       }},
  };
#ifdef ROTAVG_HAVE_RENDER
  w.push_back({"render -o", "case3.csv", "", [](const std::string& in, const std::string& out) {
                 return std::vector<std::string>{"render", in, "-o", out, "--format", "png"};
               }});
  // plot takes its figure format from -o's extension: the data is named .png.
  w.push_back({"plot -o", "pendulum.csv", "pendulum.png",
               [](const std::string& in, const std::string& out) {
                 return std::vector<std::string>{"plot", in, "-o", out};
               }});
#endif
  return w;
}

// Every writer, with the output named directly, through a link to the input,
// and with the input itself reached through a link: exit 2, the reason named,
// the input's bytes untouched.
TEST(NoDataLost, NoOutputReplacesTheInput) {
  for (const Writer& w : writers()) {
    TempDir dir;
    const std::string input = copy_in(dir, w.dataset, w.as);
    const std::string before = read_file(input);
    const std::string out_link = (dir.path() / "out-link").string();
    const std::string in_link = (dir.path() / "in-link").string();
    fs::create_symlink(input, out_link);
    fs::create_symlink(input, in_link);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {input, input}, {input, out_link}, {in_link, input}, {in_link, out_link}};
    for (const auto& [in, out] : cases) {
      const RunResult r = run_rotavg(w.args(in, out));
      EXPECT_EQ(r.exit_code, 2) << w.name << " " << in << " -> " << out << "\n" << r.err;
      EXPECT_NE(r.err.find("is the "), std::string::npos) << w.name << "\n" << r.err;
      EXPECT_NE(r.err.find(" (the output would replace it)"), std::string::npos) << w.name << "\n"
                                                                                 << r.err;
      EXPECT_EQ(read_file(input), before) << w.name << ": the input was changed";
      EXPECT_TRUE(fs::is_symlink(out_link));
    }
  }
}

// The input on standard input is still the input when it is a regular file.
TEST(NoDataLost, StandardInputFromAFileIsProtected) {
  TempDir dir;
  const std::string input = copy_in(dir, "case3.csv");
  const std::string before = read_file(input);
  const RunResult r = run_rotavg({"average", "-", "--samples", input}, input);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is the input file <stdin>"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(input), before);
}

// The reference a command compares with is as much its input as the data.
TEST(NoDataLost, NoOutputReplacesTheExpectedResults) {
  TempDir dir;
  const std::string input = copy_in(dir, "case3.csv");
  const RunResult stored = run_rotavg({"average", input, "--json"});
  ASSERT_EQ(stored.exit_code, 0) << stored.err;
  const std::string expected = dir.write("q.json", stored.out);
  const RunResult r = run_rotavg({"average", input, "--expect", expected, "--samples", expected});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--samples " + expected + ": is the --expect file " + expected),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("match"), std::string::npos) << "no verdict before the refusal";
  EXPECT_EQ(read_file(expected), stored.out);
}

#ifdef ROTAVG_HAVE_RENDER
// render --reference writes OUT.diff.png on a difference: never over the data.
TEST(NoDataLost, TheDifferenceImageReplacesNoInput) {
  TempDir dir;
  const std::string data = copy_in(dir, "case3.csv");
  const std::string out = (dir.path() / "fig.png").string();
  ASSERT_EQ(run_rotavg({"render", data, "-o", out, "--size", "64x48"}).exit_code, 0);
  const std::string ref = (dir.path() / "ref.png").string();
  fs::copy_file(out, ref);
  // The data file is named where the difference image would go.
  const std::string as_diff = (dir.path() / "fig2.diff.png").string();
  fs::copy_file(data, as_diff);
  const std::string before = read_file(as_diff);
  const RunResult r =
      run_rotavg({"render", as_diff, "-o", (dir.path() / "fig2.png").string(), "--reference", ref});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the difference image " + as_diff + ": is the input file"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_file(as_diff), before);
}
#endif

// Outputs that are not regular files are not inputs, whatever they are named.
TEST(NoDataLost, StreamsStayOutputs) {
  TempDir dir;
  const std::string input = copy_in(dir, "case3.csv");
  const RunResult r = run_rotavg({"average", input, "--samples", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const RunResult m = run_rotavg({"markers", dataset("pendulum-markers.c3d"), "-o", "/dev/null"});
  EXPECT_EQ(m.exit_code, 0) << m.err;
}

// What a command prints is its result: lost to a full disk, it is an error.
TEST(NoDataLost, AFailedWriteToStandardOutputIsAnError) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"markers", dataset("pendulum-markers.c3d")},
        std::vector<std::string>{"generate", "pendulum-markers"}}) {
    const RunResult r = run_rotavg(args, "", "/dev/full");
    EXPECT_EQ(r.exit_code, 1) << args[0] << "\n" << r.err;
    EXPECT_NE(r.err.find("standard output: write failed: No space left on device"),
              std::string::npos)
        << r.err;
  }
}

// A FIFO with no reader is waited for, and the wait is said; Ctrl-C while
// waiting leaves no temporary file.
TEST(NoDataLost, AFifoWithoutAReaderSaysItWaits) {
  TempDir dir;
  const std::string fifo = (dir.path() / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  test_support::Child child(ROTAVG_EXE, {"average", dataset("case3.csv"), "--samples", fifo},
                            RunOptions().with_env("TMPDIR=" + dir.path().string()));
  std::string said;
  for (int i = 0; i < 100 && said.find("waiting") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    said = child.err_so_far();
  }
  EXPECT_NE(said.find("waiting for a reader on FIFO " + fifo), std::string::npos) << said;
  child.kill(SIGINT);
  const RunResult r = child.wait();
  EXPECT_EQ(r.signal, SIGINT) << r.exit_code << ": " << r.err;
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    left += e.path().filename().string().rfind("rotavg-output-", 0) == 0 ? 1 : 0;
  EXPECT_EQ(left, 0u) << "a temporary file was left behind";
}

}  // namespace
}  // namespace rotavg::cli_test
