#include "io/text/read_diagnostics.hpp"

#include <utility>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {

void Warnings::add(long line, long column, std::string message) {
  if (wants_text()) {
    kept_.push_back({line, column, std::move(message)});
  } else {
    ++dropped_;
  }
}

void Warnings::shift_lines(long offset) {
  for (Diag& d : kept_) {
    if (d.line > 0) d.line += offset;
  }
}

void Warnings::append(const Warnings& later) {
  for (const Diag& d : later.kept_) add(d.line, d.column, d.message);
  dropped_ += later.dropped_;
}

std::vector<std::string> Warnings::format(const std::string& file) const {
  std::vector<std::string> out;
  for (const Diag& d : kept_) out.push_back(InputError(file, d.line, d.column, d.message).what());
  if (dropped_ > 0) {
    out.push_back(file + ": ... and " + std::to_string(dropped_) + " more warning" +
                  (dropped_ == 1 ? "" : "s") + " like these");
  }
  return out;
}

}  // namespace rotavg::io::detail
