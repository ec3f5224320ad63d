#include "harness/pipeline/step_result.h"

namespace phongcheck {

Status worstOf(const std::vector<SceneResult>& scenes) {
  Status s = Status::Skipped;
  for (const auto& scene : scenes) s = worse(s, scene.status);
  return s;
}

Status worstOf(const std::vector<StepResult>& steps) {
  Status s = Status::Pass;
  for (const auto& step : steps) s = worse(s, step.status);
  return s;
}

}  // namespace phongcheck
