#include "io/text/read_table.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <exception>
#include <iterator>
#include <optional>
#include <system_error>
#include <thread>
#include <unordered_map>

#include "io/huge_pages.hpp"
#include "io/text/first_line.hpp"
#include "io/text/read_diagnostics.hpp"
#include "io/text/read_layout.hpp"
#include "io/text/read_rows.hpp"
#include "io/text/read_text.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kParallelBytes = 1 << 20;   // below this a second thread does not pay
constexpr std::size_t kPrefixBytes = 256 * 1024;  // read first for the header and the checks
constexpr std::size_t kSampleBytes = 64 * 1024;   // to estimate the rows of a range

// Rows parsed into one output area: the result's arrays for the first piece
// of a range, arrays of its own for the rest of a range that outgrew its estimate.
struct Piece {
  std::vector<Quat> own_rotations;
  std::vector<double> own_weights;
  std::vector<double> own_times;
  ChunkOutput out;
};

struct Range {
  std::size_t begin = 0, end = 0;  // byte offsets, begin at a line start
  long first_line = 1;             // 1 and fixed up later for the second half
  double lines_per_byte = 0.0;
  std::deque<Piece> pieces;  // a deque keeps references stable
  std::exception_ptr exception;
};

// At most this many rows fit in `bytes`: every number takes a byte, every
// field a separator or the newline.
std::size_t row_bound(std::size_t bytes, const Layout& layout) {
  std::size_t min_row = layout.columns.size();
  for (const Column& col : layout.columns) {
    min_row += col.role == Column::Role::component || col.role == Column::Role::weight;
  }
  return (bytes + 1) / min_row + 1;
}

std::size_t estimate_rows(std::size_t bytes, double lines_per_byte, const Layout& layout) {
  const double rows = static_cast<double>(bytes) * lines_per_byte * 1.03 + 256.0;
  return std::min(row_bound(bytes, layout), static_cast<std::size_t>(rows));
}

double lines_per_byte(std::string_view sample) {
  return (static_cast<double>(count_newlines(sample.data(), sample.data() + sample.size())) + 1.0) /
         static_cast<double>(std::max<std::size_t>(sample.size(), 1));
}

void attach(Piece& piece, Quat* rotations, double* weights, double* times, std::size_t capacity,
            const Layout& layout) {
  piece.out.rotations = rotations;
  piece.out.weights = weights;
  piece.out.times = times;
  piece.out.capacity = capacity;
  if (layout.labelled) piece.out.labels.reserve(std::min<std::size_t>(capacity, 1 << 16));
}

void parse_range(const Input& input, Range& r, const Layout& layout, Monitor* monitor) {
  try {
    std::size_t begin = r.begin;
    long line = r.first_line;
    Piece* piece = &r.pieces.front();
    for (;;) {
      const std::size_t stop = input.parse(begin, r.end, line, layout, piece->out, monitor);
      if (piece->out.error || stop >= r.end) break;
      // Out of room: the rest goes to a piece of its own, sized from what was seen.
      const double seen = (static_cast<double>(piece->out.rows) + 1.0) /
                          static_cast<double>(std::max<std::size_t>(stop - begin, 1));
      begin = stop;
      line = piece->out.next_line;
      Piece& next = r.pieces.emplace_back();
      const std::size_t capacity = std::max<std::size_t>(
          estimate_rows(r.end - begin, 2.0 * std::max(seen, r.lines_per_byte), layout), 1);
      next.own_rotations.resize(capacity);
      prefer_huge_pages(next.own_rotations.data(), capacity * sizeof(Quat));
      if (layout.weighted) next.own_weights.resize(capacity);
      if (layout.timed) next.own_times.resize(capacity);
      attach(next, next.own_rotations.data(), layout.weighted ? next.own_weights.data() : nullptr,
             layout.timed ? next.own_times.data() : nullptr, capacity, layout);
      piece = &next;
    }
  } catch (...) {
    r.exception = std::current_exception();
  }
}

// Offset just after the first newline at or after `offset`, or the end.
std::size_t next_line_start(const Input& input, std::size_t offset) {
  std::string scratch;
  while (offset < input.size()) {
    const std::string_view block = input.peek(offset, kSampleBytes, scratch);
    if (block.empty()) break;  // the file shrank
    const void* nl = std::memchr(block.data(), '\n', block.size());
    if (nl != nullptr) {
      return offset + static_cast<std::size_t>(static_cast<const char*>(nl) - block.data()) + 1;
    }
    offset += block.size();
  }
  return input.size();
}

// All weights zero: nothing to average, said where the weight column is.
void refuse_zero_weights(const RotationSet& set, const Layout& layout, const std::string& name) {
  for (double w : set.weights) {
    if (w != 0.0) return;
  }
  std::string column = "weight";
  for (const Column& c : layout.columns) {
    if (c.role == Column::Role::weight) column = c.name;
  }
  throw InputError(name, layout.weight_line, layout.weight_field_column,
                   "every weight in column '" + column + "' is zero: nothing to average");
}

// The first lines, grown until they hold the first content line (the header
// or the first row).
std::string_view read_prefix(const Input& input, std::string& scratch) {
  std::size_t want = kPrefixBytes;
  std::string_view prefix = input.peek(0, want, scratch);
  while (prefix.size() == want && prefix.size() < input.size() && !has_first_content_line(prefix)) {
    want *= 4;
    prefix = input.peek(0, want, scratch);
  }
  return prefix;
}

void refuse_binary(std::string_view text, std::size_t checked, const std::string& name) {
  if (const std::optional<Diag> bin = find_binary(text, checked)) {
    throw InputError(name, bin->line, bin->column, bin->message);
  }
}

// What the columns mean. The first 64 KiB, and all lines up to the first
// content line (which make_layout reads), are checked first: binary junk is
// called that, not a malformed header.
Layout read_header(std::string_view text, const std::string& name, const ReadOptions& options,
                   Warnings& warnings) {
  const std::size_t first_end = first_content_line_end(text);
  refuse_binary(
      text, std::max(kBinaryCheckBytes, first_end == std::string_view::npos ? 0 : first_end), name);
  Layout layout = make_layout(text, name, options, warnings);
  if (layout.data_offset > kBinaryCheckBytes) {  // long comments before the data
    const std::string_view head = text.substr(0, layout.data_offset);
    refuse_binary(head, head.size(), name);
  }
  return layout;
}

// One range from `begin` to the end, or two split at a line start near the middle.
std::deque<Range> split_ranges(const Input& input, std::size_t begin, const Layout& layout) {
  std::deque<Range> ranges(1);
  ranges[0].begin = begin;
  ranges[0].end = input.size();
  ranges[0].first_line = layout.data_line;
  if (ranges[0].end - ranges[0].begin >= kParallelBytes &&
      std::thread::hardware_concurrency() >= 2) {
    const std::size_t split =
        next_line_start(input, ranges[0].begin + (ranges[0].end - ranges[0].begin) / 2);
    if (split < input.size()) {
      ranges.emplace_back();
      ranges[1].begin = ranges[0].end = split;
      ranges[1].end = input.size();
    }
  }
  return ranges;
}

// Sizes the set's arrays for the estimated rows of every range and gives each
// range its share as its first piece; returns where each share starts, then the total.
std::vector<std::size_t> allocate(const Input& input, std::deque<Range>& ranges,
                                  const Layout& layout, RotationSet& set) {
  std::size_t total = 0;
  std::vector<std::size_t> base;
  for (Range& r : ranges) {
    std::string sample_scratch;
    r.lines_per_byte = lines_per_byte(input.peek(r.begin, kSampleBytes, sample_scratch));
    base.push_back(total);
    total += estimate_rows(r.end - r.begin, r.lines_per_byte, layout);
  }
  base.push_back(total);

  set.rotations.resize(total);  // Eigen's default constructor leaves the memory untouched
  prefer_huge_pages(set.rotations.data(), total * sizeof(Quat));
  if (layout.weighted) {
    set.weights.resize(total);
    prefer_huge_pages(set.weights.data(), total * sizeof(double));
  }
  if (layout.timed) set.times.resize(total);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    attach(ranges[i].pieces.emplace_back(), set.rotations.data() + base[i],
           layout.weighted ? set.weights.data() + base[i] : nullptr,
           layout.timed ? set.times.data() + base[i] : nullptr, base[i + 1] - base[i], layout);
  }
  return base;
}

// The second range on a thread of its own when there is one to be had.
void parse_ranges(const Input& input, std::deque<Range>& ranges, const Layout& layout,
                  Monitor* monitor) {
  std::thread other;
  std::atomic<bool> second_done{false};
  if (ranges.size() == 2) {
    try {
      other = std::thread([&] {
        parse_range(input, ranges[1], layout, monitor);
        second_done.store(true);
      });
    } catch (const std::system_error&) {
      // No thread to be had: the second half after the first, on this one.
    }
  }
  parse_range(input, ranges[0], layout, monitor);
  if (other.joinable()) {
    // Progress goes on being reported while the second half finishes.
    while (monitor != nullptr && monitor->wants_progress() && !second_done.load()) {
      monitor->report();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    other.join();
  } else if (ranges.size() == 2) {
    parse_range(input, ranges[1], layout, monitor);
  }
}

// Throws the first problem in file order (the second half numbered its lines
// from 1); adds the pieces' warnings to `warnings`, renumbered likewise.
void take_problems(std::deque<Range>& ranges, const std::string& name, Warnings& warnings) {
  long shift = 0;
  for (Range& r : ranges) {
    if (r.exception) std::rethrow_exception(r.exception);
    for (Piece& p : r.pieces) {
      if (p.out.error) {
        const Diag& e = *p.out.error;
        throw InputError(name, e.line > 0 ? e.line + shift : 0, e.column, e.message);
      }
      p.out.warnings.shift_lines(shift);
      warnings.append(p.out.warnings);
    }
    shift = r.pieces.back().out.next_line - 1;
  }
}

std::size_t row_count(const std::deque<Range>& ranges) {
  std::size_t rows = 0;
  for (const Range& r : ranges) {
    for (const Piece& p : r.pieces) rows += p.out.rows;
  }
  return rows;
}

// Every range in its first piece: close the gap the first half left unused.
void close_gaps(const std::deque<Range>& ranges, const std::vector<std::size_t>& base,
                const Layout& layout, std::size_t rows, RotationSet& set) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const std::size_t n = ranges[i].pieces[0].out.rows;
    if (base[i] != at) {
      std::memmove(static_cast<void*>(set.rotations.data() + at), set.rotations.data() + base[i],
                   n * sizeof(Quat));
      if (layout.weighted)
        std::memmove(set.weights.data() + at, set.weights.data() + base[i], n * sizeof(double));
      if (layout.timed)
        std::memmove(set.times.data() + at, set.times.data() + base[i], n * sizeof(double));
    }
    at += n;
  }
  set.rotations.resize(rows);
  if (layout.weighted) set.weights.resize(rows);
  if (layout.timed) set.times.resize(rows);
}

// Some range outgrew its estimate: gather the pieces in order.
void gather_pieces(const std::deque<Range>& ranges, const Layout& layout, std::size_t rows,
                   RotationSet& set) {
  std::vector<Quat> all(rows);
  std::vector<double> all_weights(layout.weighted ? rows : 0);
  std::vector<double> all_times(layout.timed ? rows : 0);
  std::size_t at = 0;
  for (const Range& r : ranges) {
    for (const Piece& p : r.pieces) {
      std::copy(p.out.rotations, p.out.rotations + p.out.rows,
                all.begin() + static_cast<std::ptrdiff_t>(at));
      if (layout.weighted) {
        std::copy(p.out.weights, p.out.weights + p.out.rows,
                  all_weights.begin() + static_cast<std::ptrdiff_t>(at));
      }
      if (layout.timed) {
        std::copy(p.out.times, p.out.times + p.out.rows,
                  all_times.begin() + static_cast<std::ptrdiff_t>(at));
      }
      at += p.out.rows;
    }
  }
  set.rotations.swap(all);
  set.weights.swap(all_weights);
  set.times.swap(all_times);
}

void take_labels(std::deque<Range>& ranges, std::size_t rows, RotationSet& set) {
  set.labels.reserve(rows);
  for (Range& r : ranges) {
    for (Piece& p : r.pieces) {
      std::move(p.out.labels.begin(), p.out.labels.end(), std::back_inserter(set.labels));
    }
  }
}

// Each row's group and the rows dropped, merged in file order (the second
// half numbered its lines from 1, as in take_problems).
void take_keys(std::deque<Range>& ranges, const Layout& layout, ReadResult& result) {
  if (layout.keyed()) {
    result.groups.emplace();
    result.groups->columns = layout.key_names;
  }
  RowGroups scratch;
  RowGroups& groups = layout.keyed() ? *result.groups : scratch;
  std::unordered_map<std::string, std::uint32_t> index;
  long shift = 0;
  for (Range& r : ranges) {
    for (Piece& p : r.pieces)
      merge_part(p.out.keys, shift, layout.keyed(), groups, index, result.dropped);
    shift = r.pieces.back().out.next_line - 1;
  }
  if (layout.keyed()) split_keys(index, groups);
}

// No row kept: why.
[[noreturn]] void refuse_no_rows(const Layout& layout, const DroppedRows& dropped,
                                 const std::string& name) {
  if (dropped.total() > 0) {
    throw InputError(name, 0, 0,
                     "every data row was dropped (" + std::to_string(dropped.missing) +
                         " missing, " + std::to_string(dropped.invalid) + " not rotations)");
  }
  for (const std::optional<std::string>& w : layout.key_wanted) {
    if (w) throw InputError(name, 0, 0, "--group: no data row has that key");
  }
  throw InputError(name, 0, 0, "empty input (no data rows)");
}

// What was read, for the caller: format, columns, header and warnings.
void describe(const Layout& layout, const Warnings& warnings, const std::string& name,
              ReadResult& result) {
  result.format = layout.format.name;
  result.weights_column = layout.weight_name;
  if (layout.timed) {
    result.time_column = layout.time_name;
    result.time_unit = layout.time_is_frame ? "frame" : "s";
  }
  result.header = layout.header;
  result.warnings = warnings.format(name);
}

}  // namespace

ReadResult read_table(const Input& input, const std::string& name, const ReadOptions& options,
                      Monitor* monitor) {
  if (monitor != nullptr) monitor->set_total(input.size());
  std::string scratch;
  const std::string_view prefix = read_prefix(input, scratch);
  const std::size_t bom = prefix.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  Warnings warnings;
  const Layout layout = read_header(prefix.substr(bom), name, options, warnings);

  std::deque<Range> ranges = split_ranges(input, bom + layout.data_offset, layout);
  ReadResult result;
  RotationSet& set = result.set;
  const std::vector<std::size_t> base = allocate(input, ranges, layout, set);
  parse_ranges(input, ranges, layout, monitor);
  take_problems(ranges, name, warnings);
  take_keys(ranges, layout, result);

  const std::size_t rows = row_count(ranges);
  if (rows == 0) refuse_no_rows(layout, result.dropped, name);
  if (monitor != nullptr) monitor->check();
  const bool one_piece_each = std::all_of(ranges.begin(), ranges.end(),
                                          [](const Range& r) { return r.pieces.size() == 1; });
  if (one_piece_each) {
    close_gaps(ranges, base, layout, rows, set);
  } else {
    gather_pieces(ranges, layout, rows, set);
  }
  if (layout.weighted) refuse_zero_weights(set, layout, name);
  if (layout.labelled) take_labels(ranges, rows, set);
  describe(layout, warnings, name, result);
  return result;
}

}  // namespace rotavg::io::detail
