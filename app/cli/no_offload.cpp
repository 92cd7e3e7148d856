// Statically linked `rotavg` (app/CMakeLists.txt) has no dynamic loader:
// libgomp's offload-plugin loader, its only caller of dlopen, is linked to this
// instead (-Wl,--wrap=dlopen) and finds no plugin. It runs only for `omp
// target` regions, of which rotavg has none.
extern "C" void* __wrap_dlopen(const char*, int) { return nullptr; }
