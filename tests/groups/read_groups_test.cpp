// The text reader's --columns, --drop-missing, --skip-invalid, --group-by and
// --group (io::RowGroups, io::DroppedRows), on small tables and on one large
// enough to be read in two halves on two threads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "test_support/temp_dir.hpp"

namespace {

using rotavg::io::InputError;
using rotavg::io::parse_rotations;
using rotavg::io::ReadOptions;
using rotavg::io::ReadResult;

ReadOptions drill_options() {
  ReadOptions o;
  o.format = "quat-wxyz";
  o.columns = "Q1,Q2,Q3,Q4";
  return o;
}

const char* kDrill =
    "Subject,Joint,Q1,Q2,Q3,Q4\n"
    "1,a,1,0,0,0\n"
    "1,b,NA,NA,NA,NA\n"
    "2,a,0,1,0,0\n"
    "1,a,0,0,1,0\n"
    "2,a,,0,0,1\n"
    "1,b,nan,0,0,1\n";

std::string message_of(const std::string& text, const ReadOptions& o) {
  try {
    parse_rotations(text, "t.csv", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(ReadGroups, ColumnsNameTheRotationColumnsByNameOrNumber) {
  ReadOptions o = drill_options();
  o.drop_missing = true;
  const ReadResult by_name = parse_rotations(kDrill, "t.csv", o);
  o.columns = "3,4,5,6";
  const ReadResult by_number = parse_rotations(kDrill, "t.csv", o);
  ASSERT_EQ(by_name.set.size(), 3u);
  ASSERT_EQ(by_number.set.size(), 3u);
  EXPECT_EQ(by_name.set.rotations[1].coeffs(), by_number.set.rotations[1].coeffs());
  EXPECT_EQ(by_name.set.rotations[1].x(), 1.0);  // Q2 is x in quat-wxyz
  // Named in another order, the components follow the names given.
  o.columns = "Q2,Q1,Q3,Q4";
  EXPECT_EQ(parse_rotations(kDrill, "t.csv", o).set.rotations[1].w(), 1.0);
}

TEST(ReadGroups, ColumnsRefusalsNameTheColumn) {
  ReadOptions o = drill_options();
  o.columns = "Q1,Q2,Q3,Q9";
  EXPECT_NE(message_of(kDrill, o).find("--columns 'Q9': no such column"), std::string::npos)
      << message_of(kDrill, o);
  o.columns = "Q1,Q2,Q3";
  EXPECT_NE(message_of(kDrill, o).find("quat-wxyz needs 4 rotation columns, the file has 3"),
            std::string::npos)
      << message_of(kDrill, o);
  o.columns = "Q1,Q1,Q3,Q4";
  EXPECT_NE(message_of(kDrill, o).find("named twice"), std::string::npos);
  // Without --columns the other columns count as rotation columns: today's message.
  EXPECT_NE(message_of(kDrill, ReadOptions{}).find("6 columns"), std::string::npos)
      << message_of(kDrill, ReadOptions{});
}

TEST(ReadGroups, MissingCellsAreAnErrorUnlessDropped) {
  const std::string refused = message_of(kDrill, drill_options());
  EXPECT_NE(refused.find("t.csv:3:5: malformed number 'NA'"), std::string::npos) << refused;
  ReadOptions o = drill_options();
  o.drop_missing = true;
  const ReadResult r = parse_rotations(kDrill, "t.csv", o);
  EXPECT_EQ(r.set.size(), 3u);
  EXPECT_EQ(r.dropped.missing, 3u);  // NA, empty, nan
  EXPECT_EQ(r.dropped.invalid, 0u);
  EXPECT_EQ(r.dropped.missing_lines, (std::vector<long>{3, 6, 7}));
  EXPECT_FALSE(r.groups.has_value());
}

TEST(ReadGroups, AnInfiniteValueIsNotMissing) {
  ReadOptions o = drill_options();
  o.drop_missing = true;
  const std::string text = "Subject,Joint,Q1,Q2,Q3,Q4\n1,a,inf,0,0,0\n";
  EXPECT_NE(message_of(text, o).find("not a finite number 'inf'"), std::string::npos)
      << message_of(text, o);
}

TEST(ReadGroups, RowsThatAreNotRotationsAreAnErrorUnlessSkipped) {
  const std::string text =
      "g,r11,r12,r13,r21,r22,r23,r31,r32,r33\n"
      "x,1,0,0,0,1,0,0,0,1\n"
      "x,1,0,0,0,1,0,0,0,-1\n"  // a reflection
      "y,2,0,0,0,1,0,0,0,1\n"   // not orthonormal
      "y,0,1,0,-1,0,0,0,0,1\n";
  EXPECT_NE(message_of(text, {}).find("t.csv:3:"), std::string::npos);
  ReadOptions o;
  o.skip_invalid = true;
  o.group_by = "g";
  const ReadResult r = parse_rotations(text, "t.csv", o);
  EXPECT_EQ(r.set.size(), 2u);
  EXPECT_EQ(r.dropped.invalid, 2u);
  EXPECT_EQ(r.dropped.invalid_lines, (std::vector<long>{3, 4}));
  ASSERT_TRUE(r.groups);
  EXPECT_EQ(r.groups->invalid, (std::vector<std::size_t>{1, 1}));
  EXPECT_EQ(r.groups->of_sample, (std::vector<std::uint32_t>{0, 1}));
}

TEST(ReadGroups, KeysAreTheCellsInOrderOfFirstAppearance) {
  ReadOptions o = drill_options();
  o.drop_missing = true;
  o.group_by = "Joint,Subject";
  const ReadResult r = parse_rotations(kDrill, "t.csv", o);
  ASSERT_TRUE(r.groups);
  const rotavg::io::RowGroups& g = *r.groups;
  EXPECT_EQ(g.columns, (std::vector<std::string>{"Joint", "Subject"}));
  ASSERT_EQ(g.size(), 3u);  // (a,1), (b,1) with no row kept, (a,2)
  EXPECT_EQ(g.keys[0], (std::vector<std::string>{"a", "1"}));
  EXPECT_EQ(g.keys[1], (std::vector<std::string>{"b", "1"}));
  EXPECT_EQ(g.keys[2], (std::vector<std::string>{"a", "2"}));
  EXPECT_EQ(g.of_sample, (std::vector<std::uint32_t>{0, 2, 0}));
  EXPECT_EQ(g.missing, (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ(rotavg::io::key_text(g, 1), "Joint=b, Subject=1");
}

TEST(ReadGroups, GroupKeepsOneGroupsRows) {
  ReadOptions o = drill_options();
  o.drop_missing = true;
  o.group = "Subject=1,Joint=a";
  const ReadResult r = parse_rotations(kDrill, "t.csv", o);
  EXPECT_EQ(r.set.size(), 2u);
  EXPECT_EQ(r.dropped.missing, 0u);  // rows of other groups are not counted
  o.group = "Subject=3";
  EXPECT_NE(message_of(kDrill, o).find("--group: no data row has that key"), std::string::npos);
  o.group = "Subject";
  EXPECT_NE(message_of(kDrill, o).find("give COL=VALUE"), std::string::npos);
  o.group = "";
  o.group_by = "Q1";
  EXPECT_NE(message_of(kDrill, o).find("holds rotations or weights"), std::string::npos);
}

TEST(ReadGroups, EveryRowDroppedIsSaid) {
  ReadOptions o = drill_options();
  o.drop_missing = true;
  EXPECT_NE(message_of("Subject,Joint,Q1,Q2,Q3,Q4\n1,a,NA,NA,NA,NA\n", o)
                .find("every data row was dropped (1 missing, 0 not rotations)"),
            std::string::npos);
}

// Over 1 MiB: two halves on two threads, merged in file order (keys seen first
// in the second half come after all of the first's; its lines renumbered).
TEST(ReadGroups, TwoHalvesMergeInFileOrder) {
  std::string text = "g,qw,qx,qy,qz\n";
  const int rows = 60000;
  for (int i = 0; i < rows; ++i) {
    const int g = i < rows / 2 ? i % 7 : 7 + i % 5;  // the second half brings 5 new groups
    if (i >= rows / 2 && i % 1000 == 999) {
      text += "k" + std::to_string(g) + ",NA,0,0,0\n";
    } else {
      text += "k" + std::to_string(g) + ",0.5,0.5,0.5,0.5\n";
    }
  }
  text += "k0,1,0,0,0\n";
  ASSERT_GT(text.size(), 1u << 20);
  ReadOptions o;
  o.drop_missing = true;
  o.group_by = "g";
  const rotavg::test_support::TempDir dir;
  const ReadResult r = rotavg::io::read_rotations(dir.write("t.csv", text), o);
  ASSERT_TRUE(r.groups);
  ASSERT_EQ(r.groups->size(), 12u);
  for (int g = 0; g < 12; ++g) EXPECT_EQ(r.groups->keys[g][0], "k" + std::to_string(g));
  EXPECT_EQ(r.dropped.missing, 30u);
  EXPECT_EQ(r.dropped.missing_lines, (std::vector<long>{31001, 32001, 33001, 34001, 35001}));
  ASSERT_EQ(r.groups->of_sample.size(), r.set.size());
  EXPECT_EQ(r.groups->of_sample.back(), 0u);
  std::size_t missing = 0;
  for (std::size_t m : r.groups->missing) missing += m;
  EXPECT_EQ(missing, 30u);
  // The same as from memory.
  const ReadResult m = parse_rotations(text, "t.csv", o);
  EXPECT_EQ(m.groups->of_sample, r.groups->of_sample);
  EXPECT_EQ(m.groups->missing, r.groups->missing);
}

}  // namespace
