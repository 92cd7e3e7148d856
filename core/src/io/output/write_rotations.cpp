// CSV writer for rotation data sets; the inverse of read_rotations.
#include "rotavg/core/io/write_rotations.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/rotation_format.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io {
namespace {

// The format the writer takes: a canonical name only ("matrix", "euler-ZYX";
// not "Matrix"), as writable_formats() lists them.
std::optional<RotationFormat> writable(const std::string& format) {
  std::optional<RotationFormat> f = parse_rotation_format(format);
  if (!f || f->name != format) return std::nullopt;
  return f;
}

// Labels are quoted ("" for a quote) when they hold a delimiter, a comment
// sign, blanks or nothing; newlines, which the reader forbids, become blanks.
std::string label_field(const std::string& label) {
  std::string s = label;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  const bool plain = !s.empty() && s.find_first_of(",\"# \t") == std::string::npos;
  if (plain) return s;
  return csv_quoted(s);
}

void write_comment(std::ostream& out, const std::string& comment) {
  out << "# rotavg " << ROTAVG_VERSION;
  std::size_t start = 0;
  bool first = true;
  while (start < comment.size()) {
    std::size_t end = comment.find('\n', start);
    if (end == std::string::npos) end = comment.size();
    std::string line = comment.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out << (first ? (line.empty() ? "" : " ") : "\n#" + std::string(line.empty() ? "" : " "))
        << line;
    first = false;
    start = end + 1;
  }
  out << '\n';
}

void check_arguments(const RotationSet& set, const std::string& format) {
  if (!is_writable_format(format))
    throw std::invalid_argument("unknown output format '" + format + "' (" +
                                rotation_format_list() + ")");
  if (set.weighted() && set.weights.size() != set.size())
    throw std::invalid_argument("the set has a different number of weights and rotations");
  if (!set.labels.empty() && set.labels.size() != set.size())
    throw std::invalid_argument("the set has a different number of labels and rotations");
  if (!set.times.empty() && set.times.size() != set.size())
    throw std::invalid_argument("the set has a different number of times and rotations");
}

}  // namespace

std::vector<std::string> writable_formats() {
  std::vector<std::string> out = rotation_format_names();
  out.erase(out.begin());  // "auto" reads only
  return out;
}

bool is_writable_format(const std::string& format) { return writable(format).has_value(); }

void write_rotations_csv(std::ostream& out, const RotationSet& set, const std::string& format,
                         const std::string& comment) {
  check_arguments(set, format);
  const RotationFormat f = *writable(format);

  write_comment(out, comment);
  std::string header;
  for (const std::string& name : column_names(f)) header += (header.empty() ? "" : ",") + name;
  out << header << (set.weighted() ? ",weight" : "") << (set.times.empty() ? "" : ",time")
      << (set.labels.empty() ? "" : ",label") << '\n';
  char buf[40];
  std::string row;
  for (std::size_t i = 0; i < set.size(); ++i) {
    double v[9];
    const int n = rotation_components(f, set.rotations[i], v);
    row.clear();
    for (int k = 0; k < n; ++k) {
      std::snprintf(buf, sizeof buf, k == 0 ? "%.17g" : ",%.17g", v[k]);
      row += buf;
    }
    if (set.weighted()) {
      std::snprintf(buf, sizeof buf, ",%.17g", set.weights[i]);
      row += buf;
    }
    if (!set.times.empty()) {  // seconds, the shortest text that reads back as the same double
      buf[0] = ',';
      const std::to_chars_result t = std::to_chars(buf + 1, buf + sizeof buf, set.times[i]);
      row.append(buf, t.ptr);
    }
    if (!set.labels.empty()) row += "," + label_field(set.labels[i]);
    row += '\n';
    out << row;
  }
  out.flush();
  if (!out) throw std::runtime_error("writing the rotations failed");
}

void write_rotations_file(const std::string& path, const RotationSet& set,
                          const std::string& format, const std::string& comment) {
  // Check the arguments before touching the file system.
  check_arguments(set, format);
  OutputFile out(path);  // refuses what cannot be written; removes its temporary on error
  try {
    std::ofstream file(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!file) throw OutputError(path + ": cannot write");
    write_rotations_csv(file, set, format, comment);
    file.close();
    if (!file) throw OutputError(path + ": write failed");
  } catch (const OutputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // Stream failures deep in the writer name no path: add it.
    throw OutputError(path + ": " + e.what());
  }
  out.commit();
}

}  // namespace rotavg::io
