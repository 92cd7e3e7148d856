// Internals of the vector export, for tests. Internal to rotavg::render.
#pragma once

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render::detail {

// The raster that a vector figure carries under its paths and text (GL2PS's
// background pass): everything the export cannot draw as vectors.
Image render_export_background(const Scene& scene, int width, int height,
                               Backend backend = Backend::osmesa);

}  // namespace rotavg::render::detail
