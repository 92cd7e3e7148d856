// What the TRC and marker-CSV readers share: lines with their numbers,
// fields split at one separator (an empty field is a gap), numbers.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {

struct TextLine {
  std::string_view text;  // without the line end
  long number = 0;        // 1-based
};

class LineCursor {
 public:
  explicit LineCursor(std::string_view text);
  // The next line, or nothing at the end.
  std::optional<TextLine> next();

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  long line_ = 0;
};

struct Field {
  std::string_view text;  // trimmed of blanks
  long column = 0;        // 1-based byte column of the field's start
};

// Fields at `separator`; ' ' splits at runs of blanks (no empty fields then).
std::vector<Field> split_fields(std::string_view line, char separator);

// A number, or nothing for an empty field or NaN (a gap). Throws InputError
// at the field otherwise.
std::optional<double> gap_or_number(const Field& f, const std::string& file, long line);

// A number; throws InputError at the field when it is not one.
double number_field(const Field& f, const std::string& file, long line, const std::string& what);

}  // namespace rotavg::io::detail
