#include "harness/cli/init_job.h"

#include "harness/cli/command_support.h"
#include "harness/init/init_project.h"

#include <algorithm>

namespace phongcheck {

JobResult discoverInWorker(const std::filesystem::path& target, const std::filesystem::path& folder, const Suite& suite,
                           const FaultInjection& fault) {
  injectFaultFor(fault, "init");
  auto validator = makeGlslangValidator();
  // Drawing decides what each program serves; without a renderer every step is a guess.
  RendererOrError made;
  const InitOutcome init = initProject(target, folder, suite, *validator, [&] {
    made = makeRenderer({});
    return made.renderer.get();
  });
  const auto& steps = init.mapping.steps;
  const auto verified = std::count_if(steps.begin(), steps.end(), [](const MappedStep& m) { return m.verified; });
  JobResult r;
  r.step.id = "init";
  r.step.status = Status::Pass;  // read to the end: what was found is in `answer`
  r.answer = {{"programs", init.found.programs.size()}, {"stages", init.found.stages}, {"listing", init.listing},
             {"verified", verified}, {"guessed", std::ptrdiff_t(steps.size()) - verified}};
  if (!init.found.programs.empty() && !made.renderer) r.answer["warning"] = "no GL renderer (" + made.error + "): every step is a guess";
  if (!init.manifest.empty()) r.answer["manifest"] = init.manifest;
  return r;
}


}  // namespace phongcheck
