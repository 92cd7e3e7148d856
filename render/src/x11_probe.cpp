// Whether an X server answers at DISPLAY. On its own: Xlib's macros (Status,
// None, Bool, ...) stay out of the VTK sources.
#include "x11_probe.hpp"

#include <X11/Xlib.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace rotavg::render::detail {

bool x11_display_opens() {
  // Once per DISPLAY value and process, and the connection is kept open: an
  // X server resets when its last client goes, so closing it here (when VTK
  // has no connection yet) made VTK's own XOpenDisplay fail now and then
  // under Xvfb, and VTK then aborts.
  static std::mutex mutex;
  static std::string answered;  // the DISPLAY that opened
  const char* name = std::getenv("DISPLAY");
  const std::string current = name ? name : "";
  const std::lock_guard<std::mutex> lock(mutex);
  if (!answered.empty() && answered == current) return true;
  static std::vector<Display*> kept;  // reachable: not a leak for LSan
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  kept.push_back(display);
  answered = current;
  return true;
}

}  // namespace rotavg::render::detail
