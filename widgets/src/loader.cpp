#include "rotavg/widgets/loader.hpp"

#include <algorithm>
#include <fstream>

namespace rotavg::widgets {

std::vector<std::string> read_head(const std::string& path, int max_lines) {
  // Bounded: a file with no newline (or a device that never ends) is not read whole.
  constexpr std::size_t kMaxBytes = 256 * 1024;
  std::string text(kMaxBytes, '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(in ? text.size()
                 : static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  std::vector<std::string> lines;
  for (std::size_t pos = 0; pos < text.size() && int(lines.size()) < max_lines;) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string l = text.substr(pos, nl - pos);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.size() > 400) l = l.substr(0, 400) + "…";
    lines.push_back(std::move(l));
    pos = nl + 1;
  }
  return lines;
}

}  // namespace rotavg::widgets
