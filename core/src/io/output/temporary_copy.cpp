#include "io/output/temporary_copy.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {

TemporaryCopy::TemporaryCopy(std::string_view bytes, const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  std::string pattern =
      std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/rotavg-input-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  const int fd = ::mkostemp(buf.data(), O_CLOEXEC);  // mode 0600
  const auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    throw InputError(name, 0, 0,
                     std::string(what) + " a temporary copy in " +
                         pattern.substr(0, pattern.rfind('/')) +
                         " (libmatio reads files only): " + why);
  };
  if (fd < 0) fail("cannot create");
  path_ = buf.data();
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      ::close(fd);
      ::unlink(path_.c_str());
      fail("cannot write");
    }
    done += static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0) {
    ::unlink(path_.c_str());
    fail("cannot write");
  }
}

TemporaryCopy::~TemporaryCopy() { ::unlink(path_.c_str()); }

}  // namespace rotavg::io::detail
