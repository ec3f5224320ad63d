#include "harness/init/init_project.h"

#include "harness/init/manifest_text.h"
#include "harness/validate/remembering_validator.h"

namespace phongcheck {

InitOutcome initProject(const std::filesystem::path& folderOrFile, const std::filesystem::path& folder, const Suite& suite,
                        Validator& validator, const RendererWhenNeeded& renderer) {
  RememberingValidator remembered(validator);
  InitOutcome out;
  out.found = discoverPrograms(folderOrFile, folder, remembered);
  out.mapping = mapSteps(out.found, suite, remembered, out.found.programs.empty() ? nullptr : renderer());
  out.listing = initListing(out.found, out.mapping);
  if (!out.found.programs.empty()) out.manifest = manifestText(out.found, out.mapping, suite, remembered);
  return out;
}

}  // namespace phongcheck
