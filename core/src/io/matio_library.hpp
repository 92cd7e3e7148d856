// libmatio, loaded with dlopen on the first MAT-file: linked, it would bring
// HDF5 and its network stack (some 35 libraries, 0.2 s) into every start of
// rotavg and the GUI. The build finds the library's soname (ROTAVG_MATIO_SONAME).
#pragma once

#include <matio.h>

#include <string>

namespace rotavg::io::detail {

struct MatioLibrary {
  decltype(&Mat_Open) open = nullptr;
  decltype(&Mat_Close) close = nullptr;
  decltype(&Mat_GetVersion) get_version = nullptr;
  decltype(&Mat_VarReadNextInfo) read_next_info = nullptr;
  decltype(&Mat_VarRead) read = nullptr;
  decltype(&Mat_VarFree) free = nullptr;
  decltype(&Mat_LogInitFunc) log_init_func = nullptr;
};

// The loaded library; InputError naming `file` when it is not installed.
const MatioLibrary& matio_library(const std::string& file);

}  // namespace rotavg::io::detail
