#include "io/arrays/read_npy.hpp"

#include <cstdint>

#include "io/arrays/array_file.hpp"
#include "io/arrays/npy_header.hpp"
#include "io/arrays/zip_directory.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kHeaderPeek = 4096;                // NumPy's headers are a few hundred bytes
constexpr std::size_t kMaxEntryHeader = (1 << 16) + 16;  // what NumPy's version 1.0 allows

// What a deflated entry may inflate to, checked before inflating: a stored
// array is backed by the file's own bytes (as a text file's rows are), a
// deflated one only by its declared size, which zeros make 1000 times the file.
// Measured rotations compress a few times at most (float mantissas are noise),
// so any such array passes, and up to 256 MiB of anything, however repetitive.
constexpr std::uint64_t kInflateFloor = std::uint64_t(256) << 20;
constexpr std::uint64_t kInflateRatio = 64;

NpyHeader header_of(const Input& input, const std::string& file, const std::string& what) {
  std::string scratch;
  std::string_view head = input.peek(0, kHeaderPeek, scratch);
  const std::size_t need = npy_header_size(head);
  if (need > head.size()) head = input.peek(0, need, scratch);
  return parse_npy_header(head, file, what, 0);
}

// The array of the .npy in `input`; `what` names it in messages ("" for a
// lone .npy file).
ArrayInfo npy_array(const Input& input, const NpyHeader& h, const std::string& file,
                    const std::string& what) {
  ArrayInfo a;
  a.shape = h.shape;
  a.item_size = h.item_size;
  a.swap_bytes = h.swap_bytes;
  a.fortran_order = h.fortran_order;
  a.offset = h.data_offset;
  a.bytes = &input;
  a.name = what.empty() ? "array" : what;
  const std::size_t n = element_count(h.shape);
  if (n != 0 && n <= (input.size() - std::min(input.size(), a.offset)) / a.item_size) {
    const std::size_t end = a.offset + n * a.item_size;
    if (input.size() > end) {
      throw InputError(file, 0, 0,
                       (what.empty() ? "" : what + ": ") + "byte offset " + std::to_string(end) +
                           ": " + std::to_string(input.size() - end) +
                           " bytes after the data of shape " + shape_text(h.shape) + " (" +
                           h.descr + "): the header does not describe the file");
    }
  }
  return a;
}

std::string entry_name(const std::string& zip_name) {
  const std::string ext = ".npy";
  if (zip_name.size() > ext.size() &&
      zip_name.compare(zip_name.size() - ext.size(), ext.size(), ext) == 0) {
    return zip_name.substr(0, zip_name.size() - ext.size());
  }
  return zip_name;
}

class NpzFile final : public ArrayFile {
 public:
  NpzFile(const Input& zip, const std::string& file)
      : zip_(zip), file_(file), directory_(read_zip_directory(zip, file)) {
    for (const ZipEntry& e : directory_) {
      ArrayEntry a;
      std::string descr;
      a.name = entry_name(e.name);
      if (a.name == e.name) {
        a.refusal = "not a .npy entry";
      } else {
        try {
          const std::unique_ptr<Input> head =
              open_zip_entry(zip_, e, file_, what(a.name), kMaxEntryHeader);
          const NpyHeader h = header_of(*head, file_, what(a.name));
          a.shape = h.shape;
          descr = h.descr;
        } catch (const InputError& err) {
          const std::string own = what(a.name) + ": ";  // said once, by the caller
          a.refusal =
              "unreadable (" +
              (err.message.rfind(own, 0) == 0 ? err.message.substr(own.size()) : err.message) + ")";
        }
      }
      entries_.push_back(std::move(a));
      descr_.push_back(std::move(descr));
    }
  }

  const std::vector<ArrayEntry>& entries() const override { return entries_; }

  OpenedArray open(std::size_t i) const override {
    const std::string name = what(entries_[i].name);
    refuse_over_budget(i, name);
    std::shared_ptr<Input> entry = open_zip_entry(zip_, directory_[i], file_, name);
    OpenedArray opened;
    opened.info = npy_array(*entry, header_of(*entry, file_, name), file_, name);
    opened.keep = entry;
    return opened;
  }

 private:
  static std::string what(const std::string& name) { return "entry '" + name + "'"; }

  // Before inflating: the declared size against the budget (the header's
  // shape was read from the first bytes alone).
  void refuse_over_budget(std::size_t i, const std::string& name) const {
    const ZipEntry& z = directory_[i];
    if (z.method != 8 || z.size <= kInflateFloor || z.size / kInflateRatio <= z.compressed_size) {
      return;
    }
    const std::string& descr = descr_[i];
    throw InputError(file_, 0, 0,
                     name + " (" + shape_text(entries_[i].shape) +
                         (descr.empty() ? "" : ", " + descr) + "): " + std::to_string(z.size) +
                         " bytes deflated into " + std::to_string(z.compressed_size) +
                         ": rotavg inflates at most " + std::to_string(kInflateFloor >> 20) +
                         " MiB, or " + std::to_string(kInflateRatio) +
                         " times the deflated size, per entry; save it with numpy.savez (stored, "
                         "not compressed) to read it");
  }

  const Input& zip_;
  const std::string& file_;
  std::vector<ZipEntry> directory_;
  std::vector<ArrayEntry> entries_;
  std::vector<std::string> descr_;  // each entry's dtype as written ("" when unreadable)
};

std::string refused_option(const ReadOptions& options) {
  if (!options.variable.empty()) return "--variable " + options.variable;
  const std::string& w = options.weights_column;
  if (!w.empty() && w != "none" && w != "NONE" && w != "None") return "--weights " + w;
  if (!options.label_column.empty()) return "--label " + options.label_column;
  return "";
}

}  // namespace

ReadResult read_npy(const Input& input, const std::string& file, const ReadOptions& options,
                    Monitor* monitor) {
  const std::string refused = refused_option(options);
  if (!refused.empty()) {
    throw InputError(file, 0, 0,
                     refused +
                         ": a .npy file holds one array, the rotations (weights and labels "
                         "come with an .npz or a MAT-file)");
  }
  const NpyHeader h = header_of(input, file, "");
  Warnings warnings;
  ReadResult result =
      read_array_rotations(npy_array(input, h, file, ""), file, "npy", options, warnings, monitor);
  result.warnings = warnings.format(file);
  return result;
}

ReadResult read_npz(const Input& input, const std::string& file, const ReadOptions& options,
                    Monitor* monitor) {
  return read_array_file(NpzFile(input, file), file, "npz", "entry", options, monitor);
}

std::vector<ArrayEntry> npz_entries(const Input& input, const std::string& file) {
  return NpzFile(input, file).entries();
}

ArrayEntry npy_entry(const Input& input, const std::string& file) {
  ArrayEntry e;
  e.name = "array";
  e.shape = header_of(input, file, "").shape;
  return e;
}

}  // namespace rotavg::io::detail
