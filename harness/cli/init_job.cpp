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
  InitAnswer answer;
  answer.programs = int(init.found.programs.size());
  answer.stages = int(init.found.stages);
  answer.verified = int(verified);
  answer.guessed = int(steps.size()) - answer.verified;
  answer.listing = init.listing;
  answer.manifest = init.manifest;
  if (!init.found.programs.empty() && !made.renderer) answer.warning = "no GL renderer (" + made.error + "): every step is a guess";
  r.answer = answer;
  return r;
}


}  // namespace phongcheck
