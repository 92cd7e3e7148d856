// Files: PNG at the requested size (also 4000 x 4000), vector figures with
// text as text and SVG that parses as XML, writes through io::OutputFile that
// leave nothing behind on error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "export_internals.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/render/image_compare.hpp"
#include "rotavg/render/snapshot.hpp"
#include "snapshot_cases.hpp"
#include "svg_check.hpp"
#include "test_support/read_file.hpp"
#include "vector_text.hpp"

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

std::string slurp(const std::string& path) { return rotavg::test_support::read_file(path); }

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
  EXPECT_THROW(render_png(scene, 20, 20, "/nonexistent-dir/fig.png"), io::OutputError);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/fig.png"));
  const std::string dir = fresh_dir("bad-size");
  EXPECT_THROW(render_png(scene, -1, 10, dir + "/fig.png"), std::invalid_argument);
  EXPECT_THROW(render_png(scene, 10, 10, dir + "/fig.png"), std::invalid_argument);
  EXPECT_THROW(export_figure(scene, FigureFormat::svg, 15, 100, dir + "/fig.svg"),
               std::invalid_argument);
  EXPECT_EQ(files_in(dir), 0u);
  // A directory:
  EXPECT_THROW(export_figure(scene, FigureFormat::svg, 20, 20, dir), io::OutputError);
  EXPECT_EQ(files_in(dir), 0u);
}

// Memory: sides up to 8192, but not 8192 x 8192 (about 4 GB while rendering).
TEST(Export, SizeIsBoundedPerSideAndInAll) {
  Scene scene;
  EXPECT_THROW(render_image(scene, 8192, 8192), std::invalid_argument);
  EXPECT_THROW(render_image(scene, 4097, 4096), std::invalid_argument);
  EXPECT_THROW(render_image(scene, 100000, 100000), std::invalid_argument);
  EXPECT_NO_THROW(render_image(scene, 8192, 16));
  EXPECT_NO_THROW(render_image(scene, min_snapshot_size, min_snapshot_size));
}

TEST(Export, SymlinkIsWrittenThroughAndDevicesInPlace) {
  const std::string dir = fresh_dir("links");
  Scene scene;
  testing::snapshot_case("single-rotation").setup(scene);
  std::ofstream(dir + "/target.svg") << "old";
  fs::create_symlink("target.svg", dir + "/link.svg");
  export_figure(scene, FigureFormat::svg, 160, 120, dir + "/link.svg");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.svg"));
  EXPECT_TRUE(render_test::well_formed_svg_file(dir + "/target.svg"));
  export_figure(scene, FigureFormat::pdf, 160, 120, "/dev/null");
  render_png(scene, 160, 120, "/dev/null");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(files_in(dir), 2u);
}

TEST(Export, VectorFiguresHaveTextAsText) {
  const std::string dir = fresh_dir("vector");
  Scene scene;
  testing::snapshot_case("case3-all-methods").setup(scene);
  export_figure(scene, FigureFormat::svg, 640, 480, dir + "/fig.svg");
  export_figure(scene, FigureFormat::pdf, 640, 480, dir + "/fig.pdf");
  export_figure(scene, FigureFormat::eps, 640, 480, dir + "/fig.eps");
  const std::string svg = slurp(dir + "/fig.svg");
  EXPECT_TRUE(render_test::well_formed_xml(svg));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // The size of the PNG of the same size, in pixels (GL2PS says points).
  EXPECT_NE(svg.find("width=\"640px\" height=\"480px\" viewBox=\"0 0 640 480\">"),
            std::string::npos);
  EXPECT_NE(svg.find("ri-rv (Eq. 14-18)</text>"), std::string::npos);  // legend as text
  // The axes box: tick labels and titles as text, lines as paths.
  EXPECT_NE(svg.find(">-3</text>"), std::string::npos);
  EXPECT_NE(svg.find(">x (rad)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">z (rad)</text>"), std::string::npos);
  EXPECT_NE(svg.find("<!--  rotavg axes -->"), std::string::npos);
  // The note, two lines, as text too (GL2PS turns multi-line or '|' text into paths).
  EXPECT_EQ(svg.find("Pathified"), std::string::npos);
  EXPECT_NE(svg.find("are the same rotation; points stay at their \u03c6.</text>"),
            std::string::npos);  // typeset, UTF-8
  // The legend's swatches and the colour bar as paths: no image at all, and
  // a white rectangle (not transparency) under the figure.
  EXPECT_NE(svg.find("<!--  rotavg key -->"), std::string::npos);
  EXPECT_EQ(svg.find("<image"), std::string::npos);
  EXPECT_NE(
      svg.find("<rect x=\"0\" y=\"0\" width=\"640\" height=\"480\" fill=\"rgb(255,255,255)\"/>"),
      std::string::npos);
  // Lines and points as vector paths: the eu-svd axis line in its colour.
  const Rgb blue = method_color("eu-svd");
  const std::string stroke = "stroke=\"rgb(" + std::to_string(std::lround(255 * blue.r)) + "," +
                             std::to_string(std::lround(255 * blue.g)) + "," +
                             std::to_string(std::lround(255 * blue.b)) + ")\"";
  EXPECT_NE(svg.find(stroke), std::string::npos) << stroke;
  EXPECT_NE(svg.find("<!--  rotavg point -->"), std::string::npos);
  const std::string pdf = slurp(dir + "/fig.pdf");
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("(x (rad)) Tj"), std::string::npos);  // tick label text in PDF
  // No alpha operators or undeclared graphics states left (see repair_pdf).
  EXPECT_EQ(pdf.find(" CA\n"), std::string::npos);
  EXPECT_EQ(pdf.find("/GS10 gs"), std::string::npos);
  const std::string eps = slurp(dir + "/fig.eps");
  EXPECT_EQ(eps.rfind("%!PS-Adobe", 0), 0u);
  EXPECT_NE(eps.find("(Test case 3, all methods)"), std::string::npos);  // title as text
  EXPECT_NE(eps.find("rotavg line"), std::string::npos);                 // lines as paths
  EXPECT_NE(eps.find("(x (rad)) "), std::string::npos);                  // axis title as text
  EXPECT_EQ(files_in(dir), 3u);
  // Helvetica (PDF, EPS) has no Greek: spelt out, the degree sign in the
  // PDF's MacRoman (octal 241), and no UTF-8 byte left in either.
  EXPECT_NE(pdf.find("(Points: rotation vectors phi = theta\\341axis, theta <= pi."),
            std::string::npos);
  EXPECT_NE(pdf.find("(angle (\\241)) Tj"), std::string::npos);
  EXPECT_NE(eps.find("(angle (deg)) "), std::string::npos);
  for (const std::string* text : {&pdf, &eps})
    EXPECT_EQ(text->find("\xCF\x86"), std::string::npos);  // no raw UTF-8 phi
}

// Text for Helvetica's encodings (vector_text.hpp), one character at a time.
TEST(Export, TextIsEncodedForTheStandardFonts) {
  using detail::TextEncoding;
  EXPECT_EQ(detail::encode_text("\u03c6 \u2264 \u03c0", TextEncoding::mac_roman), "phi <= pi");
  EXPECT_EQ(detail::encode_text("angle (\u00b0)", TextEncoding::mac_roman), "angle (\\241)");
  EXPECT_EQ(detail::encode_text("angle (\u00b0)", TextEncoding::standard), "angle (deg)");
  EXPECT_EQ(detail::encode_text("0.5\u00b0", TextEncoding::standard), "0.5 deg");
  EXPECT_EQ(detail::encode_text("\u00e9t\u00e9", TextEncoding::standard), "?t?");
  EXPECT_EQ(detail::encode_text("a\xFF"
                                "b",
                                TextEncoding::standard),
            "a?b");  // not UTF-8
  EXPECT_EQ(detail::encode_text("\u03c6", TextEncoding::utf8), "\u03c6");
  // A scene's text is its own again once the export is over.
  Scene scene;
  testing::snapshot_case("case3-all-methods").setup(scene);
  const std::string dir = fresh_dir("encode-restore");
  export_figure(scene, FigureFormat::pdf, 320, 240, dir + "/fig.pdf");
  export_figure(scene, FigureFormat::svg, 320, 240, dir + "/fig.svg");
  EXPECT_NE(slurp(dir + "/fig.svg").find("\u03c6.</text>"), std::string::npos);
}

// Everything is a vector: the raster under the vectors (GL2PS's background
// pass) is blank white, while the PNG of the same scene is not.
// The samples left out (Scene::set_included) are in the vector figure as in
// the PNG: one grey dot each, smaller than the others, and the legend's count.
TEST(Export, ExcludedSamplesAreDimmedDotsInTheVectorFigure) {
  const std::string dir = fresh_dir("excluded");
  Scene scene;
  testing::snapshot_case("case2-excluded").setup(scene);
  const std::size_t left_out =
      std::size_t(std::count(scene.included().begin(), scene.included().end(), false));
  ASSERT_GT(left_out, 7u);  // the eight planted, maybe one more
  export_figure(scene, FigureFormat::svg, 640, 480, dir + "/fig.svg");
  const std::string svg = slurp(dir + "/fig.svg");
  EXPECT_TRUE(render_test::well_formed_xml(svg));
  const Rgb c = excluded_color();
  char grey[64];
  std::snprintf(grey, sizeof grey, "rgb(%d,%d,%d)", int(std::lround(255 * c.r)),
                int(std::lround(255 * c.g)), int(std::lround(255 * c.b)));
  std::size_t dots = 0;
  for (std::size_t at = svg.find(grey); at != std::string::npos; at = svg.find(grey, at + 1))
    ++dots;
  EXPECT_EQ(dots, left_out + 1) << grey;  // and the legend's swatch
  EXPECT_NE(svg.find(std::to_string(scene.included().size() - left_out) + " of " +
                     std::to_string(scene.included().size()) + " samples averaged"),
            std::string::npos);
}

TEST(Export, VectorFigureCarriesNoRaster) {
  Scene scene;
  testing::snapshot_case("case2-residual").setup(scene);  // legend and colour bar
  const int w = 640, h = 480;
  const Image background = detail::render_export_background(scene, w, h);
  const Image png = render_image(scene, w, h);
  auto non_white = [&](const Image& im) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < im.rgb.size(); ++i) n += im.rgb[i] != 255;
    return n;
  };
  EXPECT_EQ(non_white(background), 0u);
  EXPECT_GT(non_white(png), 20000u);
}

TEST(Export, SvgTitleWithMarkupCharactersIsValidXml) {
  const std::string dir = fresh_dir("svg-escape");
  Scene scene;
  testing::snapshot_case("single-rotation").setup(scene);
  SceneOptions o = scene.options();
  o.title = "a < b & c > d";
  scene.set_options(o);
  export_figure(scene, FigureFormat::svg, 320, 240, dir + "/fig.svg");
  const std::string svg = slurp(dir + "/fig.svg");
  EXPECT_TRUE(render_test::well_formed_xml(svg));
  EXPECT_NE(svg.find(">a &lt; b &amp; c &gt; d</text>"), std::string::npos);
}

// A title from a file name need not be UTF-8, and may hold control
// characters: the scene repairs it, and the SVG stays well-formed.
TEST(Export, SvgTitleThatIsNotTextIsRepaired) {
  const std::string dir = fresh_dir("svg-repair");
  Scene scene;
  testing::snapshot_case("single-rotation").setup(scene);
  SceneOptions o = scene.options();
  o.title = "caf\xE9 \x01 \xC3";
  scene.set_options(o);
  EXPECT_EQ(scene.options().title, "caf\xEF\xBF\xBD \xEF\xBF\xBD \xEF\xBF\xBD");
  export_figure(scene, FigureFormat::svg, 320, 240, dir + "/fig.svg");
  const std::string svg = slurp(dir + "/fig.svg");
  EXPECT_TRUE(render_test::well_formed_xml(svg));
  EXPECT_NE(svg.find(">caf\xEF\xBF\xBD \xEF\xBF\xBD \xEF\xBF\xBD</text>"), std::string::npos);
}

}  // namespace
}  // namespace rotavg::render
