#include "matio_library.hpp"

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
  MatioLibrary& a = l.api;
  const bool all = bind(handle, "Mat_Open", a.open) && bind(handle, "Mat_Close", a.close) &&
                   bind(handle, "Mat_GetVersion", a.get_version) &&
                   bind(handle, "Mat_VarReadNextInfo", a.read_next_info) &&
                   bind(handle, "Mat_VarRead", a.read) && bind(handle, "Mat_VarFree", a.free) &&
                   bind(handle, "Mat_LogInitFunc", a.log_init_func);
  if (!all) l.problem = ROTAVG_MATIO_SONAME " lacks functions rotavg needs";
  return l;  // the library stays loaded for the life of the process
}

}  // namespace

const MatioLibrary& matio_library(const std::string& file) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (!loaded.problem.empty()) throw InputError(file, 0, 0, loaded.problem);
  return loaded.api;
}

}  // namespace rotavg::io::detail
