// Error against run time (`phongcheck study`): one scene of the lecture
// (Se = 20, Ks = Is = 0.9) drawn by each shading model's bundled shaders
// over a sweep of sphere tessellations and image sizes. Error is against
// the exact analytic sphere lit with the same model's formula per pixel
// (reference/analytic_sphere.h): RMSE and max over the canvas values of the
// pixels covered in both. Run time is the median warm draw; compile and the
// first draw (LLVM's JIT) are kept apart.
#pragma once

#include "harness/pipeline/check_step.h"

#include <string>
#include <vector>

namespace phongcheck {

struct StudyModel {
  std::string name;        // "Gouraud", "Phong", "Blinn-Phong"
  const StepSpec* step = nullptr;  // its model, bundled shaders and bindings
  CheckOptions options;
};

struct StudySweep {
  std::vector<std::pair<int, int>> tessellations;  // slices × stacks
  std::vector<int> imageSizes;                     // square images
  int warmDraws = 15;
  SceneSpec scene;  // lights, material, camera; tessellation and size are swept
};

struct StudyPoint {
  std::string model;
  int slices = 0, stacks = 0, triangles = 0, size = 0;
  double compileMs = 0.0, firstDrawMs = 0.0, drawMsMedian = 0.0;
  double rmse = 0.0, maxError = 0.0;
  int pixels = 0;  // covered in both
  std::string error;  // this point could not be measured
};

// The sweep's default: tessellation 8×4 to 256×128 doubling; 128², 256², 512².
[[nodiscard]] StudySweep defaultSweep(const SceneSpec& scene);

// Runs where GL may run (a worker): every model at every point of the sweep.
[[nodiscard]] std::vector<StudyPoint> measureSweep(const std::vector<StudyModel>& models, const StudySweep& sweep,
                                                   Validator& validator, Renderer& renderer);

}  // namespace phongcheck
