// libmatio, loaded with dlopen on the first MAT-file: linked, it would bring
// HDF5 and its network stack (some 35 libraries, 0.2 s) into every start of
// rotavg and the GUI. The build finds the library's soname (ROTAVG_MATIO_SONAME).
#pragma once

// Types and prototypes only: core does not link libhdf5, so no macro that
// names one of its symbols (H5F_ACC_RDONLY, H5T_NATIVE_DOUBLE, ...).
#include <hdf5.h>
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

// The libhdf5 that libmatio links, for what libmatio does not say about a v7.3
// variable (the type of its MATLAB_class attribute). Bound through libmatio's
// handle after matio_library(); null when its functions cannot be found.
struct Hdf5Library {
  decltype(&H5Fopen) fopen = nullptr;
  decltype(&H5Fclose) fclose = nullptr;
  decltype(&H5Oopen) oopen = nullptr;
  decltype(&H5Oclose) oclose = nullptr;
  decltype(&H5Aexists) aexists = nullptr;
  decltype(&H5Aopen) aopen = nullptr;
  decltype(&H5Aclose) aclose = nullptr;
  decltype(&H5Aget_type) aget_type = nullptr;
  decltype(&H5Tclose) tclose = nullptr;
  decltype(&H5Tget_class) tget_class = nullptr;
  decltype(&H5Tget_strpad) tget_strpad = nullptr;
  decltype(&H5Tis_variable_str) tis_variable_str = nullptr;
  decltype(&H5Eget_auto2) eget_auto = nullptr;
  decltype(&H5Eset_auto2) eset_auto = nullptr;
  decltype(&H5Gget_info) gget_info = nullptr;
  decltype(&H5Lget_name_by_idx) lget_name_by_idx = nullptr;
};
const Hdf5Library* hdf5_library();

}  // namespace rotavg::io::detail
