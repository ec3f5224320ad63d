#include "harness/render/osmesa_renderer.h"
#include "harness/render/renderer.h"

namespace phongcheck {

RendererOrError makeRenderer(const RendererOptions& options) { return makeOsmesaRenderer(options); }

std::string preloadRenderer() { return {}; }  // linked in: nothing to load

}  // namespace phongcheck
