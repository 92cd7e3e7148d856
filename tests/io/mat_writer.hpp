// MAT-files of 3x3xN rotation matrices (MATLAB's order), written by libmatio
// for the tests of the reader, the command line and the window.
#pragma once

#include <matio.h>

#include <string>
#include <utility>
#include <vector>

namespace iotest {

// Writes each (name, 3x3xN values in MATLAB's order) as a double variable;
// false when matio cannot create the file.
inline bool write_matrix_mat(const std::string& path, mat_ft version,
                             const std::vector<std::pair<std::string, std::vector<double>>>& vars,
                             matio_compression compression = MAT_COMPRESSION_NONE) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, version);
  if (mat == nullptr) return false;
  for (const auto& [name, values] : vars) {
    std::vector<double> data = values;  // matio takes a non-const pointer
    std::size_t dims[3] = {3, 3, data.size() / 9};
    matvar_t* v = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 3, dims, data.data(), 0);
    Mat_VarWrite(mat, v, compression);
    Mat_VarFree(v);
  }
  Mat_Close(mat);
  return true;
}

}  // namespace iotest
