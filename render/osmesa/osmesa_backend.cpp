// OSMesa backend for headless processes. Debian's VTK is built for X only and
// its GLEW resolves GL functions through glXGetProcAddressARB and insists on a
// GLX display. While an OSMesa context is current, these definitions (which
// come before libGL's in the lookup order) answer from OSMesa instead; with no
// OSMesa context current they forward to the real GLX, so the x11 backend keeps
// working in the same process. Never link this into the GUI.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotavg/render/offscreen_context.hpp"
#include "rotavg/render/osmesa.hpp"

namespace {

using Proc = void (*)();

template <class F>
F next_symbol(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

// GLEW only checks that a current display exists; it is never dereferenced
// by our definitions below.
void* fake_current_display() {
  static int display;
  return &display;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) Proc glXGetProcAddressARB(const unsigned char* name) {
  if (!OSMesaGetCurrentContext()) {
    static const auto real = next_symbol<Proc (*)(const unsigned char*)>("glXGetProcAddressARB");
    return real ? real(name) : nullptr;
  }
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<Proc>(&fake_current_display);
  return reinterpret_cast<Proc>(OSMesaGetProcAddress(n));
}

__attribute__((visibility("default"))) int glXQueryVersion(void* display, int* major, int* minor) {
  if (!OSMesaGetCurrentContext()) {
    static const auto real = next_symbol<int (*)(void*, int*, int*)>("glXQueryVersion");
    return real ? real(display, major, minor) : 0;
  }
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void* display, int name) {
  if (!OSMesaGetCurrentContext()) {
    static const auto real = next_symbol<const char* (*)(void*, int)>("glXGetClientString");
    return real ? real(display, name) : nullptr;
  }
  return "";
}

}  // extern "C"

namespace rotavg::render {

namespace {

class OsmesaContext : public OffscreenContext {
 public:
  OsmesaContext(int width, int height) : buffer_(std::size_t(width) * height * 4) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              2,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("osmesa: cannot create an OpenGL 3.2 core context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("osmesa: cannot make the context current at " +
                               std::to_string(width) + "x" + std::to_string(height));
    }
  }
  ~OsmesaContext() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_ = nullptr;
};

std::unique_ptr<OffscreenContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

// GL entry points called directly by VTK must reach OSMesa, and GLEW's lookup
// must reach the definitions above: both depend on link order.
void check_symbol_order() {
  void* self = dlsym(RTLD_DEFAULT, "glXGetProcAddressARB");
  if (self != reinterpret_cast<void*>(&glXGetProcAddressARB))
    throw std::runtime_error(
        "osmesa backend: glXGetProcAddressARB resolves to libGL, not rotavg_render_osmesa "
        "(link rotavg::render_osmesa before VTK)");
  void* osmesa = dlopen("libOSMesa.so.8", RTLD_LAZY | RTLD_NOLOAD);
  if (!osmesa) return;  // another soname: trust the link line
  void* expected = dlsym(osmesa, "glClear");
  dlclose(osmesa);
  if (expected && dlsym(RTLD_DEFAULT, "glClear") != expected)
    throw std::runtime_error(
        "osmesa backend: glClear resolves to libGL/libOpenGL, not libOSMesa (link "
        "rotavg::render_osmesa before VTK)");
}

}  // namespace

void install_osmesa_backend() {
  check_symbol_order();
  set_offscreen_context_factory(&make_osmesa_context);
}

}  // namespace rotavg::render
