// libphongcheck_render.so, the renderer as a plug-in: the one target that
// links libOSMesa (and through it libLLVM, ~85 ms to load). The phongcheck
// executable loads it with dlopen in the worker that first draws, so the
// parent, which never draws, starts without it (renderer_loader.cpp).
// Tests and benchmarks that draw in process link the renderer directly.
#pragma once

#include "harness/render/renderer.h"

extern "C" {
// Its one entry: makeRenderer() of renderer.h, run inside the plug-in.
void phongcheck_make_renderer(const phongcheck::RendererOptions* options, phongcheck::RendererOrError* out);
}
