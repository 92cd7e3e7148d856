#include "io/text/read_rows.hpp"

#include <cmath>
#include <cstring>

#include "io/text/read_convert.hpp"
#include "io/text/read_text.hpp"

namespace rotavg::io::detail {
namespace {

bool is_text_byte(char c) {
  const auto b = static_cast<unsigned char>(c);
  return (b >= 0x20 && b != 0x7F) || c == '\t';
}

class RowParser {
 public:
  RowParser(const char* begin, const char* end, long first_line, const Layout& layout,
            ChunkOutput& out)
      : begin_(begin),
        end_(end),
        line_(first_line),
        layout_(layout),
        d_(layout.dialect),
        out_(out),
        key_cells_(layout.key_names.size()) {}

  void run() {
    const char* p = begin_;
    while (p < end_) {
      line_start_ = p;
      const char* q = p;
      while (q < end_ && is_blank(*q)) ++q;
      if (q < end_ && *q == '#') q = line_end(q);
      if (q < end_ && *q != '\n') {
        if (out_.rows == out_.capacity) {
          out_.stopped = p;
          break;
        }
        q = parse_row(d_.whitespace() ? q : p);
        if (q == nullptr) return;
      } else if (static_cast<std::size_t>(q - p) > kMaxLineBytes) {  // blank or comment
        fail(line_start_ + kMaxLineBytes, too_long_message());
        return;
      }
      p = q < end_ ? q + 1 : end_;
      ++line_;
    }
    out_.next_line = line_;
  }

 private:
  const char* line_end(const char* p) const {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end_ - p));
    return nl ? static_cast<const char*>(nl) : end_;
  }

  long column(const char* at) const { return static_cast<long>(at - line_start_) + 1; }

  std::nullptr_t fail(const char* at, std::string message) {
    out_.error = Diag{line_, at ? column(at) : 0, std::move(message)};
    return nullptr;
  }

  std::string field_name(std::size_t i) const {
    return "field " + std::to_string(i + 1) + " (" + layout_.columns[i].name + ")";
  }

  std::string expected_fields() const {
    std::string names;
    for (const Column& c : layout_.columns) names += (names.empty() ? "" : ", ") + c.name;
    return "expected " + std::to_string(layout_.columns.size()) + " fields (" + names + ")";
  }

  bool at_terminator(const char* p) const { return p == end_ || *p == '\n' || *p == '#'; }

  std::nullptr_t unterminated(std::size_t i, const char* quote) {
    return fail(quote, "unterminated quote in " + field_name(i) +
                           (quote_meets_newline(quote, end_) ? kQuoteLineBreak : ""));
  }

  // The whole field at `start`, for a message about it.
  std::nullptr_t malformed(std::size_t i, const char* start) {
    FieldText f;
    const char* after = scan_field(start, end_, d_, f);
    if (after == nullptr) return unterminated(i, start);
    if (f.content.empty() && !f.quoted) return fail(start, "missing number in " + field_name(i));
    if (!d_.whitespace() && !f.quoted) {
      // A comma or tab table with blanks inside a field: show all of it.
      const char* stop = start;
      while (stop < end_ && *stop != '\n' && *stop != '#' && *stop != d_.delim) ++stop;
      while (stop > start && is_blank(stop[-1])) --stop;
      f.content = std::string_view(start, static_cast<std::size_t>(stop - start));
    }
    return fail(start, "malformed number " + quoted_snippet(f.content) + " in " + field_name(i));
  }

  // A number that is not plain (quoted) or not a number at all.
  const char* slow_number(std::size_t i, const char* start, double& v) {
    FieldText f;
    const char* after = scan_field(start, end_, d_, f);
    if (after != nullptr && f.quoted && (after == end_ || d_.ends_field(*after))) {
      const char* last = f.content.data() + f.content.size();
      if (!f.content.empty() && parse_double(f.content.data(), last, v) == last) return after;
    }
    if (after != nullptr && f.quoted && after < end_ && !d_.ends_field(*after)) {
      return fail(after, "unexpected text after a quoted field");
    }
    return malformed(i, start);
  }

  // With --drop-missing: the end of the field at `start` when it is empty,
  // NA, NaN or nan (quoted or not); nullptr otherwise.
  const char* missing_cell(const char* start) const {
    if (!layout_.drop_missing) return nullptr;
    FieldText f;
    const char* after = scan_field(start, end_, d_, f);
    if (after == nullptr || !(after == end_ || d_.ends_field(*after))) return nullptr;
    const std::string_view c = f.content;
    return c.empty() || c == "NA" || c == "NaN" || c == "nan" ? after : nullptr;
  }

  // The row's key cells joined (false after fail()).
  bool join_key() {
    joined_.clear();
    for (std::size_t k = 0; k < key_cells_.size(); ++k) {
      const std::string_view c = key_cells_[k].content;
      for (char ch : c) {
        if (!is_text_byte(ch)) return fail(c.data(), "control character in the group key"), false;
      }
      if (!valid_utf8(c)) return fail(c.data(), "group key is not UTF-8 text"), false;
      if (k > 0) joined_ += kKeySeparator;
      joined_ += key_cells_[k].quoted ? field_string(key_cells_[k]) : std::string(c);
    }
    return true;
  }

  // Whether the row's key is the one --group wants (every row without --group).
  bool wanted_key() const {
    for (std::size_t k = 0; k < key_cells_.size(); ++k) {
      const std::optional<std::string>& w = layout_.key_wanted[k];
      if (w && field_string(key_cells_[k]) != *w) return false;
    }
    return true;
  }

  // The time in a field already scanned (it may be the label too); false after fail().
  bool parse_time(std::size_t i, const char* start, std::string_view text, double& v) {
    const char* last = text.data() + text.size();
    const char* problem = text.empty()                                 ? "missing time"
                          : parse_double(text.data(), last, v) != last ? "malformed time"
                          : !std::isfinite(v)                          ? "not a finite time"
                                                                       : nullptr;
    if (problem == nullptr) return true;
    fail(start, std::string(problem) + (text.empty() ? "" : " " + quoted_snippet(text)) + " in " +
                    field_name(i));
    return false;
  }

  std::size_t field_of_component(int component) const {
    for (std::size_t i = 0; i < layout_.columns.size(); ++i) {
      const Column& c = layout_.columns[i];
      if (c.role == Column::Role::component && c.component == component) return i;
    }
    return 0;
  }

  // Fields after the expected ones, for the message.
  std::size_t extra_fields(const char* p) const {
    std::size_t n = 0;
    if (d_.whitespace()) {
      while (!at_terminator(p)) {
        ++n;
        while (!at_terminator(p) && !is_blank(*p)) ++p;
        while (!at_terminator(p) && is_blank(*p)) ++p;
      }
    } else {
      for (; !at_terminator(p); ++p) n += *p == d_.delim;
    }
    return n;
  }

  // Parses the row starting at p; returns its newline (or the end), nullptr on error.
  const char* parse_row(const char* p) {
    double comp[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    const char* comp_at[9] = {};
    double weight = 1.0;
    double time = 0.0;
    FieldText label;
    const char* rotation_at = nullptr;
    bool missing = false;
    const std::size_t n = layout_.columns.size();
    const char* start = p;
    for (std::size_t i = 0; i < n; ++i) {
      const Column& col = layout_.columns[i];
      if (!d_.whitespace()) {
        while (p < end_ && d_.trims(*p)) ++p;
      }
      start = p;
      const bool number = col.role == Column::Role::component || col.role == Column::Role::weight;
      double v = 0.0;
      const char* e = number && p < end_ && *p != '"' ? parse_double(p, end_, v) : nullptr;
      const bool plain =
          e != nullptr && (e == end_ || d_.ends_field(*e) || is_blank(*e)) && std::isfinite(v);
      const char* gap = number && !plain ? missing_cell(start) : nullptr;
      if (gap != nullptr) {
        missing = true;
        p = gap;
      } else if (number) {
        if (e == nullptr || !(e == end_ || d_.ends_field(*e) || is_blank(*e))) {
          e = slow_number(i, start, v);
          if (e == nullptr) return nullptr;
        }
        p = e;
        if (!std::isfinite(v)) {
          return fail(start, "not a finite number " +
                                 quoted_snippet(
                                     std::string_view(start, static_cast<std::size_t>(e - start))) +
                                 " in " + field_name(i));
        }
        if (col.role == Column::Role::component) {
          comp[col.component] = v;
          comp_at[col.component] = start;
          if (rotation_at == nullptr) rotation_at = start;
        } else if (v < 0.0) {
          return fail(start, "negative weight " + number_text(v) + " in " + field_name(i));
        } else {
          weight = v;
        }
      } else {
        FieldText f;
        const char* e = scan_field(p, end_, d_, f);
        if (e == nullptr) return unterminated(i, start);
        if (e < end_ && !d_.ends_field(*e)) return fail(e, "unexpected text after a quoted field");
        if (col.role == Column::Role::label) label = f;
        if (col.key >= 0) key_cells_[static_cast<std::size_t>(col.key)] = f;
        if (col.time && !parse_time(i, start, f.content, time)) return nullptr;
        p = e;
      }
      if (d_.whitespace()) {
        while (p < end_ && is_blank(*p)) ++p;
        if (i + 1 < n && at_terminator(p)) {
          return fail(p, expected_fields() + ", found " + std::to_string(i + 1));
        }
      } else {
        while (p < end_ && d_.trims(*p)) ++p;
        if (i + 1 < n) {
          if (p < end_ && *p == d_.delim) {
            ++p;
          } else if (at_terminator(p)) {
            return fail(p, expected_fields() + ", found " + std::to_string(i + 1));
          } else {
            return malformed(i, start);
          }
        }
      }
    }
    if (!at_terminator(p)) {
      if (!d_.whitespace() && *p != d_.delim) return malformed(n - 1, start);
      const char* extra = d_.whitespace() ? p : p + 1;
      return fail(extra, expected_fields() + ", found " + std::to_string(n + extra_fields(p)));
    }
    if (p < end_ && *p == '#') p = line_end(p);
    if (static_cast<std::size_t>(p - line_start_) > kMaxLineBytes) {
      return fail(line_start_ + kMaxLineBytes, too_long_message());
    }

    const bool keyed = layout_.keyed();
    if (keyed && !(join_key() && wanted_key())) return out_.error ? nullptr : p;
    if (missing) {
      out_.keys.drop(false, line_, keyed ? &joined_ : nullptr);
      return p;
    }
    Quat q;
    std::string message;
    int component = -1;
    const Verdict verdict =
        convert_row(layout_, comp, q, message, out_.warnings.wants_text(), component);
    if (verdict == Verdict::error && layout_.skip_invalid) {
      out_.keys.drop(true, line_, keyed ? &joined_ : nullptr);
      return p;
    }
    if (verdict == Verdict::error) {
      const char* at = component >= 0 ? comp_at[component] : rotation_at;
      if (component >= 0) message = field_name(field_of_component(component)) + ": " + message;
      return fail(at, message);
    }
    if (verdict == Verdict::warning) {
      if (out_.warnings.wants_text()) {
        out_.warnings.add(line_, column(rotation_at), std::move(message));
      } else {
        out_.warnings.count();
      }
    }
    if (layout_.labelled) {
      for (char c : label.content) {
        if (!is_text_byte(c)) return fail(label.content.data(), "control character in the label");
      }
      if (!valid_utf8(label.content)) return fail(label.content.data(), "label is not UTF-8 text");
      out_.labels.push_back(field_string(label));
    }
    if (keyed) out_.keys.of_row.push_back(out_.keys.group(joined_));
    out_.rotations[out_.rows] = q;
    if (layout_.weighted) out_.weights[out_.rows] = weight;
    if (layout_.timed) out_.times[out_.rows] = time;
    ++out_.rows;
    return p;
  }

  const char* const begin_;
  const char* const end_;
  long line_;
  const Layout& layout_;
  const Dialect d_;
  ChunkOutput& out_;
  const char* line_start_ = nullptr;
  std::vector<FieldText> key_cells_;  // this row's key cells, in key order
  std::string joined_;                // and joined
};

}  // namespace

void parse_rows(const char* begin, const char* end, long first_line, const Layout& layout,
                ChunkOutput& out) {
  // NUL bytes and invalid UTF-8 anywhere, comments included: the rows before
  // the line that has them, then the error (an earlier problem comes first).
  const char* bad = find_binary_byte(begin, end);
  if (bad == nullptr) {
    RowParser(begin, end, first_line, layout, out).run();
    return;
  }
  const char* line_start = bad;
  while (line_start > begin && line_start[-1] != '\n') --line_start;
  RowParser(begin, line_start, first_line, layout, out).run();
  if (out.error || out.stopped) return;
  Diag d = position_of(line_start, bad, out.next_line);
  d.message = binary_message(bad);
  out.error = std::move(d);
}

}  // namespace rotavg::io::detail
