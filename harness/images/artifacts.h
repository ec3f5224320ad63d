// For a failing scene: the rendered image, the expected image and an error
// map, as PNG files named after step and scene
// (DIR/STEP--SCENE.actual.png, .expected.png, .error.png).
#pragma once

#include "harness/compare/compare.h"
#include "harness/core/float_image.h"
#include "reference/reference_image.h"

#include <string>
#include <vector>

namespace phongcheck {

struct ArtifactsWritten {
  std::vector<std::string> files;
  std::string error;  // why none or not all were written
};

[[nodiscard]] ArtifactsWritten writeSceneArtifacts(const std::string& directory, const std::string& stepId,
                                                   const std::string& sceneName, const FloatImage& actual,
                                                   const reference::ReferenceImage& expected,
                                                   const Comparison& comparison, double tolerance);

// A probe over a region: its values as float EXR (`stem`.exr) and a heat
// map of |yours − the reference quantity| in units of `tolerance`, NaN
// magenta (`stem`.heat.png). `values` and `reference` hold `channels`
// floats per pixel; an empty `reference` maps |yours| against its largest.
[[nodiscard]] ArtifactsWritten writeProbeImages(const std::string& stem, int width, int height, int channels,
                                                const std::vector<float>& values, const std::vector<float>& reference,
                                                double tolerance);

}  // namespace phongcheck
