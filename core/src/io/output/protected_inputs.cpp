#include "rotavg/core/io/protected_inputs.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <mutex>
#include <vector>

namespace rotavg::io {
namespace {

struct Protected {
  dev_t device;
  ino_t inode;
  std::string path;  // as given
  std::string role;
};

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::vector<Protected>& registry() {
  static std::vector<Protected> r;
  return r;
}

}  // namespace

void protect_input(const std::string& path, const std::string& role) {
  struct stat st {};
  const bool found = path == "-" ? ::fstat(STDIN_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0;
  if (!found || !S_ISREG(st.st_mode)) return;
  const std::lock_guard<std::mutex> lock(registry_mutex());
  for (const Protected& p : registry())
    if (p.device == st.st_dev && p.inode == st.st_ino) return;  // the first role names it
  registry().push_back({st.st_dev, st.st_ino, path == "-" ? "<stdin>" : path, role});
}

void clear_protected_inputs() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  registry().clear();
}

std::string protected_input_conflict(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  const std::lock_guard<std::mutex> lock(registry_mutex());
  for (const Protected& p : registry())
    if (p.device == st.st_dev && p.inode == st.st_ino)
      return "is " + p.role + " " + p.path + " (the output would replace it)";
  return {};
}

}  // namespace rotavg::io
