// The tests' one temporary directory: a fresh folder under the system temp dir
// (TMPDIR), removed with everything in it when the object goes.
#pragma once

#include <filesystem>
#include <string>

namespace rotavg::test_support {

class TempDir {
 public:
  // `tag` goes into the folder's name (rotavg-TAG-PID-RANDOM), to tell whose it is.
  explicit TempDir(const std::string& tag = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` in the directory (nothing is created).
  std::string path(const std::string& name) const;
  // Writes `bytes` to the file `name` in the directory and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path path_;
};

}  // namespace rotavg::test_support
