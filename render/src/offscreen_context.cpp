// The installed off-screen context factory (set by rotavg_render_osmesa).
#include "rotavg/render/offscreen_context.hpp"

#include <atomic>

namespace rotavg::render {

namespace {
std::atomic<OffscreenContextFactory> g_factory{nullptr};
}

void set_offscreen_context_factory(OffscreenContextFactory factory) { g_factory = factory; }
OffscreenContextFactory offscreen_context_factory() { return g_factory; }

}  // namespace rotavg::render
