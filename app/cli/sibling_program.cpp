#include "cli/sibling_program.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rotavg::cli {
namespace {

// The folder of this executable: /proc/self/exe, else argv[0]'s folder.
std::string own_directory(const char* argv0) {
  std::string path(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size());
  if (n > 0 && static_cast<std::size_t>(n) < path.size())
    path.resize(static_cast<std::size_t>(n));
  else
    path = argv0 ? argv0 : "";
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace

std::vector<std::string> sibling_candidates(const char* argv0, const std::string& name) {
  const std::string dir = own_directory(argv0);
  return {dir + "/" + name, dir + "/../libexec/rotavg/" + name};
}

std::string exec_sibling(const std::string& name, char** argv) {
  for (const std::string& path : sibling_candidates(argv[0], name)) {
    ::execv(path.c_str(), argv);
    if (errno != ENOENT && errno != ENOTDIR)
      return "cannot run " + path + ": " + std::strerror(errno);
  }
  return "";
}

}  // namespace rotavg::cli
