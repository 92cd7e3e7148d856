#include "io/text/row_keys.hpp"

#include <cctype>

namespace rotavg::io::detail {
namespace {

void keep_line(std::vector<long>& lines, long line) {
  if (lines.size() < DroppedRows::kLinesKept) lines.push_back(line);
}

}  // namespace

std::uint32_t PartKeys::group(const std::string& joined) {
  const auto [it, added] = index.emplace(joined, static_cast<std::uint32_t>(keys.size()));
  if (added) {
    keys.push_back(joined);
    missing.push_back(0);
    invalid.push_back(0);
  }
  return it->second;
}

void PartKeys::drop(bool is_invalid, long line, const std::string* joined) {
  if (is_invalid) {
    ++dropped.invalid;
    keep_line(dropped.invalid_lines, line);
  } else {
    ++dropped.missing;
    keep_line(dropped.missing_lines, line);
  }
  if (joined == nullptr) return;
  const std::uint32_t g = group(*joined);
  ++(is_invalid ? invalid : missing)[g];
}

void merge_part(PartKeys& part, long line_shift, bool keyed, RowGroups& groups,
                std::unordered_map<std::string, std::uint32_t>& index, DroppedRows& dropped) {
  dropped.missing += part.dropped.missing;
  dropped.invalid += part.dropped.invalid;
  for (long line : part.dropped.missing_lines) keep_line(dropped.missing_lines, line + line_shift);
  for (long line : part.dropped.invalid_lines) keep_line(dropped.invalid_lines, line + line_shift);
  if (!keyed) return;
  std::vector<std::uint32_t> global(part.keys.size());
  for (std::size_t g = 0; g < part.keys.size(); ++g) {
    const auto [it, added] =
        index.emplace(std::move(part.keys[g]), static_cast<std::uint32_t>(groups.missing.size()));
    if (added) {
      groups.missing.push_back(0);
      groups.invalid.push_back(0);
    }
    global[g] = it->second;
    groups.missing[it->second] += part.missing[g];
    groups.invalid[it->second] += part.invalid[g];
  }
  groups.of_sample.reserve(groups.of_sample.size() + part.of_row.size());
  for (std::uint32_t g : part.of_row) groups.of_sample.push_back(global[g]);
  std::unordered_map<std::string, std::uint32_t>().swap(part.index);  // free it now
}

void split_keys(const std::unordered_map<std::string, std::uint32_t>& index, RowGroups& groups) {
  groups.keys.assign(index.size(), {});
  for (const auto& [joined, g] : index) {
    std::vector<std::string>& cells = groups.keys[g];
    std::size_t start = 0;
    for (;;) {
      const std::size_t sep = joined.find(kKeySeparator, start);
      cells.push_back(joined.substr(start, sep == std::string::npos ? sep : sep - start));
      if (sep == std::string::npos) break;
      start = sep + 1;
    }
  }
}

}  // namespace rotavg::io::detail

namespace rotavg::io {

std::string key_text(const RowGroups& groups, std::size_t g) {
  std::string text;
  for (std::size_t k = 0; k < groups.columns.size(); ++k) {
    text += (k ? ", " : "") + groups.columns[k] + "=" + groups.keys[g][k];
  }
  return text;
}

std::string figure_key(const std::vector<std::string>& cells) {
  std::string key;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (k > 0) key += '_';
    for (char c : cells[k]) {
      const auto b = static_cast<unsigned char>(c);
      key += (b < 0x80 && std::isalnum(b)) || c == '.' || c == '-' ? c : '-';
    }
  }
  return key;
}

}  // namespace rotavg::io
