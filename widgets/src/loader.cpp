#include "rotavg/widgets/loader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>

namespace rotavg::widgets {

namespace {

void report(const ProgressFn& progress, double fraction) {
  if (progress && !progress(fraction)) throw Cancelled();
}

std::string read_all(const std::string& path, const ProgressFn& progress) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw std::runtime_error(path + ": " + std::strerror(errno));
  std::fseek(f.get(), 0, SEEK_END);
  const long size = std::ftell(f.get());
  std::fseek(f.get(), 0, SEEK_SET);
  std::string text;
  if (size > 0) text.reserve(static_cast<std::size_t>(size));
  constexpr std::size_t block = std::size_t(8) << 20;
  std::string buf(block, '\0');
  while (true) {
    const std::size_t n = std::fread(buf.data(), 1, block, f.get());
    text.append(buf.data(), n);
    if (n < block) break;
    if (size > 0) report(progress, 0.2 * double(text.size()) / double(size));
  }
  if (std::ferror(f.get())) throw std::runtime_error(path + ": read error");
  return text;
}

bool is_data_line(std::string_view line) {
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') continue;
    return c != '#';
  }
  return false;
}

// A header is a first data line whose first field is not a number.
bool is_header(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  std::size_t j = i;
  while (j < line.size() && line[j] != ',' && line[j] != '\t' && line[j] != ' ' && line[j] != ';' &&
         line[j] != '\r') {
    ++j;
  }
  const std::string field(line.substr(i, j - i));
  if (field.empty()) return true;
  char* end = nullptr;
  std::strtod(field.c_str(), &end);
  return end != field.c_str() + field.size();
}

struct Chunk {
  std::size_t begin, end;  // byte range, line aligned
  long first_line;         // 1-based line number of `begin`
};

void append(io::ReadResult& all, io::ReadResult&& part) {
  auto& s = all.set;
  auto& p = part.set;
  s.rotations.insert(s.rotations.end(), p.rotations.begin(), p.rotations.end());
  s.weights.insert(s.weights.end(), p.weights.begin(), p.weights.end());
  s.labels.insert(s.labels.end(), std::make_move_iterator(p.labels.begin()),
                  std::make_move_iterator(p.labels.end()));
  constexpr std::size_t max_warnings = 20;
  for (auto& w : part.warnings) {
    if (all.warnings.size() < max_warnings) all.warnings.push_back(std::move(w));
  }
}

}  // namespace

io::ReadResult load_rotations(const std::string& path, const io::ReadOptions& options,
                              const ProgressFn& progress, std::size_t chunk_bytes) {
  report(progress, 0.0);
  const std::string text = read_all(path, progress);
  if (text.size() <= chunk_bytes) {
    io::ReadResult r = io::parse_rotations(text, path, options);
    report(progress, 1.0);
    return r;
  }

  // Line-aligned chunks.
  std::vector<Chunk> chunks;
  long line = 1;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = std::min(text.size(), begin + chunk_bytes);
    const std::size_t nl = text.find('\n', end == 0 ? 0 : end - 1);
    end = nl == std::string::npos ? text.size() : nl + 1;
    chunks.push_back({begin, end, line});
    for (std::size_t i = begin; i < end; ++i) line += text[i] == '\n';
    begin = end;
  }

  // The first chunk settles the format and tells whether there is a header,
  // which later chunks get prepended so column names keep working.
  const std::string_view all(text);
  io::ReadResult result = io::parse_rotations(all.substr(0, chunks[0].end), path, options);
  std::string header;
  for (std::size_t pos = 0; pos < chunks[0].end;) {
    const std::size_t nl = all.find('\n', pos);
    const std::string_view l = all.substr(pos, nl - pos);
    if (is_data_line(l)) {
      if (is_header(l)) header = std::string(l) + "\n";
      break;
    }
    pos = nl + 1;
  }
  io::ReadOptions rest = options;
  rest.format = result.format;
  report(progress, 0.2 + 0.8 / double(chunks.size()));

  for (std::size_t k = 1; k < chunks.size(); ++k) {
    const std::string_view body = all.substr(chunks[k].begin, chunks[k].end - chunks[k].begin);
    bool has_data = false;
    for (std::size_t pos = 0; pos < body.size() && !has_data;) {
      std::size_t nl = body.find('\n', pos);
      if (nl == std::string_view::npos) nl = body.size();
      has_data = is_data_line(body.substr(pos, nl - pos));
      pos = nl + 1;
    }
    if (!has_data) continue;
    const long shift = chunks[k].first_line - 1 - (header.empty() ? 0 : 1);
    try {
      append(result, io::parse_rotations(header + std::string(body), path, rest));
    } catch (const io::InputError& e) {
      throw io::InputError(e.file, e.line > 0 ? e.line + shift : 0, e.column, e.message);
    }
    report(progress, 0.2 + 0.8 * double(k + 1) / double(chunks.size()));
  }
  report(progress, 1.0);
  return result;
}

std::vector<MethodResult> compute_methods(const std::vector<std::string>& ids,
                                          const RotationSet& set, const ProgressFn& progress) {
  std::vector<MethodResult> out;
  out.reserve(ids.size());
  report(progress, 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out.push_back(average(ids[i], set));
    report(progress, double(i + 1) / double(ids.size()));
  }
  return out;
}

std::vector<std::string> read_head(const std::string& path, int max_lines) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string l;
  while (int(lines.size()) < max_lines && std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.size() > 400) l = l.substr(0, 400) + "…";
    lines.push_back(l);
  }
  return lines;
}

}  // namespace rotavg::widgets
