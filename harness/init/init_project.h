// `phongcheck init` in one call, as the command's worker and the
// init-projects test both run it: discovery, the mapping by rendering
// (init/step_mapping.h), the listing and the manifest. Every validation is
// remembered: a program is validated once, not at every step it is tried.
#pragma once

#include "harness/init/discover.h"
#include "harness/init/step_mapping.h"
#include "harness/render/renderer.h"
#include "harness/suite/suite.h"
#include "harness/validate/validator.h"

#include <filesystem>
#include <functional>
#include <string>

namespace phongcheck {

struct InitOutcome {
  Discovery found;
  StepMapping mapping;
  std::string listing;   // what the terminal shows
  std::string manifest;  // empty when no program was found
};

// Asked only once a program is found (a GL context costs start-up); null: no renderer.
using RendererWhenNeeded = std::function<Renderer*()>;

[[nodiscard]] InitOutcome initProject(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder, const Suite& suite,
                                      Validator& validator, const RendererWhenNeeded& renderer);

}  // namespace phongcheck
