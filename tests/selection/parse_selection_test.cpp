// The command-line forms of a selection and their messages.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rotavg/core/selection.hpp"

namespace rotavg {
namespace {

template <typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

TEST(ParseSelection, RowRanges) {
  const RowRange r = parse_row_range("2:5");
  EXPECT_EQ(r.begin, 2u);
  ASSERT_TRUE(r.end);
  EXPECT_EQ(*r.end, 5u);
  EXPECT_FALSE(parse_row_range("3:").end);
  EXPECT_EQ(parse_row_range(":7").begin, 0u);
  EXPECT_EQ(message_of([] { parse_row_range("5:2"); }), "--rows 5:2: the end is before the start");
  EXPECT_EQ(message_of([] { parse_row_range("4:4"); }),
            "--rows 4:4: the range is empty (the end row is excluded)");
  EXPECT_EQ(message_of([] { parse_row_range("-1:4"); }),
            "--rows -1:4: '-1' is not a row number (0, 1, 2, ...)");
  EXPECT_EQ(message_of([] { parse_row_range("7"); }),
            "--rows 7: expected A:B (0-based rows, end excluded), A: or :B");
  EXPECT_NE(message_of([] { parse_row_range("1:99999999999999999999999"); }).find("too large"),
            std::string::npos);
}

TEST(ParseSelection, TimeRanges) {
  const TimeRange t = parse_time_range("2.5:");
  EXPECT_EQ(t.from, 2.5);
  EXPECT_TRUE(std::isinf(t.to) && t.to > 0);
  const TimeRange u = parse_time_range(":1e-3");
  EXPECT_TRUE(std::isinf(u.from) && u.from < 0);
  EXPECT_EQ(u.to, 1e-3);
  EXPECT_EQ(parse_time_range("-1:-1").from, -1.0);  // one instant is a range
  EXPECT_EQ(message_of([] { parse_time_range("3:1"); }), "--time 3:1: the end is before the start");
  EXPECT_EQ(message_of([] { parse_time_range("a:1"); }),
            "--time a:1: 'a' is not a time in seconds");
  EXPECT_EQ(message_of([] { parse_time_range("nan:1"); }),
            "--time nan:1: 'nan' is not a finite number");
}

TEST(ParseSelection, AngleAboutADirectionOrAMethod) {
  const AngleAbout a = parse_angle_about("0,-2,0", AngleSign::negative);
  ASSERT_TRUE(a.axis);
  EXPECT_EQ(*a.axis, Vec3(0, -1, 0));
  EXPECT_EQ(a.sign, AngleSign::negative);
  const AngleAbout m = parse_angle_about("ri-rv", AngleSign::positive);
  EXPECT_FALSE(m.axis);
  EXPECT_EQ(m.method, "ri-rv");
  EXPECT_EQ(message_of([] { parse_angle_about("0,0,0", AngleSign::positive); }),
            "--angle-about 0,0,0: the direction has no length (or one too large)");
  EXPECT_EQ(message_of([] { parse_angle_about("1,2", AngleSign::positive); }),
            "--angle-about 1,2: a direction has three components X,Y,Z");
  EXPECT_EQ(message_of([] { parse_angle_about("1,2,3,4", AngleSign::positive); }),
            "--angle-about 1,2,3,4: a direction has three components X,Y,Z");
  EXPECT_EQ(message_of([] { parse_angle_about("1,x,3", AngleSign::positive); }),
            "--angle-about 1,x,3: 'x' is not a number");
  EXPECT_NE(message_of([] {
              parse_angle_about("ri-xx", AngleSign::positive);
            }).find("--angle-about ri-xx: neither a direction X,Y,Z nor a method id (eu-svd"),
            std::string::npos);
}

}  // namespace
}  // namespace rotavg

namespace rotavg {
namespace {

TEST(ParseSelection, RowListsAndTheirMasks) {
  const std::vector<bool> mask = row_mask(parse_row_list("3, 17,20:25,8:"), 10 + 20);
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) rows.push_back(i);
  std::vector<std::size_t> want = {3};
  for (std::size_t i = 8; i < 30; ++i) want.push_back(i);
  EXPECT_EQ(rows, want);
  EXPECT_EQ(message_of([] { row_mask(parse_row_list("3,12"), 10); }),
            "--exclude-rows: row 12 is past the end (the set has 10 samples, rows 0 to 9)");
  EXPECT_EQ(message_of([] { parse_row_list("3,,4"); }),
            "--exclude-rows 3,,4: expected rows and ranges like 3,17,20:25");
  EXPECT_EQ(message_of([] { parse_row_list("5:5"); }),
            "--exclude-rows 5:5: the range 5:5 is empty (the end row is excluded)");
  EXPECT_EQ(message_of([] { parse_row_list("x"); }),
            "--exclude-rows x: 'x' is not a row number (0, 1, 2, ...)");
  EXPECT_EQ(message_of([] { parse_row_list(":4"); }),
            "--exclude-rows :4: a range needs its first row (A:B or A:)");
}

TEST(ParseSelection, RowListTextReadsBackToTheSameMask) {
  std::vector<bool> mask(40, false);
  for (std::size_t i : {3, 17, 18, 20, 21, 22, 23, 24, 39}) mask[i] = true;
  EXPECT_EQ(row_list_text(mask), "3,17,18,20:25,39");
  EXPECT_EQ(row_mask(parse_row_list(row_list_text(mask)), mask.size()), mask);
  EXPECT_EQ(row_list_text(std::vector<bool>(5, false)), "");
  EXPECT_EQ(row_list_text(std::vector<bool>(5, true)), "0:5");
}

}  // namespace
}  // namespace rotavg
