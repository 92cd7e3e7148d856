// The one way rotavg writes an output file (figures, generated data sets,
// exported results, screenshots), so that every writer treats the path alike:
// - a regular file, or a name that does not exist yet, is written to a
//   temporary file in the same directory and renamed over the name at the end
//   (atomic: an error or a crash before commit() never leaves a partial file;
//   an existing file keeps its permission bits, and its owner and group where
//   the process may set them; other hard links to it keep the old content);
// - a symbolic link is written through: its final target is written as above
//   (a dangling link's target is created), and the link stays a link;
// - a FIFO or a character device (/dev/null, /dev/stdout, a terminal) is
//   written in place, never replaced: the content is first produced in a
//   temporary file under the system temp directory, then copied into it, so
//   a failure writes nothing to it;
// - a directory, a socket, a block device, a path ending in '/', a missing
//   directory, an unwritable directory or file are refused with an
//   OutputError before anything is written.
// Every message starts with the path as given: "PATH: is a directory".
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace rotavg::io {

// A path that cannot be written, or a write that failed.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OutputKind {
  file,    // a regular file (new or existing, maybe reached through a link)
  stream,  // a FIFO or character device, written in place
};

// Classifies `path` without creating anything; throws OutputError when it
// cannot be written. For early checks of command line options.
OutputKind check_output_path(const std::string& path);

// An output in progress. Write the content to temp_path() (an empty file that
// exists, whose name ends with `temp_suffix`, e.g. ".svg" for writers that
// insist on an extension), then call commit(). Without commit(), the
// destructor removes the temporary file and the destination is untouched.
class OutputFile {
 public:
  explicit OutputFile(std::string path, const std::string& temp_suffix = "");
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }  // as given
  const std::string& temp_path() const { return temp_; }
  OutputKind kind() const { return kind_; }

  // Moves the content into place: rename for a file, a copy for a stream
  // (blocks until a FIFO has a reader). Throws OutputError; the temporary
  // file is removed either way.
  void commit();

 private:
  std::string path_;    // as given
  std::string target_;  // what is replaced or written: the link's final target, or path_
  std::string temp_;
  OutputKind kind_ = OutputKind::file;
  int mode_ = -1;                      // permission bits to keep (existing file), -1: as created
  long long owner_ = -1, group_ = -1;  // owner and group to keep where allowed (existing file)
  bool done_ = false;
};

// The part of the file name after its last '.', in lower case ("" for none):
// how the writers choose a format from an output path.
std::string file_extension(const std::string& path);

// Writes `bytes` to `path` through an OutputFile.
void write_output_file(const std::string& path, std::string_view bytes);

}  // namespace rotavg::io
