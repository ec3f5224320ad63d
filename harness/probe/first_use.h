// First use: does an attribute arrive where the shader first transforms it
// as the harness sent it? Each product of a bound matrix uniform and an
// expression of a bound attribute in the vertex shader (`u_Mvp * a_Position`,
// `u_Model * vec4(a_Normal, 1.0)`, `a_Position * u_Mvp`) is probed and set
// beside the matrix as uploaded times the attribute as interpolated to the
// pixel (w = 1 for a point, 0 for a direction). A product that matches the
// transposed matrix, or a normal given w = 1 (the model matrix's translation
// carried into a direction), is named with what to write instead.
#pragma once

#include "harness/bind/binding_plan.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"
#include "reference/mesh.h"
#include "reference/raster.h"

#include <string>
#include <vector>

namespace phongcheck {

// Sentences, one per product that differs; leaves another program current
// in `renderer`: recompile before drawing on. (x, y) is a covered pixel.
[[nodiscard]] std::vector<std::string> firstUseProblems(const SceneSpec& spec, const ShaderPair& shaders, const BindingPlan& plan,
                                                        const reference::Mesh& mesh, const reference::Raster& raster, int x, int y,
                                                        Validator& validator, Renderer& renderer);

}  // namespace phongcheck
