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

}  // namespace phongcheck
