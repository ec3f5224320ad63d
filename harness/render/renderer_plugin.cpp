#include "harness/render/renderer_plugin.h"

#include "harness/render/osmesa_renderer.h"

extern "C" void phongcheck_make_renderer(const phongcheck::RendererOptions* options, phongcheck::RendererOrError* out) {
  *out = phongcheck::makeOsmesaRenderer(*options);
}
