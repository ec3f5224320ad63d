// The OSMesa backend (Mesa's llvmpipe, off-screen). Only renderer_factory.cpp
// includes this.
#pragma once

#include "harness/render/renderer.h"

namespace phongcheck {

[[nodiscard]] RendererOrError makeOsmesaRenderer(const RendererOptions& options);

}  // namespace phongcheck
