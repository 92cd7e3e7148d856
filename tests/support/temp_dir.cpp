#include "test_support/temp_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

namespace rotavg::test_support {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path p =
        fs::temp_directory_path() /
        ("rotavg-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    if (fs::create_directories(p)) {
      path_ = p;
      return;
    }
  }
  throw std::runtime_error("cannot make a temporary directory for " + tag);
}

TempDir::~TempDir() {
  // A test may have taken the write permission away (a read-only folder case).
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  for (auto it = fs::recursive_directory_iterator(path_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec) && !it->is_symlink(ec))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
  }
  fs::remove_all(path_, ec);
}

std::string TempDir::path(const std::string& name) const { return (path_ / name).string(); }

std::string TempDir::write(const std::string& name, const std::string& bytes) const {
  const fs::path p = path_ / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

}  // namespace rotavg::test_support
