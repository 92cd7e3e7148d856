#include "io/markers/marker_columns.hpp"

namespace rotavg::io::detail {
namespace {

// NAME and the axis 0, 1, 2 of "NAME_x", "NAME:X" or "NAME.x"; nothing otherwise.
std::optional<std::pair<std::string, int>> split_axis(std::string_view field) {
  if (field.size() < 3) return std::nullopt;
  const char sep = field[field.size() - 2];
  const char axis = static_cast<char>(field.back() | 0x20);
  if ((sep != '_' && sep != ':' && sep != '.') || axis < 'x' || axis > 'z') return std::nullopt;
  return std::make_pair(std::string(field.substr(0, field.size() - 2)), axis - 'x');
}

bool is_time(const std::string& low) {
  return low == "time" || low == "t" || low == "time_s" || low == "time (s)" || low == "time(s)";
}

bool is_frame(const std::string& low) {
  return low == "frame" || low == "frame#" || low == "frames" || low == "frame_number";
}

}  // namespace

char marker_csv_separator(std::string_view header) {
  for (char c : {',', '\t', ';'}) {
    if (header.find(c) != std::string_view::npos) return c;
  }
  return ',';
}

std::optional<MarkerColumns> marker_columns(const std::vector<Field>& header) {
  MarkerColumns cols;
  for (std::size_t i = 0; i < header.size();) {
    const std::string low = lower_ascii(header[i].text);
    if (is_time(low) && cols.time < 0) {
      cols.time = static_cast<int>(i++);
      continue;
    }
    if (is_frame(low)) {
      ++i;
      continue;
    }
    if (i + 3 > header.size()) return std::nullopt;
    std::string name;
    for (int axis = 0; axis < 3; ++axis) {
      const auto a = split_axis(header[i + static_cast<std::size_t>(axis)].text);
      if (!a || a->second != axis || (axis > 0 && a->first != name) || a->first.empty())
        return std::nullopt;
      name = a->first;
    }
    cols.names.push_back(name);
    cols.first.push_back(i);
    i += 3;
  }
  if (cols.names.empty()) return std::nullopt;
  return cols;
}

}  // namespace rotavg::io::detail
