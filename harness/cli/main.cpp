// The `phongcheck` command: argument parsing only; the work is in commands.cpp.
#include "harness/cli/command_support.h"
#include "harness/cli/commands.h"
#include "harness/core/clean_text.h"
#include "harness/core/resident_memory.h"
#include "harness/core/status.h"
#include "harness/core/terminal.h"
#include "harness/core/version.h"
#include "harness/serve/command_server.h"
#include "harness/serve/server_client.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <optional>
#include <iostream>
#include <thread>

namespace {

// The streams' own buffers, under the cleaners main() puts in front of them.
std::streambuf* rawOut = nullptr;
std::streambuf* rawErr = nullptr;

int runCommandLine(int argc, char** argv);

// A number of seconds: finite and in [min, max]. (CLI::Range lets NaN
// through: every comparison with NaN is false.)
CLI::Validator secondsIn(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || v < min || v > max)
          return fmt::format("must be a number of seconds from {:g} to {:g}, not '{}'", min, max, text);
        return {};
      },
      fmt::format("SECONDS in [{:g}, {:g}]", min, max));
}

// Address space in MiB: at most 1 TiB, so that MiB << 20 cannot wrap.
constexpr std::size_t kMaxMemoryLimitMiB = std::size_t(1) << 20;

// --fault-inject KIND:STEP, for the tests that prove how each failure is
// handled (worker_pool.h); hidden from --help.
void addFaultInjection(CLI::App& app, phongcheck::FaultInjection& fault) {
  app.add_option_function<std::string>("--fault-inject", [&fault](const std::string& spec) { fault = *phongcheck::parseFaultInjection(spec); })
      ->check([](const std::string& spec) {
        return phongcheck::parseFaultInjection(spec) ? std::string() : "--fault-inject takes KIND:STEP, KIND one of crash, abort, oom, hang, upload";
      })
      ->group("");
}

void addCommon(CLI::App& app, phongcheck::CommonOptions& common) {
  app.add_option("--suite", common.suiteFile, "the ladder to check against (default: the bundled shaders/ladder.toml)");
  app.add_option("--json", common.jsonFile, "write the JSON report to this file (whole or not at all)");
  app.add_flag("--strict", common.strict, "compare at float precision instead of canvas (8-bit) precision");
  app.add_option("--junit", common.junitFile, "write a JUnit XML report to this file (whole or not at all)");
  app.add_option("--html", common.htmlFile,
                 "write an HTML report to this file: images, findings and the source side by side (whole or not at all)");
  app.add_option("--gradescope", common.gradescopeFile,
                 "write Gradescope's autograder results.json here (a test per step, 1 point each)");
  app.add_option("--codequality", common.codeQualityFile, "write GitLab's code-quality JSON here: diagnostics and findings at their lines");
  app.add_option("--annotations", common.annotations, "github: print GitHub Actions annotations and append a job summary (the default when GITHUB_ACTIONS=true); none")
      ->check(CLI::IsMember({"github", "none"}));
  app.add_option("--artifacts", common.artifactsDirectory,
                 "for each failing scene, write the rendered and expected images and an error map (PNG) here");
  app.add_option("--timeout", common.timeoutSeconds, "seconds one step may take before it is stopped as `timeout`")
      ->check(secondsIn(0.1, 3600.0));
  app.add_option("--diagnosis-timeout", common.diagnosisSeconds,
                 "seconds the diagnosis of a failing step may take after its verdict; past it the verdict stands, cut short")
      ->check(secondsIn(0.1, 3600.0));
  app.add_option("--memory-limit", common.memoryLimitMiB, "MiB of address space each worker may use (0: no limit)")
      ->check(CLI::Range(std::size_t(0), kMaxMemoryLimitMiB));
  app.add_option("--jobs", common.jobs, "worker processes (default: one per core)")->check(CLI::Range(1, 64));
  addFaultInjection(app, common.fault);
}

// What the page compiles a pair for: the context, its extensions, raised
// device limits (check, and watch with --step).
void addPageOptions(CLI::App& app, phongcheck::WebglTarget& webgl, std::vector<std::string>& limits, const std::string& only) {
  app.add_option("--webgl", webgl.webgl, "1 (default) or 2: the page's context; GLSL ES 3.00 needs a WebGL 2 one" + only)
      ->check(CLI::IsMember({1, 2}));
  app.add_option("--extension", webgl.extensions, "an extension the page enables (OES_standard_derivatives, …)" + only)
      ->take_all()
      ->allow_extra_args(false)
      ->check(CLI::IsMember(phongcheck::shaderExtensionNames()));
  app.add_option("--limit", limits, "KEY=N: a device limit the course's machines have (max_fragment_uniform_vectors=64, …)" + only)
      ->allow_extra_args(false);  // one value each time (it repeats), so the shaders after it stay positional
}

int dispatch(int argc, char** argv) {
  CLI::App app{"phongcheck: checks WebGL Phong-lighting shaders step by step against a CPU reference"};
  app.set_version_flag("--version", phongcheck::kVersion);
  app.require_subcommand(1);

  phongcheck::CheckCommand check;
  auto* checkApp = app.add_subcommand("check", "check one shader pair against one step");
  checkApp->add_option("--step", check.step, "step id (see `phongcheck steps`)")->required();
  checkApp->add_option("VERT", check.vertexFile, "vertex shader file")->required();
  checkApp->add_option("FRAG", check.fragmentFile, "fragment shader file")->required();
  // Each of these takes one value each time (they repeat), so the shaders after them stay positional.
  checkApp->add_option("--bind", check.binds, "NAME=QUANTITY: what the shader's input NAME receives")
      ->take_all()
      ->allow_extra_args(false);
  checkApp->add_option("--set", check.sets, "NAME=VALUE[,VALUE…]: a constant uniform")->take_all()->allow_extra_args(false);
  addPageOptions(*checkApp, check.webgl, check.limits, "");
  checkApp->add_option("--points", check.common.pointsFile, "a course file: [points] per step for --gradescope (default 1), partial_credit");
  addCommon(*checkApp, check.common);

  phongcheck::RunCommand run;
  auto* runApp = app.add_subcommand("run", "check a submission (or, with none, the bundled shaders) step by step");
  runApp->add_option("SUBMISSION", run.submission, "a folder holding phongcheck.toml, or the manifest itself");
  runApp->add_option("--steps", run.steps, "only these steps, comma-separated");
  runApp->add_option("--require", run.require,
                     "STEPS|all: a listed step the manifest does not map is `invalid` instead of left out (a course's CI gate)");
  runApp->add_option("--points", run.common.pointsFile, "a course file: [points] per step for --gradescope (default 1), partial_credit");
  addCommon(*runApp, run.common);

  phongcheck::StressCommand stress;
  auto* stressApp = app.add_subcommand("stress", "run the stress catalogue of extreme scenes (bundled shaders, or a submission's)");
  stressApp->add_option("SUBMISSION", stress.submission, "a folder holding phongcheck.toml, or the manifest itself");
  stressApp->add_option("--catalogue", stress.catalogue, "the stress catalogue (default: stress.toml beside the suite)");
  addCommon(*stressApp, stress.common);

  phongcheck::VersionsCommand versions;
  auto* versionsApp = app.add_subcommand("versions", "run the ladder on each saved version (ver027/ ver028BAD/ …): which version broke which step, and the lines that changed");
  versionsApp->add_option("DIR", versions.folders, "a folder per version, each with its phongcheck.toml (taken in natural order)");
  versionsApp->add_option("--git", versions.gitRange, "REV-RANGE: the versions are the commits of this range (oldest first) of the submission DIR (default .)");
  versionsApp->add_option("--steps", versions.steps, "only these steps, comma-separated");
  addCommon(*versionsApp, versions.common);
  versionsApp->remove_option(versionsApp->get_option("--junit"));
  for (const char* notHere : {"--gradescope", "--codequality", "--annotations"}) versionsApp->remove_option(versionsApp->get_option(notHere));

  phongcheck::WatchCommand watch;
  std::vector<std::string> watchTargets;
  auto* watchApp = app.add_subcommand("watch", "check again on every save: a submission, or --step ID VERT FRAG; Ctrl-C stops");
  watchApp->add_option("TARGET", watchTargets, "a submission folder (or its manifest), or with --step the vertex and fragment files");
  watchApp->add_option("--step", watch.step, "watch one shader pair against this step");
  watchApp->add_option("--bind", watch.binds, "NAME=QUANTITY (with --step)")->take_all()->allow_extra_args(false);
  watchApp->add_option("--set", watch.sets, "NAME=VALUE[,VALUE…] (with --step)")->take_all()->allow_extra_args(false);
  addPageOptions(*watchApp, watch.webgl, watch.limits, " (with --step)");
  addCommon(*watchApp, watch.common);
  watchApp->remove_option(watchApp->get_option("--junit"));
  watchApp->remove_option(watchApp->get_option("--json"));
  for (const char* notHere : {"--gradescope", "--codequality", "--annotations"}) watchApp->remove_option(watchApp->get_option(notHere));

  phongcheck::GradeCommand grade;
  auto* gradeApp = app.add_subcommand("grade", "grade a class: every subfolder a submission; class.csv, class.html and a report each");
  gradeApp->add_option("CLASS", grade.classFolder, "a folder with a subfolder per submission")->required();
  gradeApp->add_option("--out", grade.outFolder, "where class.csv, class.json, class.html, submissions/NAME/ and the cache go")->required();
  gradeApp->add_option("--points", grade.common.pointsFile, "a course file: [points] per step (default 1 each), partial_credit");
  gradeApp->add_option("--shard", grade.shard, "K/N: grade only every N-th submission from the K-th (a CI matrix job); `merge` joins them");
  gradeApp->add_option("--steps", grade.steps, "only these steps, comma-separated");
  gradeApp->add_flag("--fresh", grade.fresh, "check every program again instead of taking results from the cache");
  addCommon(*gradeApp, grade.common);
  for (const char* notHere : {"--json", "--junit", "--html", "--gradescope", "--artifacts", "--codequality", "--annotations"})
    gradeApp->remove_option(gradeApp->get_option(notHere));

  phongcheck::MergeCommand merge;
  auto* mergeApp = app.add_subcommand("merge", "join the outputs of `grade --shard K/N` into one class output");
  mergeApp->add_option("SHARD", merge.shardFolders, "the shards' --out folders")->required();
  mergeApp->add_option("--out", merge.outFolder, "where the joined class files and reports go")->required();

  phongcheck::StudyCommand study;
  auto* studyApp = app.add_subcommand("study", "error against run time: Gouraud, Phong, Blinn-Phong over tessellation and image size");
  studyApp->add_option("--out", study.outDirectory, "where study.csv, study.json and study.svg go (default: ./study)");
  studyApp->add_flag("--quick", study.quick, "a small sweep: 8×4 to 64×32, 96×96 px, 3 warm draws");
  studyApp->add_option("--suite", study.common.suiteFile, "the ladder whose bundled shaders are drawn");

  std::string stepsSuite;
  bool quantities = false;
  auto* stepsApp = app.add_subcommand("steps", "list the ladder: what each step asks for, its inputs and scenes");
  stepsApp->add_option("--suite", stepsSuite, "the ladder file");
  stepsApp->add_flag("--quantities", quantities, "list the semantic quantities a binding can name");

  phongcheck::ProbeCommand probe;
  auto* probeApp = app.add_subcommand("probe", "the printf GLSL lacks: show an expression's value at a pixel beside the reference's");
  probeApp->add_option("--step", probe.check.step, "step id (its scene and bindings)")->required();
  probeApp->add_option("VERT", probe.check.vertexFile, "vertex shader (file or ProjC.js:NAME)")->required();
  probeApp->add_option("FRAG", probe.check.fragmentFile, "fragment shader")->required();
  probeApp->add_option("--expr", probe.expression, "a variable, varying, uniform or expression, e.g. 'dot(N, L)'")->required();
  probeApp->add_option("--at", probe.afterLine, "probe just after this line of main() or of a helper function (default: at the end of main)");
  probeApp->add_option("--stage", probe.stage, "vertex or fragment (default: fragment if valid there)");
  probeApp->add_option("--pixel", probe.pixel, "X,Y in image coordinates (default: the centre)");
  probeApp->add_option("--region", probe.region, "X,Y,W,H: every pixel of a region; writes an EXR value image and a heat map");
  probeApp->add_flag("--all", probe.all, "every pixel of the image; writes an EXR value image and a heat map");
  probeApp->add_option("--artifacts", probe.check.common.artifactsDirectory, "where --region/--all write their images (default: .)");
  probeApp->add_option("--scene", probe.scene, "the step's scene (default: its first)");
  probeApp->add_option("--bind", probe.check.binds, "NAME=QUANTITY")->take_all()->allow_extra_args(false);
  probeApp->add_option("--set", probe.check.sets, "NAME=VALUE[,VALUE…]")->take_all()->allow_extra_args(false);
  probeApp->add_option("--suite", probe.check.common.suiteFile, "the ladder");
  probeApp->add_option("--json", probe.check.common.jsonFile, "write the values and the reference's as JSON");
  probeApp->add_option("--timeout", probe.check.common.timeoutSeconds, "seconds the probe may take")->check(secondsIn(0.1, 3600.0));

  phongcheck::InitCommand init;
  auto* initApp = app.add_subcommand("init", "find the shader programs in a folder or file and write a starting phongcheck.toml");
  initApp->add_option("DIR-OR-FILE", init.target, "a submission folder, or one .js/.html/.vert file")->required();
  initApp->add_option("--suite", init.suiteFile, "the ladder to match against");
  initApp->add_flag("--force", init.force, "write over an existing phongcheck.toml");
  initApp->add_option("--timeout", init.timeoutSeconds, "seconds reading the submission may take")->check(secondsIn(0.1, 3600.0));
  addFaultInjection(*initApp, init.fault);
  initApp->add_option("--memory-limit", init.memoryLimitMiB, "MiB of address space the reading worker may use (0: no limit)")
      ->check(CLI::Range(std::size_t(0), kMaxMemoryLimitMiB));

  double serveIdle = 1800.0;
  auto* serveApp = app.add_subcommand("serve", "stay resident with the renderer loaded, so that check, run and the rest need not load it while it runs");
  serveApp->add_option("--idle", serveIdle, "seconds without a command before it stops (default 1800)")->check(secondsIn(0.1, 86400.0));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : int(phongcheck::ExitCode::BadUsage);
  }
  phongcheck::CommonOptions* common = *checkApp ? &check.common : *runApp ? &run.common : *stressApp ? &stress.common
                                            : *probeApp ? &probe.check.common : *versionsApp ? &versions.common : *watchApp ? &watch.common : nullptr;
  if (common)
    if (auto refused = phongcheck::prepareOutputs(*common)) return *refused;
  if (common) common->keepSources = !common->htmlFile.empty();  // the page shows the checked source
  std::optional<phongcheck::TemporaryFolder> htmlImages;  // removed when the command ends
  if (common && !common->htmlFile.empty() && common->artifactsDirectory.empty() && !*versionsApp) {  // versions' page has no images
    htmlImages.emplace("phongcheck-html-");
    if (!htmlImages->error().empty()) {
      std::cerr << "phongcheck: error: --html: " << htmlImages->error() << "\n";
      return int(phongcheck::ExitCode::InternalError);
    }
    common->artifactsDirectory = htmlImages->path();
    common->artifactsTemporary = true;
  }
  try {
    if (*checkApp) return phongcheck::runCheck(check);
    if (*runApp) return phongcheck::runRun(run);
    if (*stressApp) return phongcheck::runStress(stress);
    if (*studyApp) return phongcheck::runStudy(study);
    if (*stepsApp) return phongcheck::runSteps(stepsSuite, quantities);
    if (*probeApp) return phongcheck::runProbe(probe);
    if (*initApp) return phongcheck::runInit(init);
    if (*versionsApp) return phongcheck::runVersions(versions);
    if (*gradeApp) return phongcheck::runGrade(grade);
    if (*mergeApp) return phongcheck::runMerge(merge);
    if (*serveApp) {
      const auto prepare = [] {  // what every served command's workers would otherwise each make
        phongcheck::makeValidatorBuiltInsNow();
        // The bundled ladder's images; a suite that cannot be read here is one its commands will report.
        const phongcheck::SuiteOrError loaded = phongcheck::loadSuite(phongcheck::defaultSuitePath());
        if (loaded.errors.empty()) phongcheck::computeServedReferences(loaded.suite, std::thread::hardware_concurrency());
      };
      return phongcheck::runServe({serveIdle, prepare}, [](int childArgc, char** childArgv) {
        std::cout.rdbuf(rawOut);  // the child cleans its output as any command does
        std::cerr.rdbuf(rawErr);
        return runCommandLine(childArgc, childArgv);
      });
    }
    if (*watchApp) {
      if (watch.step.empty() && watchTargets.size() == 1) watch.submission = watchTargets[0];
      else if (!watch.step.empty() && watchTargets.size() == 2) watch.vertexFile = watchTargets[0], watch.fragmentFile = watchTargets[1];
      else return phongcheck::usageError("watch takes a submission folder, or --step ID with the vertex and fragment files");
      if (watch.step.empty() && (!watch.binds.empty() || !watch.sets.empty() || !watch.limits.empty() ||
                                 !watch.webgl.extensions.empty() || watch.webgl.webgl != phongcheck::WebglTarget{}.webgl))
        return phongcheck::usageError("--bind, --set, --webgl, --extension and --limit go with --step; a submission says them in its "
                                      "phongcheck.toml ([bind], [set], [webgl])");
      return phongcheck::runWatch(watch);
    }
  } catch (const std::exception& e) {
    std::cerr << "phongcheck: internal error: " << e.what() << "\n";
    return int(phongcheck::ExitCode::InternalError);
  }
  return int(phongcheck::ExitCode::BadUsage);
}

// The command line as this process runs it.
int runCommandLine(int argc, char** argv) {
  // Everything printed is cleaned (harness/core/clean_text.h): a shader's
  // bytes never reach the terminal raw.
  rawOut = std::cout.rdbuf();
  rawErr = std::cerr.rdbuf();
  int code = 0;
  {
    phongcheck::CleaningStreambuf cleanOut(rawOut), cleanErr(rawErr);
    std::cout.rdbuf(&cleanOut);
    std::cerr.rdbuf(&cleanErr);
    if (phongcheck::wantsColour(STDOUT_FILENO)) phongcheck::enableColour(std::cout, STDOUT_FILENO);
    if (phongcheck::wantsColour(STDERR_FILENO)) phongcheck::enableColour(std::cerr, STDERR_FILENO);
    code = dispatch(argc, argv);
    std::cout.flush();
    std::cerr.flush();
    std::cout.rdbuf(rawOut);  // before the cleaners go: the streams outlive main()
    std::cerr.rdbuf(rawErr);
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  phongcheck::keepLargeBlocksInTheHeap();
  if (const auto served = phongcheck::runThroughServer(argc, argv)) return *served;
  return runCommandLine(argc, argv);
}
