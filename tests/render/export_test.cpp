// Files: PNG at the requested size (also 4000 x 4000), vector figures with
// text as text, atomic writes that leave nothing behind on error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rotavg/render/image_compare.hpp"
#include "rotavg/render/snapshot.hpp"
#include "snapshot_cases.hpp"

namespace rotavg::render {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t files_in(const std::string& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Export, PngHasTheRequestedSizeAndNoTemporaryIsLeft) {
  const std::string dir = fresh_dir("png");
  Scene scene;
  testing::snapshot_case("case3-all-methods").setup(scene);
  render_png(scene, 321, 123, dir + "/fig.png");
  const Image im = read_png(dir + "/fig.png");
  EXPECT_EQ(im.width, 321);
  EXPECT_EQ(im.height, 123);
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(Export, LargePng4000) {
  const std::string dir = fresh_dir("large");
  Scene scene;
  testing::snapshot_case("case2-residual").setup(scene);
  render_png(scene, 4000, 4000, dir + "/big.png");
  const Image im = read_png(dir + "/big.png");
  EXPECT_EQ(im.width, 4000);
  EXPECT_EQ(im.height, 4000);
  std::size_t dark = 0;  // text and points were drawn, not just background
  for (std::size_t i = 0; i < im.rgb.size(); i += 3) dark += im.rgb[i] < 128;
  EXPECT_GT(dark, 20000u);
}

TEST(Export, UnwritableDirectoryLeavesNothing) {
  Scene scene;
  EXPECT_THROW(render_png(scene, 10, 10, "/nonexistent-dir/fig.png"), std::runtime_error);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/fig.png"));
  const std::string dir = fresh_dir("bad-size");
  EXPECT_THROW(render_png(scene, -1, 10, dir + "/fig.png"), std::invalid_argument);
  EXPECT_EQ(files_in(dir), 0u);
}

TEST(Export, VectorFiguresHaveTextAsText) {
  const std::string dir = fresh_dir("vector");
  Scene scene;
  testing::snapshot_case("case3-all-methods").setup(scene);
  export_vector(scene, Format::svg, 640, 480, dir + "/fig.svg");
  export_vector(scene, Format::pdf, 640, 480, dir + "/fig.pdf");
  export_vector(scene, Format::eps, 640, 480, dir + "/fig.eps");
  const std::string svg = slurp(dir + "/fig.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("ri-rv (Eq. 14-18)</text>"), std::string::npos);  // legend as text
  EXPECT_NE(svg.find("data:image/png;base64,"), std::string::npos);    // raster axes box
  // Lines and points as vector paths: the eu-svd axis line in its colour.
  const Rgb blue = method_color("eu-svd");
  const std::string stroke = "stroke=\"rgb(" + std::to_string(std::lround(255 * blue.r)) + "," +
                             std::to_string(std::lround(255 * blue.g)) + "," +
                             std::to_string(std::lround(255 * blue.b)) + ")\"";
  EXPECT_NE(svg.find(stroke), std::string::npos) << stroke;
  EXPECT_NE(svg.find("<!--  rotavg point -->"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/fig.pdf").rfind("%PDF", 0), 0u);
  const std::string eps = slurp(dir + "/fig.eps");
  EXPECT_EQ(eps.rfind("%!PS-Adobe", 0), 0u);
  EXPECT_NE(eps.find("(Test case 3, all methods)"), std::string::npos);  // title as text
  EXPECT_NE(eps.find("rotavg line"), std::string::npos);                 // lines as paths
  EXPECT_EQ(files_in(dir), 3u);
}

}  // namespace
}  // namespace rotavg::render
