// `rotavg render -o OUT.png --reference REF.png` and `rotavg compare A B`
// end to end: a match exits 0 with one line on stdout, a difference exits 1
// (OUT kept, OUT.diff.png written, the count on stderr), a size mismatch is a
// difference said as such, and bad references or options exit 2 naming them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rotavg/render/image_compare.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

namespace fs = std::filesystem;
using render::Image;

// White with a black square of side 20 at (x, y).
Image square_at(int x, int y, int width = 64, int height = 48) {
  Image im{width, height, std::vector<unsigned char>(std::size_t(width) * height * 3, 255)};
  for (int j = y; j < y + 20; ++j)
    for (int i = x; i < x + 20; ++i)
      for (int c = 0; c < 3; ++c) im.rgb[(std::size_t(j) * width + i) * 3 + c] = 0;
  return im;
}

std::size_t red_pixels(const Image& im) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < im.rgb.size(); i += 3)
    n += im.rgb[i] == 255 && im.rgb[i + 1] == 0 && im.rgb[i + 2] == 0;
  return n;
}

class ReferenceCli : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  // `render case3.csv -o NAME --size 320x240 ARGS` (OSMesa: no display used).
  RunResult render(const std::string& name, const std::vector<std::string>& args = {}) const {
    std::vector<std::string> all{"render", dataset("case3.csv"), "-o", path(name), "--size",
                                 "320x240"};
    all.insert(all.end(), args.begin(), args.end());
    return run_rotavg(all);
  }
  std::string png(const std::string& name, const Image& im) const {
    render::write_png(im, path(name));
    return path(name);
  }
  TempDir dir_;
};

TEST_F(ReferenceCli, RenderMatchingItsReferenceExits0) {
  ASSERT_EQ(render("ref.png").exit_code, 0);
  const RunResult r = render("out.png", {"--reference", path("ref.png")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, path("out.png") + " matches " + path("ref.png") +
                       ": 0 of 76800 pixels differ (at most 40 allowed; threshold 48, radius 1)\n");
  EXPECT_TRUE(fs::exists(path("out.png")));
  EXPECT_FALSE(fs::exists(path("out.diff.png")));
}

TEST_F(ReferenceCli, RenderDifferingFromItsReferenceExits1AndWritesTheDifference) {
  ASSERT_EQ(render("ref.png").exit_code, 0);
  const RunResult r = render("out.png", {"--view", "+x", "--reference", path("ref.png")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("rotavg: " + path("out.png") + " differs from " + path("ref.png") + ": "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" of 76800 pixels differ (at most 40 allowed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("; difference: " + path("out.diff.png")), std::string::npos) << r.err;
  const Image diff = render::read_png(path("out.diff.png"));
  EXPECT_EQ(diff.width, 320);
  EXPECT_GT(red_pixels(diff), 40u);
  EXPECT_EQ(render::read_png(path("out.png")).width, 320);  // the figure is kept
  // Thresholds loose enough let the same figure pass.
  const RunResult loose = render(
      "out.png", {"--view", "+x", "--reference", path("ref.png"), "--max-differing", "76800"});
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
}

TEST_F(ReferenceCli, ASizeMismatchIsADifferenceSaidAsSuch) {
  const std::string ref = png("ref.png", square_at(0, 0, 160, 120));
  const RunResult r = render("out.png", {"--reference", ref});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the sizes differ (320x240, expected 160x120); no difference image"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("out.diff.png")));
}

TEST_F(ReferenceCli, BadReferencesAndOptionsExit2AndRenderNothing) {
  const std::string text = dir_.write("ref.txt", "not an image\n");
  std::ofstream(path("trunc.png"), std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8);
  const std::string ref = png("ref.png", square_at(0, 0, 320, 240));
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--reference", path("none.png")}, "--reference: cannot read '" + path("none.png") + "'"},
      {{"--reference", text}, "--reference: not a PNG file: '" + text + "'"},
      {{"--reference", path("trunc.png")}, "corrupt or truncated PNG file: '" + path("trunc.png")},
      {{"--reference", dir_.path().string()}, "is a directory, not a PNG file"},
      {{"--threshold", "10"}, "--threshold requires --reference"},
      {{"--reference", ref, "--threshold", "256"}, "--threshold"},
      {{"--reference", ref, "--radius", "-1"}, "--radius"},
      {{"--reference", ref, "--max-differing", "-1"}, "'-1' is not a whole number of pixels"},
  };
  for (const auto& [args, message] : cases) {
    const RunResult r = render("out.png", args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[1] << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << r.err;
    EXPECT_FALSE(fs::exists(path("out.png"))) << args[1];
  }
  // The check must not overwrite what it checks against, also through a link.
  fs::create_symlink(ref, path("link.png"));
  const RunResult self = render("link.png", {"--reference", ref});
  EXPECT_EQ(self.exit_code, 2);
  EXPECT_NE(self.err.find("-o " + path("link.png") + ": is the reference " + ref),
            std::string::npos)
      << self.err;
  fs::copy_file(ref, path("out.diff.png"));
  const RunResult diff = render("out.png", {"--reference", path("out.diff.png")});
  EXPECT_EQ(diff.exit_code, 2);
  EXPECT_NE(diff.err.find("where a difference image would be written"), std::string::npos)
      << diff.err;
  EXPECT_EQ(render::read_png(ref).rgb, square_at(0, 0, 320, 240).rgb);
  const RunResult svg = render("out.svg", {"--reference", ref});
  EXPECT_EQ(svg.exit_code, 2);
  EXPECT_NE(svg.err.find("--reference compares PNG figures, not svg"), std::string::npos)
      << svg.err;
  EXPECT_FALSE(fs::exists(path("out.svg")));
  const RunResult out = run_rotavg({"render", dataset("case3.csv"), "-o", "-", "--reference", ref});
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.err.find("is not a file the figure can be read back from"), std::string::npos)
      << out.err;
}

TEST_F(ReferenceCli, CompareOfEqualImagesExits0) {
  const std::string a = png("a.png", square_at(10, 10));
  const RunResult r = run_rotavg({"compare", a, png("b.png", square_at(10, 10))});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, path("b.png") + " matches " + a +
                       ": 0 of 3072 pixels differ (at most 40 allowed; threshold 48, radius 1)\n");
  EXPECT_TRUE(r.err.empty()) << r.err;
  // A square moved by one pixel is within the default radius.
  EXPECT_EQ(run_rotavg({"compare", a, png("c.png", square_at(11, 10))}).exit_code, 0);
}

TEST_F(ReferenceCli, CompareOfDifferentImagesExits1) {
  const std::string a = png("a.png", square_at(10, 10));
  const std::string b = png("b.png", square_at(20, 10));  // moved by half its side
  // The test suite's metric, in this process: the command uses the same one.
  const std::size_t differing =
      render::compare_images(square_at(10, 10), square_at(20, 10)).differing;
  ASSERT_GT(differing, 300u);
  RunResult r = run_rotavg({"compare", a, b});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err, "rotavg: " + b + " differs from " + a + ": " + std::to_string(differing) +
                       " of 3072 pixels differ (at most 40 allowed; threshold 48, radius 1)\n");
  r = run_rotavg({"compare", a, b, "--diff", path("d.png")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("; difference: " + path("d.png")), std::string::npos) << r.err;
  EXPECT_EQ(red_pixels(render::read_png(path("d.png"))), differing);
  EXPECT_EQ(run_rotavg({"compare", a, b, "--max-differing", std::to_string(differing)}).exit_code,
            0);
  EXPECT_EQ(run_rotavg({"compare", a, b, "--radius", "10"}).exit_code, 0);
  EXPECT_EQ(run_rotavg({"compare", a, b, "--threshold", "255"}).exit_code, 0);
  r = run_rotavg(
      {"compare", a, png("small.png", square_at(0, 0, 32, 24)), "--diff", path("e.png")});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("the sizes differ (32x24, expected 64x48)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("e.png")));
}

TEST_F(ReferenceCli, CompareOfUnreadableFilesExits2NamingThem) {
  const std::string a = png("a.png", square_at(10, 10));
  const std::string text = dir_.write("b.txt", "hello\n");
  png("b.png", square_at(20, 10));
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{a, path("none.png")}, "rotavg: cannot read '" + path("none.png") + "'"},
      {{text, a}, "rotavg: not a PNG file: '" + text + "'"},
      {{a}, "B is required"},
      {{a, a, "--diff", path("no/dir/d.png")}, "--diff " + path("no/dir/d.png")},
      {{a, a, "--radius", "11"}, "--radius"},
      {{a, path("b.png"), "--diff", a}, "--diff " + a + ": is the image " + a},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> all{"compare"};
    all.insert(all.end(), args.begin(), args.end());
    const RunResult r = run_rotavg(all);
    EXPECT_EQ(r.exit_code, 2) << message << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << r.err;
  }
  EXPECT_EQ(render::read_png(a).rgb, square_at(10, 10).rgb);  // --diff a.png left it alone
}

}  // namespace
}  // namespace rotavg::cli_test
