// Bad input named by its place in the file: what() is "FILE:LINE:COLUMN: message",
// with LINE and COLUMN 1-based and left out where unknown ("FILE: empty input").
// The command line maps it to exit code 2; the GUI shows it to the user.
#pragma once

#include <stdexcept>
#include <string>

namespace rotavg::io {

struct InputError : std::runtime_error {
  InputError(std::string file, long line, long column, std::string message);

  std::string file;
  long line = 0;        // 1-based; 0 = unknown
  long column = 0;      // 1-based byte column in the line; 0 = unknown
  std::string message;  // what() without the "FILE:LINE:COLUMN: " prefix
};

// The file's columns fit more than one format (4 columns without a header,
// Euler angles without their sequence): the user has to choose one. The GUI
// answers it with its format dialog.
struct FormatNeeded : InputError {
  using InputError::InputError;
};

// Several arrays of a MAT-file or .npz could hold the rotations and no
// --variable names one: the user has to choose (io::list_arrays lists them).
// The GUI answers it with its format dialog's variable chooser.
struct VariableNeeded : FormatNeeded {
  using FormatNeeded::FormatNeeded;
};

}  // namespace rotavg::io
