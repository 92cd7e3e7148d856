#include "io/text/column_choice.hpp"

#include "io/text/read_text.hpp"
#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
namespace {

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}

std::string trimmed(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && is_blank(s[b])) ++b;
  while (e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

}  // namespace

bool all_digits(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

int locate_column(const ColumnNames& names, const std::string& spec, const std::string& option) {
  const std::string low = lower_ascii(spec);
  for (std::size_t i = 0; i < names.lower.size(); ++i) {
    if (names.lower[i] == low) return static_cast<int>(i);
  }
  const std::string n = std::to_string(names.count);
  if (all_digits(spec)) {
    const long k = std::stol(spec);
    if (k >= 1 && k <= static_cast<long>(names.count)) return static_cast<int>(k - 1);
    throw InputError(names.file, names.line, 0,
                     option + " " + spec + ": the file has " + n + " columns");
  }
  if (!names.header) {
    throw InputError(
        names.file, names.line, 0,
        option + " '" + spec + "': the file has no header; give a column number (1 to " + n + ")");
  }
  throw InputError(names.file, names.line, 0,
                   option + " '" + spec + "': no such column (columns: " + join(names.lower) + ")");
}

std::optional<std::vector<std::string>> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(
        trimmed(text.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (items.back().empty()) return std::nullopt;
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

std::vector<KeySpec> key_specs(const std::string& group_by, const std::string& group,
                               const std::string& file) {
  std::vector<KeySpec> specs;
  if (!group_by.empty()) {
    const std::optional<std::vector<std::string>> cols = split_list(group_by);
    if (!cols) throw InputError(file, 0, 0, "--group-by '" + group_by + "': an empty column name");
    for (const std::string& c : *cols) specs.push_back({c, std::nullopt});
  }
  if (group.empty()) return specs;
  const std::optional<std::vector<std::string>> pairs = split_list(group);
  if (!pairs) throw InputError(file, 0, 0, "--group '" + group + "': an empty COL=VALUE pair");
  for (const std::string& pair : *pairs) {
    const std::size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(file, 0, 0, "--group '" + pair + "': give COL=VALUE");
    const std::string col = trimmed(pair.substr(0, eq));
    const std::string value = trimmed(pair.substr(eq + 1));
    bool found = false;
    for (KeySpec& s : specs) {
      if (lower_ascii(s.column) == lower_ascii(col)) {
        s.wanted = value;
        found = true;
      }
    }
    if (!found) specs.push_back({col, value});
  }
  return specs;
}

}  // namespace rotavg::io::detail
