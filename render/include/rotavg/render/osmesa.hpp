// The OSMesa backend lives in its own library, rotavg_render_osmesa, linked
// only into headless programs (`rotavg`, tests): it redirects GLEW's
// glXGetProcAddressARB to OSMesaGetProcAddress while an OSMesa context is
// current, which must never happen in the GUI's process (real GLX).
#pragma once

namespace rotavg::render {

// Registers the OSMesa context factory with rotavg::render (idempotent).
// Throws std::runtime_error when the process's symbol order would route GL
// calls past OSMesa (link rotavg::render_osmesa before VTK).
void install_osmesa_backend();

}  // namespace rotavg::render
