#include "io/arrays/npy_header.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "io/text/read_text.hpp"
#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;  // NumPy writes well under a kilobyte

bool little_endian_host() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// A recursive-descent reader of the header's dict literal: string keys,
// values that are strings, True/False or tuples of integers.
class DictParser {
 public:
  DictParser(std::string_view text, std::size_t base, const std::string& file,
             const std::string& what)
      : text_(text), base_(base), file_(file), what_(what) {}

  NpyHeader parse() {
    expect('{');
    bool have_descr = false, have_order = false, have_shape = false;
    for (;;) {
      skip_blanks();
      if (peek() == '}') break;
      const std::size_t key_at = pos_;
      const std::string key = string_literal();
      expect(':');
      skip_blanks();
      if (key == "descr") {
        if (peek() != '\'' && peek() != '"') {
          fail(pos_,
               "'descr' is not a simple dtype string (a structured dtype?): rotavg reads "
               "float64 or float32");
        }
        descr_at_ = pos_;
        header_.descr = string_literal();
        have_descr = true;
      } else if (key == "fortran_order") {
        header_.fortran_order = boolean();
        have_order = true;
      } else if (key == "shape") {
        header_.shape = tuple();
        have_shape = true;
      } else {
        fail(key_at, "unknown key " + quoted_snippet(key) + " in the header");
      }
      skip_blanks();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != '}') fail(pos_, "expected ',' or '}' in the header");
    }
    const std::size_t close_at = pos_++;
    if (!have_descr || !have_order || !have_shape) {
      fail(close_at, std::string("the header lacks '") +
                         (!have_descr   ? "descr"
                          : !have_order ? "fortran_order"
                                        : "shape") +
                         "'");
    }
    skip_blanks();
    if (pos_ < text_.size() && text_[pos_] != '\n') fail(pos_, "text after the header's dict");
    dtype();
    return header_;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& message) const {
    throw InputError(file_, 0, 0,
                     (what_.empty() ? "" : what_ + ": ") + "byte offset " +
                         std::to_string(base_ + at) + ": " + message);
  }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

  void skip_blanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }

  void expect(char c) {
    skip_blanks();
    if (peek() != c) fail(pos_, std::string("expected '") + c + "' in the header");
    ++pos_;
  }

  std::string string_literal() {
    skip_blanks();
    const char quote = peek();
    if (quote != '\'' && quote != '"') fail(pos_, "expected a quoted key or value");
    const std::size_t start = ++pos_;
    while (pos_ < text_.size() && text_[pos_] != quote) {
      if (text_[pos_] == '\\' || text_[pos_] == '\n')
        fail(pos_, "unexpected character in a string");
      ++pos_;
    }
    if (pos_ >= text_.size()) fail(start - 1, "unterminated string");
    return std::string(text_.substr(start, pos_++ - start));
  }

  bool boolean() {
    if (text_.substr(pos_, 4) == "True") {
      pos_ += 4;
      return true;
    }
    if (text_.substr(pos_, 5) == "False") {
      pos_ += 5;
      return false;
    }
    fail(pos_, "'fortran_order' is neither True nor False");
  }

  std::vector<std::size_t> tuple() {
    if (peek() != '(') fail(pos_, "'shape' is not a tuple");
    ++pos_;
    std::vector<std::size_t> shape;
    for (;;) {
      skip_blanks();
      if (peek() == ')') break;
      const std::size_t at = pos_;
      std::size_t v = 0;
      bool digits = false;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
        const auto d = static_cast<std::size_t>(text_[pos_] - '0');
        if (v > (SIZE_MAX - d) / 10) fail(at, "dimension too large");
        v = v * 10 + d;
        digits = true;
        ++pos_;
      }
      if (!digits) fail(at, "a dimension of 'shape' is not a non-negative integer");
      if (peek() == 'L') ++pos_;  // Python 2's long integers
      shape.push_back(v);
      skip_blanks();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() != ')') fail(pos_, "expected ',' or ')' in 'shape'");
    }
    ++pos_;
    return shape;
  }

  void dtype() {
    const std::string& d = header_.descr;
    const bool known_order = !d.empty() && (d[0] == '<' || d[0] == '>' || d[0] == '=');
    const std::string_view type = known_order ? std::string_view(d).substr(1) : d;
    if (!known_order || (type != "f8" && type != "f4")) {
      fail(descr_at_, "dtype " + quoted_snippet(d) +
                          ": rotavg reads float64 or float32 ('<f8', '>f8', '<f4', '>f4')");
    }
    header_.item_size = type == "f8" ? 8 : 4;
    const bool little = d[0] == '<' || (d[0] == '=' && little_endian_host());
    header_.swap_bytes = little != little_endian_host();
  }

  std::string_view text_;
  std::size_t base_;
  const std::string& file_;
  const std::string& what_;
  std::size_t pos_ = 0;
  std::size_t descr_at_ = 0;
  NpyHeader header_;
};

// The little-endian header length after magic and version.
std::size_t header_length(std::string_view bytes, std::size_t length_bytes) {
  std::size_t length = 0;
  for (std::size_t k = length_bytes; k-- > 0;) {
    length = length * 256 + static_cast<unsigned char>(bytes[8 + k]);
  }
  return length;
}

}  // namespace

std::size_t npy_header_size(std::string_view first) {
  if (first.size() < 12 || first.substr(0, kNpyMagic.size()) != kNpyMagic) return 0;
  const auto major = static_cast<unsigned char>(first[6]);
  if (major < 1 || major > 3) return 0;
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  return std::min(8 + length_bytes + header_length(first, length_bytes), kMaxHeaderBytes + 12);
}

NpyHeader parse_npy_header(std::string_view bytes, const std::string& file, const std::string& what,
                           std::size_t base) {
  const std::string prefix = what.empty() ? "" : what + ": ";
  const auto fail = [&](std::size_t at, const std::string& message) {
    return InputError(file, 0, 0,
                      prefix + "byte offset " + std::to_string(base + at) + ": " + message);
  };
  if (bytes.substr(0, kNpyMagic.size()) != kNpyMagic) throw fail(0, "not a .npy array (no magic)");
  if (bytes.size() < 10) throw fail(bytes.size(), "truncated .npy header");
  const auto major = static_cast<unsigned char>(bytes[6]);
  if (major < 1 || major > 3) {
    throw fail(6, ".npy format version " + std::to_string(major) + "." +
                      std::to_string(static_cast<unsigned char>(bytes[7])) +
                      " (known: 1.0, 2.0, 3.0)");
  }
  const std::size_t length_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8 + length_bytes) throw fail(bytes.size(), "truncated .npy header");
  const std::size_t length = header_length(bytes, length_bytes);
  const std::size_t start = 8 + length_bytes;
  if (length > kMaxHeaderBytes) {
    throw fail(8, "header length " + std::to_string(length) + " is not believable");
  }
  if (bytes.size() < start + length) {
    throw fail(bytes.size(), "truncated: the header says it is " + std::to_string(length) +
                                 " bytes long, the file ends first");
  }
  const std::string_view text = bytes.substr(start, length);
  if (major < 3 || !valid_utf8(text)) {
    for (std::size_t k = 0; k < text.size(); ++k) {
      const auto c = static_cast<unsigned char>(text[k]);
      if (c < 0x20 && c != '\n' && c != '\t') throw fail(start + k, "control byte in the header");
    }
  }
  NpyHeader h = DictParser(text, base + start, file, what).parse();
  h.data_offset = start + length;
  return h;
}

}  // namespace rotavg::io::detail
