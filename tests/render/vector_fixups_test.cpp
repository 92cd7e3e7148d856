// The repairs of GL2PS output: SVG text escaping, PDF alpha operators.
#include "vector_fixups.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "svg_check.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg::render::detail {
namespace {

TEST(EscapeSvgText, EscapesOnlyTextContent) {
  const std::string in =
      "<svg><g><text x=\"1\" y=\"2\">a < b & c > d</text><path d=\"M 0 0\"/>"
      "<text fill=\"#000\">plain</text></g></svg>";
  EXPECT_EQ(escape_svg_text(in),
            "<svg><g><text x=\"1\" y=\"2\">a &lt; b &amp; c &gt; d</text><path d=\"M 0 0\"/>"
            "<text fill=\"#000\">plain</text></g></svg>");
  EXPECT_EQ(escape_svg_text("<svg/>"), "<svg/>");
  EXPECT_TRUE(rotavg::render_test::well_formed_xml(escape_svg_text(in)));
}

TEST(EscapeSvgText, RepairsTextThatIsNotUtf8OrHoldsControls) {
  const std::string in =
      "<svg><text>\xFF a\x01"
      "b \xC3</text><text>\xCF\x86</text></svg>";
  EXPECT_FALSE(rotavg::render_test::well_formed_xml(in));
  const std::string out = escape_svg_text(in);
  EXPECT_EQ(out,
            "<svg><text>\xEF\xBF\xBD a\xEF\xBF\xBD"
            "b \xEF\xBF\xBD</text><text>\xCF\x86</text></svg>");
  EXPECT_TRUE(rotavg::render_test::well_formed_xml(out));
}

TEST(SvgSizeInPixels, SetsTheRootsSizeOnly) {
  const std::string in =
      "<?xml version=\"1.0\"?>\n<svg xmlns=\"x\"\n     width=\"640pt\" height=\"480pt\" "
      "viewBox=\"0 0 640 480\">\n<g><rect x=\"0\" width=\"640\" height=\"480\"/></g></svg>";
  EXPECT_EQ(svg_size_in_pixels(in, 640, 480),
            "<?xml version=\"1.0\"?>\n<svg xmlns=\"x\"\n     width=\"640px\" height=\"480px\" "
            "viewBox=\"0 0 640 480\">\n<g><rect x=\"0\" width=\"640\" height=\"480\"/></g></svg>");
  EXPECT_EQ(svg_size_in_pixels("no root", 1, 2), "no root");
}

TEST(RepairPdf, BlanksUndeclaredStatesAndAlphaKeepingEveryOffset) {
  const test_support::TempDir dir("repair-pdf");
  const std::string path = dir.path("rotavg-repair-pdf-test.pdf");
  const std::string in =
      "%PDF-1.4\n/GSa gs\n/GS340 gs\nq\n0.86 0.86 0.88 RG\n1.00 CA\n0.50 ca\n320.50 529.53 m\n"
      "Q\n/ExtGState\n<<\n/GSa 7 0 R\n>>\n";
  dir.write("rotavg-repair-pdf-test.pdf", in);
  repair_pdf(path);
  const std::string got = rotavg::test_support::read_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(got.size(), in.size());
  EXPECT_NE(got.find("/GSa gs\n"), std::string::npos);  // declared: kept
  EXPECT_EQ(got.find("/GS340 gs"), std::string::npos);
  EXPECT_EQ(got.find(" CA\n"), std::string::npos);
  EXPECT_EQ(got.find(" ca\n"), std::string::npos);
  EXPECT_NE(got.find("0.86 0.86 0.88 RG\n"), std::string::npos);  // colour kept
  EXPECT_EQ(got.find("320.50 529.53 m"), in.find("320.50 529.53 m"));
}

}  // namespace
}  // namespace rotavg::render::detail
