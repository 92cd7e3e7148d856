// Internal to rotavg::render.
#pragma once

namespace rotavg::render::detail {

// True when XOpenDisplay(DISPLAY) succeeds (asked once per DISPLAY value).
// VTK's X window aborts the process when it cannot connect, so the x11
// backend asks first.
bool x11_display_opens();

}  // namespace rotavg::render::detail
