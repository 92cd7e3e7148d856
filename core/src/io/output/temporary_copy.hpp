// Bytes in memory as a private temporary file, for a library that reads only
// files (libmatio): a MAT-file that came through a pipe.
#pragma once

#include <string>
#include <string_view>

namespace rotavg::io::detail {

class TemporaryCopy {
 public:
  // Writes `bytes` to a new file (mode 0600) in $TMPDIR or /tmp. Throws
  // InputError naming `name` when it cannot.
  TemporaryCopy(std::string_view bytes, const std::string& name);
  ~TemporaryCopy();  // removes the file
  TemporaryCopy(const TemporaryCopy&) = delete;
  TemporaryCopy& operator=(const TemporaryCopy&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace rotavg::io::detail
