// What the columns of a data set file mean: found once from the options and
// the first content line (header or first row), then used for every row.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/text/read_diagnostics.hpp"
#include "io/text/read_text.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/io/rotation_format.hpp"

namespace rotavg::io::detail {

struct Column {
  enum class Role : unsigned char { ignore, component, weight, label };
  Role role = Role::ignore;
  int component = 0;  // canonical index, for Role::component
  std::string name;   // for messages: the header name, else the component's name
  bool time = false;  // also parsed as the sample's time (a label column may be it too)
  int key = -1;       // its place in the row's group key (ReadOptions::group_by); -1: none
};

struct Layout {
  RotationFormat format;
  Dialect dialect;
  std::vector<Column> columns;  // one per field of every data row
  double angle_scale = 1.0;     // pi/180 with --degrees
  bool orthonormalize = false;
  bool weighted = false;
  bool labelled = false;
  long header_line = 0;                // 0: no header
  std::size_t data_offset = 0;         // byte offset in the text of the first line after the header
  long data_line = 1;                  // line number at data_offset
  long weight_line = 0;                // where the weight column is set (header or first row)
  long weight_field_column = 0;        // 1-based byte column of its field in that line
  std::string weight_name;             // its header name, else "column N"
  bool timed = false;                  // a column holds the times
  std::string time_name;               // its header name, else "column N"
  bool time_is_frame = false;          // the column is `frame`: frame numbers, not seconds
  std::vector<std::string> header;     // the header's names as written; empty: no header
  bool drop_missing = false;           // ReadOptions::drop_missing
  bool skip_invalid = false;           // ReadOptions::skip_invalid
  std::vector<std::string> key_names;  // the key columns (--group-by, then --group's)
  // Per key column: the value --group wants (rows with another are skipped), or none.
  std::vector<std::optional<std::string>> key_wanted;
  bool keyed() const { return !key_names.empty(); }
};

// Throws InputError (empty input, unknown format or column, ambiguous columns).
// `text` starts at line 1 (any byte order mark already removed).
Layout make_layout(std::string_view text, const std::string& file, const ReadOptions& options,
                   Warnings& warnings);

}  // namespace rotavg::io::detail
