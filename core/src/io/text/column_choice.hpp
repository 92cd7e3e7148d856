// Columns the options name: a header name or a 1-based number, found in the
// first content line; and the lists --columns, --group-by and --group give.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rotavg::io::detail {

struct ColumnNames {
  const std::vector<std::string>& lower;  // the header's names in lower case; empty: none
  std::size_t count = 0;                  // fields of the first content line
  bool header = false;
  const std::string& file;
  long line = 0;  // of the first content line, for messages
};

// 1 to 9 decimal digits: a column number, not a name.
bool all_digits(const std::string& s);

// The 0-based column `spec` names; throws InputError naming `option`.
int locate_column(const ColumnNames& names, const std::string& spec, const std::string& option);

// "A,B,C" split at commas, each item trimmed of blanks; std::nullopt when an item is empty.
std::optional<std::vector<std::string>> split_list(const std::string& text);

// A key column and the value --group wants of it (none: any).
struct KeySpec {
  std::string column;
  std::optional<std::string> wanted;
};
// --group-by's columns, then --group's COL=VALUE pairs (a column in both
// wants the value); throws InputError for an empty name or a pair without '='.
std::vector<KeySpec> key_specs(const std::string& group_by, const std::string& group,
                               const std::string& file);

}  // namespace rotavg::io::detail
