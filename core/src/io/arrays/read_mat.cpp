#include "io/arrays/read_mat.hpp"

#include <matio.h>

#include <memory>
#include <mutex>

#include "io/arrays/array_file.hpp"
#include "io/arrays/matio_library.hpp"
#include "io/read_input.hpp"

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

// A v7.3 MAT-file opened with the libhdf5 that libmatio links, for what
// libmatio does not say: the variables it cannot list and why. It reads a
// variable's MATLAB_class attribute as a NUL-terminated string of the
// attribute's own size, so h5py's fixed-length default (NULLPAD, no room for
// the NUL) loses its last letter ("doubl": the class reads as empty), and a
// variable-length string (h5py's for a str) or no attribute at all ends its
// list of variables there.
class Hdf5View {
 public:
  explicit Hdf5View(const std::string& path) : h5_(hdf5_library()) {
    if (h5_ == nullptr) return;
    h5_->eget_auto(H5E_DEFAULT, &said_, &said_data_);
    h5_->eset_auto(H5E_DEFAULT, nullptr, nullptr);  // a missing attribute is an answer here
    file_ =
        h5_->fopen(path.c_str(), 0u /* H5F_ACC_RDONLY, whose macro calls H5open */, H5P_DEFAULT);
  }
  ~Hdf5View() {
    if (h5_ == nullptr) return;
    if (file_ >= 0) h5_->fclose(file_);
    h5_->eset_auto(H5E_DEFAULT, said_, said_data_);
  }
  Hdf5View(const Hdf5View&) = delete;
  Hdf5View& operator=(const Hdf5View&) = delete;

  // The names at the top of the file, but libmatio's own (#refs#, #subsystem#).
  std::vector<std::string> variables() const {
    std::vector<std::string> names;
    H5G_info_t info{};
    if (file_ < 0 || h5_->gget_info(file_, &info) < 0) return names;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      const ssize_t n =
          h5_->lget_name_by_idx(file_, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
      if (n <= 0) continue;
      std::string name(static_cast<std::size_t>(n) + 1, '\0');
      h5_->lget_name_by_idx(file_, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(),
                            H5P_DEFAULT);
      name.resize(static_cast<std::size_t>(n));
      if (name[0] != '#') names.push_back(std::move(name));
    }
    return names;
  }

  // Why libmatio cannot take the class of variable `name`; empty when its
  // MATLAB_class attribute is as MATLAB writes it (or cannot be looked at).
  std::string class_problem(const std::string& name) const {
    const hid_t object = file_ < 0 ? -1 : h5_->oopen(file_, name.c_str(), H5P_DEFAULT);
    if (object < 0) return "";
    const std::string nullterm =
        " as a NULLTERM string (as MATLAB writes it; h5py: a type from h5py.h5t.C_S1 with "
        "set_strpad(h5py.h5t.STR_NULLTERM)) or save a v7 MAT-file";
    const std::string cannot = ", which libmatio cannot read; write it" + nullterm;
    std::string problem;
    const htri_t has = h5_->aexists(object, "MATLAB_class");
    if (has == 0) {
      problem =
          "unreadable: it has no MATLAB_class attribute, which libmatio needs; give it one "
          "('double')" +
          nullterm;
    } else if (has > 0) {
      const hid_t attribute = h5_->aopen(object, "MATLAB_class", H5P_DEFAULT);
      const hid_t type = attribute < 0 ? -1 : h5_->aget_type(attribute);
      if (type >= 0 && h5_->tget_class(type) == H5T_STRING) {
        if (h5_->tis_variable_str(type) > 0) {
          problem = "unreadable: its MATLAB_class attribute is a variable-length string" + cannot;
        } else if (const H5T_str_t pad = h5_->tget_strpad(type);
                   pad == H5T_STR_NULLPAD || pad == H5T_STR_SPACEPAD) {
          problem = std::string("unreadable: its MATLAB_class attribute is a ") +
                    (pad == H5T_STR_NULLPAD ? "NULLPAD" : "SPACEPAD") + " string" + cannot;
        }
      }
      if (type >= 0) h5_->tclose(type);
      if (attribute >= 0) h5_->aclose(attribute);
    }
    h5_->oclose(object);
    return problem;
  }

 private:
  const Hdf5Library* h5_;
  hid_t file_ = -1;
  H5E_auto2_t said_ = nullptr;
  void* said_data_ = nullptr;
};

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
    if (version_ == "mat v7.3") explain_v73(path);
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

  // Variables libmatio read as empty or did not list: why, from libhdf5.
  void explain_v73(const std::string& path) {
    const Hdf5View h5(path);
    for (ArrayEntry& e : entries_) {
      if (e.refusal != "empty") continue;
      const std::string why = h5.class_problem(e.name);
      if (!why.empty()) e.refusal = why;
    }
    for (const std::string& name : h5.variables()) {
      bool listed = false;
      for (const ArrayEntry& e : entries_) listed = listed || e.name == name;
      if (listed) continue;
      ArrayEntry e;
      e.name = name;
      e.refusal = h5.class_problem(name);
      if (e.refusal.empty())
        e.refusal = "unreadable: libmatio stopped listing the variables before it";
      entries_.push_back(std::move(e));
    }
  }

  const std::string& file_;
  const MatioLibrary& matio_;
  std::unique_ptr<mat_t, MatCloser> mat_;
  std::string version_;
  std::vector<ArrayEntry> entries_;
};

}  // namespace

ReadResult read_mat(const std::string& path, const std::string& file, const ReadOptions& options,
                    Monitor* monitor) {
  const MatFile mat(path, file);
  return read_array_file(mat, file, mat.version(), "variable", options, monitor);
}

std::vector<ArrayEntry> mat_entries(const std::string& path, const std::string& file) {
  return MatFile(path, file).entries();
}

}  // namespace rotavg::io::detail
