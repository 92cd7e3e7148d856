#include "io/arrays/matio_library.hpp"

#include <dlfcn.h>

#include <mutex>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {
namespace {

template <class F>
bool bind(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(::dlsym(handle, name));
  return f != nullptr;
}

struct Loaded {
  MatioLibrary api;
  std::string problem;  // empty: loaded
  void* handle = nullptr;
};

Loaded load() {
  Loaded l;
  void* handle = ::dlopen(ROTAVG_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    l.problem = std::string("reading MAT-files needs libmatio (" ROTAVG_MATIO_SONAME
                            ", Debian's libmatio11), which cannot be loaded") +
                (why != nullptr ? ": " + std::string(why) : "");
    return l;
  }
  l.handle = handle;
  MatioLibrary& a = l.api;
  const bool all = bind(handle, "Mat_Open", a.open) && bind(handle, "Mat_Close", a.close) &&
                   bind(handle, "Mat_GetVersion", a.get_version) &&
                   bind(handle, "Mat_VarReadNextInfo", a.read_next_info) &&
                   bind(handle, "Mat_VarRead", a.read) && bind(handle, "Mat_VarFree", a.free) &&
                   bind(handle, "Mat_LogInitFunc", a.log_init_func);
  if (!all) l.problem = ROTAVG_MATIO_SONAME " lacks functions rotavg needs";
  return l;  // the library stays loaded for the life of the process
}

Loaded& loaded_matio() {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  return loaded;
}

}  // namespace

const MatioLibrary& matio_library(const std::string& file) {
  const Loaded& loaded = loaded_matio();
  if (!loaded.problem.empty()) throw InputError(file, 0, 0, loaded.problem);
  return loaded.api;
}

const Hdf5Library* hdf5_library() {
  static std::once_flag once;
  static Hdf5Library h;
  static bool all = false;
  std::call_once(once, [] {
    void* m = loaded_matio().handle;  // dlsym on it searches its dependencies too
    all = m != nullptr && bind(m, "H5Fopen", h.fopen) && bind(m, "H5Fclose", h.fclose) &&
          bind(m, "H5Oopen", h.oopen) && bind(m, "H5Oclose", h.oclose) &&
          bind(m, "H5Aexists", h.aexists) && bind(m, "H5Aopen", h.aopen) &&
          bind(m, "H5Aclose", h.aclose) && bind(m, "H5Aget_type", h.aget_type) &&
          bind(m, "H5Tclose", h.tclose) && bind(m, "H5Tget_class", h.tget_class) &&
          bind(m, "H5Tget_strpad", h.tget_strpad) &&
          bind(m, "H5Tis_variable_str", h.tis_variable_str) &&
          bind(m, "H5Eget_auto2", h.eget_auto) && bind(m, "H5Eset_auto2", h.eset_auto) &&
          bind(m, "H5Gget_info", h.gget_info) && bind(m, "H5Lget_name_by_idx", h.lget_name_by_idx);
  });
  return all ? &h : nullptr;
}

}  // namespace rotavg::io::detail
