// Whether an X server answers at DISPLAY. On its own: Xlib's macros (Status,
// None, Bool, ...) stay out of the VTK sources.
#include "x11_probe.hpp"

#include <X11/Xlib.h>

namespace rotavg::render::detail {

bool x11_display_opens() {
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

}  // namespace rotavg::render::detail
