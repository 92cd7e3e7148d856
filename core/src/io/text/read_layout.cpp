#include "io/text/read_layout.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>

#include "io/text/column_choice.hpp"
#include "io/text/first_line.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
namespace {

bool is_number(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  return parse_double(text.data(), end, v) == end;
}

bool has_digit(const std::string& s) {
  for (char c : s) {
    if (c >= '0' && c <= '9') return true;
  }
  return false;
}

class LayoutBuilder {
 public:
  LayoutBuilder(const std::string& file, const ReadOptions& options, Warnings& warnings)
      : file_(file), options_(options), warnings_(warnings) {}

  Layout build(std::string_view text) {
    std::optional<RotationFormat> given = given_format();
    const std::optional<ContentLine> first = first_content_line(text, file_);
    if (!first) throw InputError(file_, 0, 0, "empty input (no data rows)");
    if (first->end - first->begin > kMaxLineBytes)
      throw InputError(file_, first->line, kTooLongColumn, too_long_message());
    const std::string_view line = text.substr(first->begin, first->end - first->begin);
    layout_.dialect = dialect_of(line);
    Diag err;
    std::optional<std::vector<LineField>> fields = split_line(
        line.data(), line.data() + line.size(), layout_.dialect, err, first->end < text.size());
    if (!fields) throw InputError(file_, first->line, err.column, err.message);
    fields_ = std::move(*fields);

    header_ = is_header();
    where_ = first->line;
    if (header_) {
      layout_.header_line = first->line;
      layout_.data_offset = std::min(first->end + 1, text.size());
      layout_.data_line = first->line + 1;
      for (const LineField& f : fields_) {
        names_.push_back(lower_ascii(f.text));
        layout_.header.push_back(f.text);
      }
      refuse_duplicate_names();
    } else {
      layout_.data_offset = first->begin;
      layout_.data_line = first->line;
      refuse_text_in_first_row();
    }
    layout_.columns.resize(fields_.size());
    for (std::size_t i = 0; i < fields_.size(); ++i) {  // until set_role names them
      layout_.columns[i].name = header_ && !fields_[i].text.empty() ? fields_[i].text : "unused";
    }

    // A column named `weight` is the weights unless the options say otherwise:
    // a file that holds weights is not averaged as if it did not.
    // Columns the options name come first; the names rotavg knows take what is left.
    const bool no_weights = lower_ascii(options_.weights_column) == "none";
    if (!no_weights) weight_col_ = find_column(options_.weights_column, "--weights");
    label_col_ = find_column(options_.label_column, "--label");
    if (weight_col_ < 0 && !no_weights && header_)
      weight_col_ = named_column({"weight", "weights"});
    if (label_col_ < 0 && header_) label_col_ = named_column({"label", "time"});
    if (weight_col_ >= 0 && weight_col_ == label_col_) {
      throw InputError(file_, where_, 0, "the weight and the label column are the same");
    }
    if (weight_col_ >= 0) {
      set_role(weight_col_, Column::Role::weight, 0, "weight");
      layout_.weight_line = where_;
      layout_.weight_field_column = fields_[static_cast<std::size_t>(weight_col_)].column;
      layout_.weight_name = header_ ? fields_[static_cast<std::size_t>(weight_col_)].text
                                    : "column " + std::to_string(weight_col_ + 1);
    }
    if (label_col_ >= 0) set_role(label_col_, Column::Role::label, 0, "label");
    layout_.weighted = weight_col_ >= 0;
    layout_.labelled = label_col_ >= 0;
    choose_time_column();
    choose_given_columns();

    if (!given_cols_.empty() || !(header_ && map_by_name(given))) map_by_position(given);
    choose_key_columns();
    finish_options();
    return layout_;
  }

 private:
  std::optional<RotationFormat> given_format() const {
    const std::string low = lower_ascii(options_.format);
    if (low.empty() || low == "auto") return std::nullopt;
    std::optional<RotationFormat> f = parse_rotation_format(options_.format);
    if (!f) {
      throw InputError(file_, 0, 0,
                       "unknown format '" + options_.format + "' (formats: auto, " +
                           rotation_format_list() + ")");
    }
    return f;
  }

  // The times: the column --time-column names, else `time`, `t` or `frame`
  // (a `time` column may be the label as well: labels stay labels).
  void choose_time_column() {
    const std::string spec = lower_ascii(options_.time_column);
    if (spec == "none") return;
    time_col_ = find_column(options_.time_column, "--time-column");
    for (const char* name : {"time", "t", "frame"}) {
      for (std::size_t i = 0; i < names_.size() && time_col_ < 0; ++i) {
        if (names_[i] == name && static_cast<int>(i) != weight_col_)
          time_col_ = static_cast<int>(i);
      }
    }
    if (time_col_ < 0) return;
    if (time_col_ == weight_col_)
      throw InputError(file_, where_, 0, "the weight and the time column are the same");
    Column& c = layout_.columns[static_cast<std::size_t>(time_col_)];
    if (time_col_ != label_col_) set_role(time_col_, Column::Role::ignore, 0, "time");
    c.time = true;
    layout_.timed = true;
    layout_.time_name = header_ ? fields_[static_cast<std::size_t>(time_col_)].text
                                : "column " + std::to_string(time_col_ + 1);
    layout_.time_is_frame = header_ && names_[static_cast<std::size_t>(time_col_)] == "frame";
  }

  // The label column given by number holds text in every row.
  long label_number() const {
    return all_digits(options_.label_column) ? std::stol(options_.label_column) : 0;
  }

  // Whether `name` (lower case) is a column name rotavg knows, or one the
  // options name.
  bool known_name(const std::string& name) const {
    if (name.empty()) return false;
    if (name == "weight" || name == "weights" || name == "label" || name == "time" || name == "t" ||
        name == "frame")
      return true;
    for (const std::string* spec :
         {&options_.weights_column, &options_.label_column, &options_.time_column}) {
      if (!all_digits(*spec) && name == lower_ascii(*spec)) return true;
    }
    for (const std::string* list : {&options_.columns, &options_.group_by}) {
      for (const std::string& item : split_list(*list).value_or(std::vector<std::string>{})) {
        if (!all_digits(item) && name == lower_ascii(item)) return true;
      }
    }
    for (RotationKind kind : {RotationKind::matrix, RotationKind::quat, RotationKind::rotvec,
                              RotationKind::axis_angle, RotationKind::euler}) {
      for (const std::vector<std::string>& accepted : component_names(kind)) {
        for (const std::string& a : accepted) {
          if (name == a) return true;
        }
      }
    }
    return false;
  }

  // The first content line is a header when its fields look like names: one
  // of them is a known column name, or none of them reads as a number. A
  // first row with one typo (`1O` for `10`) is a data row, and its bad field
  // an error, not a header silently dropped.
  bool is_header() const {
    bool text = false, number = false;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const std::string& t = fields_[i].text;
      if (static_cast<long>(i) + 1 == label_number() || t.empty()) continue;
      if (known_name(lower_ascii(t))) return true;
      (is_number(t) ? number : text) = true;
    }
    return text && !number;
  }

  void refuse_duplicate_names() const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      for (std::size_t j = 0; j < i && !names_[i].empty(); ++j) {
        if (names_[j] == names_[i]) {
          throw InputError(file_, where_, fields_[i].column,
                           "duplicate column name " + quoted_snippet(fields_[i].text) +
                               " (also column " + std::to_string(j + 1) + "): which one is meant?");
        }
      }
    }
  }

  // No header: every field but the label column must be a number (or empty,
  // which the row parser reports as a missing number).
  void refuse_text_in_first_row() const {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const std::string& t = fields_[i].text;
      if (static_cast<long>(i) + 1 == label_number() || t.empty() || is_number(t)) continue;
      throw InputError(
          file_, where_, fields_[i].column,
          "malformed number " + quoted_snippet(t) + " in field " + std::to_string(i + 1) +
              " (the line has numbers, so it is a data row, not a header" +
              (has_digit(t) || i > 0
                   ? ")"
                   : "; --label " + std::to_string(i + 1) + " reads the field as a label)"));
    }
  }

  // Column index named by --weights/--label: a header name or a 1-based number.
  int find_column(const std::string& spec, const char* option) const {
    if (spec.empty()) return -1;
    return not_a_component(locate(spec, option), spec, option);
  }

  int locate(const std::string& spec, const std::string& option) const {
    return locate_column({names_, fields_.size(), header_, file_, where_}, spec, option);
  }

  // --columns: the rotation columns in the format's order.
  void choose_given_columns() {
    if (options_.columns.empty()) return;
    const std::optional<std::vector<std::string>> specs = split_list(options_.columns);
    if (!specs)
      throw InputError(file_, where_, 0, "--columns '" + options_.columns + "': an empty column");
    for (const std::string& spec : *specs) {
      const int col = locate(spec, "--columns");
      if (!free_column(static_cast<std::size_t>(col)) ||
          std::find(given_cols_.begin(), given_cols_.end(), col) != given_cols_.end())
        throw InputError(file_, where_, fields_[static_cast<std::size_t>(col)].column,
                         "--columns " + spec + ": column " + std::to_string(col + 1) +
                             " is already the weight, label or time column, or named twice");
      given_cols_.push_back(col);
    }
  }

  // --group-by and --group: the key columns, after the rotation columns are known.
  void choose_key_columns() {
    const std::vector<KeySpec> specs = key_specs(options_.group_by, options_.group, file_);
    for (const KeySpec& spec : specs) {
      const std::string option = spec.wanted ? "--group" : "--group-by";
      const int col = locate(spec.column, option);
      Column& c = layout_.columns[static_cast<std::size_t>(col)];
      if (c.role == Column::Role::component || c.role == Column::Role::weight || c.key >= 0)
        throw InputError(
            file_, where_, fields_[static_cast<std::size_t>(col)].column,
            option + " " + spec.column + ": column " + std::to_string(col + 1) +
                (c.key >= 0 ? " is named twice" : " holds rotations or weights, not groups"));
      c.key = static_cast<int>(layout_.key_names.size());
      layout_.key_names.push_back(header_ ? fields_[static_cast<std::size_t>(col)].text
                                          : "column " + std::to_string(col + 1));
      layout_.key_wanted.push_back(spec.wanted);
    }
  }

  // A weight or label column named like a rotation component would silently
  // shift the rotation columns: refuse it.
  int not_a_component(int col, const std::string& spec, const char* option) const {
    if (!header_) return col;
    const std::string& name = names_[static_cast<std::size_t>(col)];
    for (RotationKind kind : {RotationKind::matrix, RotationKind::quat, RotationKind::rotvec,
                              RotationKind::axis_angle}) {
      for (const std::vector<std::string>& accepted : component_names(kind)) {
        for (const std::string& a : accepted) {
          if (name == a) {
            throw InputError(file_, where_, col + 1,
                             std::string(option) + " " + spec + ": column '" +
                                 fields_[static_cast<std::size_t>(col)].text +
                                 "' is a rotation component, not " + what_column(option));
          }
        }
      }
    }
    return col;
  }

  static const char* what_column(const std::string& option) {
    return option == "--label" ? "a label" : option == "--time-column" ? "a time" : "a weight";
  }

  int named_column(const std::vector<std::string>& wanted) const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (static_cast<int>(i) == weight_col_ || static_cast<int>(i) == label_col_) continue;
      for (const std::string& w : wanted) {
        if (names_[i] == w) return static_cast<int>(i);
      }
    }
    return -1;
  }

  void set_role(int col, Column::Role role, int component, const std::string& fallback) {
    Column& c = layout_.columns[static_cast<std::size_t>(col)];
    c.role = role;
    c.component = component;
    const std::string& named = fields_[static_cast<std::size_t>(col)].text;
    c.name = header_ && !named.empty() ? named : fallback;
  }

  bool free_column(std::size_t i) const {
    const int col = static_cast<int>(i);
    return col != weight_col_ && col != label_col_ && col != time_col_;
  }

  // Column of each component of `kind` found by header name, if all are there.
  std::optional<std::vector<int>> columns_named(RotationKind kind) const {
    std::vector<int> cols;
    for (const std::vector<std::string>& accepted : component_names(kind)) {
      int found = -1;
      for (std::size_t i = 0; i < names_.size() && found < 0; ++i) {
        if (!free_column(i)) continue;
        for (const std::string& a : accepted) {
          if (names_[i] == a) found = static_cast<int>(i);
        }
      }
      if (found < 0) return std::nullopt;
      cols.push_back(found);
    }
    return cols;
  }

  bool map_by_name(const std::optional<RotationFormat>& given) {
    std::optional<std::vector<int>> cols;
    RotationFormat format;
    if (given) {
      format = *given;
      cols = columns_named(format.kind);
    } else {
      for (RotationKind kind : {RotationKind::matrix, RotationKind::quat, RotationKind::axis_angle,
                                RotationKind::rotvec}) {
        cols = columns_named(kind);
        if (!cols) continue;
        // Named quaternion columns are taken by name; the order only names the format.
        format = kind == RotationKind::quat && (*cols)[0] > (*cols)[1]
                     ? *parse_rotation_format("quat-xyzw")
                     : canonical_format(kind);
        break;
      }
      if (!cols && columns_named(RotationKind::euler)) {
        throw FormatNeeded(file_, where_, 0,
                           "columns a1, a2, a3 hold Euler angles: give --format euler-<seq> "
                           "(e.g. euler-ZYX intrinsic, euler-zyx extrinsic) and --degrees if "
                           "they are in degrees");
      }
    }
    if (!cols) return false;
    layout_.format = format;
    const std::vector<std::vector<std::string>>& names = component_names(format.kind);
    for (std::size_t c = 0; c < cols->size(); ++c) {
      set_role((*cols)[c], Column::Role::component, static_cast<int>(c), names[c][0]);
    }
    return true;
  }

  void map_by_position(const std::optional<RotationFormat>& given) {
    std::vector<int> cols = given_cols_;
    for (std::size_t i = 0; i < fields_.size() && given_cols_.empty(); ++i) {
      const bool extra =
          header_ && (names_[i] == "weight" || names_[i] == "label" || names_[i] == "time");
      if (free_column(i) && !extra) cols.push_back(static_cast<int>(i));
    }
    const std::size_t m = cols.size();
    const std::string what = !given_cols_.empty() ? " columns given by --columns"
                             : header_            ? " columns not named in the header"
                                                  : " columns and no header";
    RotationFormat format;
    std::string euler;
    if (given) {
      format = *given;
      const auto need = static_cast<std::size_t>(component_count(format.kind));
      if (m != need) {
        throw InputError(
            file_, where_, 0,
            format.name + " needs " + std::to_string(need) + " rotation columns, the file has " +
                std::to_string(m) +
                (layout_.weighted || layout_.labelled ? " besides weight and label" : ""));
      }
    } else if (m == 9) {
      format = canonical_format(RotationKind::matrix);
    } else if (m == 3 && header_ && given_cols_.empty() &&
               !(euler = euler_header_refusal({names_[cols[0]], names_[cols[1]], names_[cols[2]]}))
                    .empty()) {
      throw FormatNeeded(file_, where_, 0, euler);  // yaw, pitch, roll: not a rotation vector
    } else if (m == 3) {
      format = canonical_format(RotationKind::rotvec);
      if (header_ && given_cols_.empty()) {
        warnings_.add(where_, 0,
                      "3" + what +
                          ": read as rotvec (rx, ry, rz, radians) by position; give --format if "
                          "they are something else (e.g. euler-ZYX --degrees)");
      }
    } else if (m == 4) {
      throw FormatNeeded(file_, where_, 0,
                         "4" + what +
                             ": quat-wxyz, quat-xyzw or axis-angle? Give --format (or a header "
                             "such as qw,qx,qy,qz)");
    } else {
      throw FormatNeeded(file_, where_, 0,
                         "cannot tell the format from " + std::to_string(m) + what +
                             " (9: matrix, 3: rotvec); give --format");
    }
    layout_.format = format;
    const std::vector<std::vector<std::string>>& names = component_names(format.kind);
    for (std::size_t k = 0; k < m; ++k) {
      const int c = format.positional[k];
      set_role(cols[k], Column::Role::component, c, names[static_cast<std::size_t>(c)][0]);
    }
  }

  void finish_options() {
    const RotationKind kind = layout_.format.kind;
    if (options_.degrees) {
      if (has_angles(kind)) {
        layout_.angle_scale = kPi / 180.0;
      } else {
        warnings_.add(0, 0, "--degrees has no effect on " + layout_.format.name);
      }
    }
    layout_.orthonormalize = options_.orthonormalize;
    layout_.drop_missing = options_.drop_missing;
    layout_.skip_invalid = options_.skip_invalid;
    if (options_.orthonormalize && kind != RotationKind::matrix) {
      warnings_.add(0, 0, "--orthonormalize has no effect on " + layout_.format.name);
    }
  }

  const std::string& file_;
  const ReadOptions& options_;
  Warnings& warnings_;
  Layout layout_;
  std::vector<LineField> fields_;
  std::vector<std::string> names_;  // lower case; empty without a header
  bool header_ = false;
  long where_ = 0;  // line for errors about the columns
  int weight_col_ = -1;
  int label_col_ = -1;
  int time_col_ = -1;
  std::vector<int> given_cols_;  // --columns
};

}  // namespace

Layout make_layout(std::string_view text, const std::string& file, const ReadOptions& options,
                   Warnings& warnings) {
  return LayoutBuilder(file, options, warnings).build(text);
}

}  // namespace rotavg::io::detail
