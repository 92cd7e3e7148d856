// The tests' one file slurp.
#pragma once

#include <filesystem>
#include <string>

namespace rotavg::test_support {

// The whole file, byte for byte; empty when it cannot be opened.
std::string read_file(const std::filesystem::path& path);

}  // namespace rotavg::test_support
