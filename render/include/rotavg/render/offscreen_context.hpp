// Hook between rotavg::render and a backend library that can make an
// off-screen GL context current without a window system (OSMesa).
#pragma once

#include <memory>

namespace rotavg::render {

// A GL context of the given size, current while the object lives.
class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
};

using OffscreenContextFactory = std::unique_ptr<OffscreenContext> (*)(int width, int height);

void set_offscreen_context_factory(OffscreenContextFactory factory);
OffscreenContextFactory offscreen_context_factory();  // null when none installed

}  // namespace rotavg::render
