#include "rotavg/core/io/input_error.hpp"

#include <utility>

namespace rotavg::io {
namespace {

std::string located(const std::string& file, long line, long column, const std::string& message) {
  std::string s = file;
  if (line > 0) {
    s += ':' + std::to_string(line);
    if (column > 0) s += ':' + std::to_string(column);
  }
  return s + ": " + message;
}

}  // namespace

InputError::InputError(std::string file_, long line_, long column_, std::string message_)
    : std::runtime_error(located(file_, line_, column_, message_)),
      file(std::move(file_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

}  // namespace rotavg::io
