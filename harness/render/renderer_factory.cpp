#include "harness/render/osmesa_renderer.h"
#include "harness/render/renderer.h"

namespace phongcheck {

RendererOrError makeRenderer(const RendererOptions& options) { return makeOsmesaRenderer(options); }

}  // namespace phongcheck
