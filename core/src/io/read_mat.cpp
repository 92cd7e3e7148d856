#include "read_mat.hpp"

#include <matio.h>

#include <memory>
#include <mutex>

#include "array_file.hpp"
#include "matio_library.hpp"
#include "read_input.hpp"

namespace rotavg::io::detail {
namespace {

// matio reports through a logger; by default it prints. Keep its last word
// for our message instead.
thread_local std::string matio_said;
void keep_message(int, char* message) { matio_said = message != nullptr ? message : ""; }

void quiet_matio(const MatioLibrary& matio) {
  static std::once_flag once;
  std::call_once(once, [&] { matio.log_init_func("rotavg", keep_message); });
}

std::string refusal(const matvar_t& v) {
  if (v.isComplex) return "complex";
  if (v.isLogical) return "logical";
  switch (v.class_type) {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
      return "";
    case MAT_C_CELL:
      return "a cell array";
    case MAT_C_STRUCT:
      return "a struct";
    case MAT_C_OBJECT:
    case MAT_C_OPAQUE:
    case MAT_C_FUNCTION:
      return "an object";
    case MAT_C_CHAR:
      return "text (char)";
    case MAT_C_SPARSE:
      return "sparse";
    case MAT_C_EMPTY:
      return "empty";
    default:
      return "integer";
  }
}

struct MatCloser {
  const MatioLibrary* matio;
  void operator()(mat_t* m) const { matio->close(m); }
};
struct VarFreer {
  const MatioLibrary* matio;
  void operator()(matvar_t* v) const { matio->free(v); }
};

// A variable read whole, and its values as bytes.
struct LoadedVariable {
  std::unique_ptr<matvar_t, VarFreer> var;
  std::unique_ptr<Input> bytes;
};

class MatFile final : public ArrayFile {
 public:
  MatFile(const std::string& path, const std::string& file)
      : file_(file), matio_(matio_library(file)), mat_(nullptr, MatCloser{&matio_}) {
    quiet_matio(matio_);
    matio_said.clear();
    mat_.reset(matio_.open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat_) throw InputError(file_, 0, 0, "not a readable MAT-file" + said());
    version_ = matio_.get_version(mat_.get()) == MAT_FT_MAT73 ? "mat v7.3" : "mat v5";
    while (matvar_t* raw = matio_.read_next_info(mat_.get())) {
      const std::unique_ptr<matvar_t, VarFreer> v(raw, VarFreer{&matio_});
      ArrayEntry e;
      e.name = v->name != nullptr ? v->name : "";
      e.shape.assign(v->dims, v->dims + v->rank);
      e.refusal = refusal(*v);
      entries_.push_back(std::move(e));
    }
  }

  const std::string& version() const { return version_; }
  const std::vector<ArrayEntry>& entries() const override { return entries_; }

  OpenedArray open(std::size_t i) const override {
    const ArrayEntry& e = entries_[i];
    auto loaded = std::make_shared<LoadedVariable>(
        LoadedVariable{std::unique_ptr<matvar_t, VarFreer>(nullptr, VarFreer{&matio_}), nullptr});
    matio_said.clear();
    loaded->var.reset(matio_.read(mat_.get(), e.name.c_str()));
    const matvar_t* v = loaded->var.get();
    if (v == nullptr || v->data == nullptr) {
      throw InputError(file_, 0, 0, "cannot read variable '" + e.name + "'" + said());
    }
    OpenedArray opened;
    ArrayInfo& a = opened.info;
    a.shape.assign(v->dims, v->dims + v->rank);
    a.item_size = v->class_type == MAT_C_DOUBLE ? 8 : 4;
    const std::size_t n = element_count(a.shape);
    if (n == 0 || static_cast<std::size_t>(v->data_size) != a.item_size ||
        v->nbytes != n * a.item_size) {
      throw InputError(file_, 0, 0,
                       "variable '" + e.name + "': " + std::to_string(v->nbytes) +
                           " bytes of data for shape " + shape_text(a.shape));
    }
    loaded->bytes = memory_input(std::string_view(static_cast<const char*>(v->data), v->nbytes));
    a.fortran_order = true;  // MATLAB's order
    a.matlab = true;
    a.byte_offsets = false;  // matio decoded (and maybe inflated) them
    a.bytes = loaded->bytes.get();
    a.name = "variable '" + e.name + "'";
    opened.keep = loaded;
    return opened;
  }

 private:
  static std::string said() { return matio_said.empty() ? "" : " (matio: " + matio_said + ")"; }

  const std::string& file_;
  const MatioLibrary& matio_;
  std::unique_ptr<mat_t, MatCloser> mat_;
  std::string version_;
  std::vector<ArrayEntry> entries_;
};

}  // namespace

bool is_mat(std::string_view head) {
  return head.size() >= 128 && head.substr(0, 6) == "MATLAB" &&
         (head.substr(126, 2) == "IM" || head.substr(126, 2) == "MI");
}

ReadResult read_mat(const std::string& path, const std::string& file, const ReadOptions& options,
                    Monitor* monitor) {
  const MatFile mat(path, file);
  return read_array_file(mat, file, mat.version(), "variable", options, monitor);
}

std::vector<ArrayEntry> mat_entries(const std::string& path, const std::string& file) {
  return MatFile(path, file).entries();
}

}  // namespace rotavg::io::detail
