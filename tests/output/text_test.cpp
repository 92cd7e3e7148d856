// Figure text checks: strict UTF-8 and the characters XML 1.0 allows.
#include "rotavg/core/text.hpp"

#include <gtest/gtest.h>

namespace rotavg {
namespace {

TEST(Text, ValidTextHasNoFault) {
  for (const char* ok : {"", "plain", "tab\tand\nnewline\r", "\xCF\x86 = \xCE\xB8 n",
                         "\xE2\x82\xAC", "\xF0\x9F\x98\x80", "\x7F"}) {
    EXPECT_FALSE(find_text_fault(ok).has_value()) << ok;
    EXPECT_EQ(repair_text(ok), ok);
  }
}

TEST(Text, FaultsAreFoundAtTheirOffset) {
  const auto expect_fault = [](const std::string& text, std::size_t offset,
                               const std::string& what) {
    const auto f = find_text_fault(text);
    ASSERT_TRUE(f.has_value()) << text;
    EXPECT_EQ(f->offset, offset) << text;
    EXPECT_EQ(f->what, what) << text;
  };
  expect_fault("ab\xFF", 2, "invalid UTF-8 byte 0xFF");
  expect_fault("\xC3", 0, "invalid UTF-8 byte 0xC3");              // truncated
  expect_fault("\xC0\xAF", 0, "invalid UTF-8 byte 0xC0");          // overlong '/'
  expect_fault("\xE0\x80\xAF", 0, "invalid UTF-8 byte 0xE0");      // overlong
  expect_fault("\xED\xA0\x80", 0, "invalid UTF-8 byte 0xED");      // surrogate
  expect_fault("\xF4\x90\x80\x80", 0, "invalid UTF-8 byte 0xF4");  // past U+10FFFF
  expect_fault("x\x01y", 1, "control character U+0001");
  expect_fault(std::string("a\0b", 3), 1, "control character U+0000");
  expect_fault("\xEF\xBF\xBF", 0, "control character U+FFFF");
}

TEST(Text, RepairReplacesEachFaultWithTheReplacementCharacter) {
  EXPECT_EQ(repair_text("a\xFF"
                        "b"),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(repair_text("\xC3"), "\xEF\xBF\xBD");
  EXPECT_EQ(repair_text("x\x01y\x1B"), "x\xEF\xBF\xBDy\xEF\xBF\xBD");
  EXPECT_EQ(repair_text("\xE2\x82"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // two stray bytes
  EXPECT_FALSE(find_text_fault(repair_text("\xFF\xFE\x80 ok \x02")).has_value());
}

}  // namespace
}  // namespace rotavg
