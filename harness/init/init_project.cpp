#include "harness/init/init_project.h"

#include "harness/init/manifest_text.h"
#include "harness/init/webgl_version.h"
#include "harness/validate/remembering_validator.h"

#include <algorithm>
#include <string>

namespace phongcheck {
namespace {

// What init defines a page macro as (NUM_POINT_LIGHTS): the most lights a
// scene of the ladder has, so that no scene has a light the shader lacks.
MacroChoice macroChoice(const Suite& suite) {
  std::size_t most = 1;
  for (const auto& step : suite.steps)
    for (const auto& scene : step.scenes) most = std::max(most, scene.scene.lights.size());
  return {std::to_string(most), "the most lights a ladder scene has"};
}

}  // namespace

InitOutcome initProject(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder, const Suite& suite,
                        Validator& validator, const RendererWhenNeeded& renderer) {
  ContextOfTheShaders forTheirContext(validator);
  RememberingValidator remembered(forTheirContext);
  InitOutcome out;
  out.found = discoverPrograms(folderOrFile, folder, remembered, macroChoice(suite));
  out.mapping = mapSteps(out.found, suite, remembered, out.found.programs.empty() ? nullptr : renderer());
  out.listing = initListing(out.found, out.mapping);
  if (!out.found.programs.empty()) out.manifest = manifestText(out.found, out.mapping, suite, remembered);
  return out;
}

}  // namespace phongcheck
