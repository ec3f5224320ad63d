#include "harness/pipeline/check_step.h"

#include "harness/bind/delivery.h"
#include "harness/diagnose/term_fit.h"
#include "harness/diagnose/undefined_ops.h"
#include "harness/pipeline/arrival.h"
#include "harness/pipeline/reference_prefetch.h"
#include "harness/probe/divergence.h"
#include "harness/probe/first_use.h"
#include "harness/probe/nan_source.h"
#include "harness/probe/upload_check.h"
#include "harness/images/artifacts.h"
#include "harness/validate/info_log.h"
#include "reference/mesh.h"
#include "reference/catalogue.h"
#include "reference/reference_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

namespace phongcheck {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

std::string formatRgb(const std::array<double, 3>& c) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << "(" << c[0] << ", " << c[1] << ", " << c[2] << ")";
  return out.str();
}

// What identifies a reading across scenes: its kind and subject ("term-fit/missing:specular[0]").
std::string readingKey(std::string_view kind, std::string_view subject) { return std::string(kind) + "/" + std::string(subject); }

// A wrong model is named when it explains the image at least this many times
// better (in failing pixels) than the lecture's model, or passes outright.
constexpr int kDiagnosisMargin = 10;

// Each wrong model is tried as a change of the accepted variant the image
// is closest to (`matched`: a normal left unnormalised at the vertex is
// accepted, and the student's mistake sits on top of it) and of the
// lecture's model; the better of the two speaks for it.
std::optional<Finding> wrongModelFinding(const FloatImage& image, const reference::Scene& scene, const reference::Mesh& mesh,
                                         const StepSpec& step, const reference::ShadingModel& matched, const SceneSpec& spec,
                                         const CompareSettings& settings, int correctFailing, std::map<std::string, double>* shares) {
  const reference::StepTraits traits = step.traits();
  const reference::ModelChange* bestChange = nullptr;
  int bestFailing = correctFailing;
  std::vector<const reference::ShadingModel*> bases{&matched};
  if (!(matched == step.model)) bases.push_back(&step.model);
  for (const auto& change : reference::wrongModels()) {
    int fewest = -1;
    for (const auto* base : bases) {
      if (!change.appliesTo(*base, traits)) continue;
      reference::ShadingModel wrong = *base;
      change.apply(wrong);
      const auto ref = reference::renderReference(scene, mesh, wrong, spec.edgeBandPixels);
      if (!ref.ok()) continue;
      const int failing = compareImages(image, ref, settings).failingPixels;
      if (fewest < 0 || failing < fewest) fewest = failing;
    }
    if (fewest < 0) continue;
    if (shares && correctFailing > 0) (*shares)[readingKey(finding_kind::kWrongModel, change.id)] = double(correctFailing - fewest) / correctFailing;
    if (fewest < bestFailing) {
      bestFailing = fewest;
      bestChange = &change;
    }
  }
  if (!bestChange) return std::nullopt;
  const bool matches = bestFailing <= settings.allowedFailingPixels;
  if (!matches && bestFailing * kDiagnosisMargin > correctFailing) return std::nullopt;
  Finding f{finding_kind::kWrongModel,
            "looks like: " + std::string(bestChange->lecture) + " (wrong model '" + std::string(bestChange->id) + "': " +
                std::to_string(bestFailing) + " pixels off, against " + std::to_string(correctFailing) +
                " for the lecture's model; a hypothesis, the verdict stands)",
            std::string(bestChange->id), Certainty::Likely, spec.name};
  f.pixelsExplained = correctFailing - bestFailing;
  f.pixelsFailing = correctFailing;
  return f;
}

// The light-in-world-space image is also what right eye-space code makes of
// a light bound as the world-space position. Where phongcheck chose that
// binding from a name alone, the claim says so, and how to bind the other
// space: the mistake may be the binding's, not the code's.
void sayTheGuessedBinding(Finding& f, const BindingPlan& plan, const BindingRequest& request) {
  if (f.subject != "light-in-world-space") return;
  for (const auto& b : plan.inputs) {
    if (!b.byName || !b.quantity || b.quantity->kind != QuantityKind::LightPositionWorld) continue;
    const Quantity eye{QuantityKind::LightPositionEye, b.quantity->light};
    f.claim += fmt::format("; or the code is right and `{}` holds the light in eye coordinates: it was bound to {} by its name alone; "
                           "if so, {}",
                           b.variable, quantityName(*b.quantity), bindAdvice(request, b.variable, quantityName(eye)));
  }
}

StepResult invalid(StepResult result, std::string reason) {
  result.status = Status::Invalid;
  result.reason = std::move(reason);
  return result;
}

}  // namespace

BindingRequest bindingRequestFor(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options) {
  return {options.bindings, options.constants, step.required, shaders.vertex.file, options.sharedBindings, options.manifestName};
}

// Mesa's compile of what glslang accepted: report only what Mesa adds.
bool compileInRenderer(const ValidationResult& validated, Renderer& renderer, StepResult& result,
                       std::vector<std::string>* activeAttributes) {
  const CompileResult compiled = renderer.compile(validated.vertex.text, validated.fragment.text);
  result.timings.compileMs = compiled.compileMs;
  if (activeAttributes) *activeAttributes = compiled.activeAttributes;
  std::vector<Diagnostic> mesa = parseMesaLog(compiled.vertexLog, validated.vertex);
  for (auto& d : parseMesaLog(compiled.fragmentLog, validated.fragment)) mesa.push_back(std::move(d));
  for (auto& d : parseMesaLog(compiled.linkLog, validated.fragment)) mesa.push_back(std::move(d));
  if (!compiled.ok && !hasErrors(mesa)) {
    mesa.push_back({validated.fragment.map(1).file, 0, 0, Severity::Error,
                    "Mesa refused the program: " + compiled.linkLog + compiled.vertexLog + compiled.fragmentLog, "mesa"});
  }
  result.diagnostics.insert(result.diagnostics.end(), mesa.begin(), mesa.end());
  return compiled.ok;
}

namespace {

// A finding already made in an earlier scene (same kind, same subject) is not repeated.
void addFinding(StepResult& step, Finding f) {
  for (const auto& g : step.findings)
    if (g.kind == f.kind && g.subject == f.subject) return;
  step.findings.push_back(std::move(f));
}

// The watched program, compiled and current, when both compilers take it
// without a word; else the student's own program is compiled as it is (its
// diagnostics are the ones to show) and the watch is dropped, saying so.
bool watchedProgramCompiles(const WatchedProgram& watch, const ShaderPair& shaders, Validator& validator, Renderer& renderer,
                            StepResult& result, std::vector<std::string>& activeAttributes) {
  const ValidationResult again = validator.validate({{shaders.vertex.file, watch.vertexText}, {shaders.fragment.file, watch.fragmentText},
                                                      withoutLimits(shaders.target)});
  if (!again.ok()) {
    result.warnings.push_back("phongcheck could not watch this program for undefined operations (its rewrite did not validate: " +
                              (again.diagnostics.empty() ? std::string("?") : again.diagnostics.front().message) +
                              "); they were not looked for");
    return false;
  }
  const CompileResult compiled = renderer.compile(watch.vertexText, watch.fragmentText);
  if (!compiled.ok) {
    result.warnings.push_back("phongcheck could not watch this program for undefined operations (Mesa refused its rewrite); they were not looked for");
    return false;
  }
  if (!compiled.vertexLog.empty() || !compiled.fragmentLog.empty() || !compiled.linkLog.empty()) return false;
  result.timings.compileMs = compiled.compileMs;
  activeAttributes = compiled.activeAttributes;
  return true;
}

// A naming convention can tie quantities together (one surface colour for
// Ka and Kd, one light colour for Id and Is). Where a scene sets them apart,
// the shader cannot express it: the scene is skipped, saying why.
// An attribute Mesa's link dropped (a dead `0.0 * a_Color`) ties nothing.
std::string tieConflict(const BindingPlan& plan, const reference::Scene& scene, const std::vector<std::string>& activeAttributes) {
  const auto& m = scene.material;
  const auto* surface = plan.boundTo(QuantityKind::Color);
  const bool surfaceDropped = surface && !activeAttributes.empty() &&
                              std::find(activeAttributes.begin(), activeAttributes.end(), surface->variable) == activeAttributes.end();
  if (surface && !surfaceDropped) {
    for (const auto& l : scene.lights) {
      if (l.ambient != glm::dvec3(0.0) && m.ambient != m.diffuse) {
        return "the shader takes one surface colour (the color attribute) for Ka and Kd, which this scene sets apart";
      }
    }
  }
  if (const auto* colour = plan.boundTo(QuantityKind::LightColor)) {
    const int i = colour->quantity->light;
    if (i < int(scene.lights.size())) {
      const auto& l = scene.lights[std::size_t(i)];
      if (l.specular * m.specular != glm::dvec3(0.0) && l.specular != l.diffuse) {
        return "the shader takes one light colour (" + colour->variable + ") for Id and Is, which this scene sets apart";
      }
    }
  }
  return {};
}

// A pixel where the sphere is, for the self-check and first-use probes: the
// worst failing one if covered, else the first NaN, else any covered pixel.
std::optional<std::pair<int, int>> coveredProbePixel(const Comparison& c, const reference::ReferenceImage& expected) {
  const auto covered = [&](int x, int y) { return expected.raster.at(x, y).triangle >= 0; };
  if (c.worst && c.worst->fails() && covered(c.worst->x, c.worst->y)) return std::pair{c.worst->x, c.worst->y};
  if (c.firstNan && covered(c.firstNan->x, c.firstNan->y)) return std::pair{c.firstNan->x, c.firstNan->y};
  for (int y = expected.raster.height / 2; y < expected.raster.height; ++y)
    for (int x = 0; x < expected.raster.width; ++x)
      if (expected.raster.coverageAt(x, y) == reference::Coverage::Covered) return std::pair{x, y};
  return std::nullopt;
}

// The program the scenes are drawn with: the student's, watched for
// undefined operations (diagnose/undefined_ops.h) where it can be.
struct DrawnProgram {
  const ValidationResult& validated;
  std::optional<WatchedProgram> watch;
  std::vector<std::string> activeAttributes;  // as Mesa's link reports them; empty: not known
  // A probe compiles programs of its own: this one is made current again after.
  void restore(Renderer& renderer) const {
    (void)renderer.compile(watch ? watch->vertexText : validated.vertex.text, watch ? watch->fragmentText : validated.fragment.text);
  }
};

std::string nanSentence(const NanSource& source) {
  return "NaN or Inf first made at " + source.file + ":" + std::to_string(source.line) + " by " + source.operation + ": " + source.why +
         " at " + std::to_string(source.pixels) + " pixels, first (" + std::to_string(source.x) + ", " + std::to_string(source.y) + ")";
}

// An instrumented render found it: proven.
Finding nanFinding(const NanSource& source, const std::string& scene) {
  Finding f{finding_kind::kNanSource, nanSentence(source), source.operation, Certainty::Proven, scene, source.file, source.line,
            source.pixels, source.pixels, {}};
  f.values.push_back({"first_pixel", {double(source.x), double(source.y)}});
  return f;
}

// Where a NaN came from, as a sentence; the drawn program is current again after.
std::string nanSourceSentence(const SceneSpec& spec, const ShaderPair& shaders, const DrawnProgram& program,
                              const BindingPlan& plan, const reference::Mesh& mesh, Validator& validator, Renderer& renderer,
                              int* pixels = nullptr) {
  const auto source = findNanSource(spec, shaders, plan, mesh, validator, renderer);
  program.restore(renderer);
  if (!source) return {};
  if (pixels) *pixels = source->pixels;
  return nanSentence(*source);
}

struct SceneContext {
  const ShaderPair& shaders;
  const ValidationResult& validated;
  const DrawnProgram& program;
  Validator& validator;
  // The NaN search compiles a program per candidate operation; the first
  // scene with NaN names the step's source, later ones do not search again.
  bool nanSearched = false;
  // Likewise once per step, in the first failing scene: the upload
  // self-check, the first-use checks and the divergence probe.
  bool selfChecked = false;
  std::string selfCheckFailure;  // the harness's uploads did not arrive: every failing scene after is suspect
  bool firstUseDone = false;
  std::vector<Finding> explanations;  // each failing scene's best (ties kept)
  std::vector<std::map<std::string, double>> sceneShares;  // per failing scene: each reading tried, the share it explains
  std::vector<std::string> arrived;  // inputs some scene saw change the image
};

// The explanation with the largest total share of failing pixels explained
// over the scenes where it was the best: one reading for the whole step, not
// a different one per scene. Readings the scenes cannot tell apart are said
// together, as likely.
// A reading another failing scene tried and found to explain less than half
// of its failing pixels is refuted: the same code made every scene.
// A wrong model whose own quantity the divergence probe found right (the
// shader's R equal to the lecture's R at the pixel, not its negative) is not
// what the shader does, however well its image fits: another mistake makes
// the same image (V reversed looks like R reflected the wrong way).
bool refutedByProbes(const Finding& f, const std::vector<SceneResult>& scenes) {
  if (f.kind != finding_kind::kWrongModel) return false;
  const reference::ModelChange* change = reference::findChange(f.subject);
  if (!change || change->replaces.empty()) return false;
  const std::string own = std::string(change->replaces) + " (", perLight = std::string(change->replaces) + " of light ";
  for (const auto& scene : scenes) {
    if (!scene.probes) continue;
    for (const auto& v : scene.probes->variables)
      if (v.equals.rfind(own, 0) == 0 || v.equals.rfind(perLight, 0) == 0) return true;
  }
  return false;
}

std::optional<Finding> bestExplanation(const std::vector<Finding>& all, const std::vector<std::map<std::string, double>>& sceneShares) {
  std::map<std::string, double> score;
  const auto key = [](const Finding& f) { return readingKey(f.kind, f.subject); };
  std::vector<Finding> explanations;
  for (const auto& f : all) {
    const bool refuted = std::any_of(sceneShares.begin(), sceneShares.end(), [&](const auto& shares) {
      const auto it = shares.find(key(f));
      return it != shares.end() && it->second < 0.5;
    });
    if (!refuted) explanations.push_back(f);
  }
  for (const auto& f : explanations) score[key(f)] += f.pixelsFailing > 0 ? double(f.pixelsExplained) / f.pixelsFailing : 0.0;
  double top = -1.0;
  for (const auto& [k, v] : score) top = std::max(top, v);
  std::vector<const Finding*> tied;  // the first occurrence of each top reading
  for (const auto& f : explanations)
    if (std::abs(score[key(f)] - top) < 1e-9 && std::none_of(tied.begin(), tied.end(), [&](const Finding* g) { return key(*g) == key(f); }))
      tied.push_back(&f);
  if (tied.empty()) return std::nullopt;
  // Of readings the scenes cannot tell apart, one of what the code does
  // (the exponent is Se²) is said before one of what the image is (the
  // term adds nothing).
  std::stable_partition(tied.begin(), tied.end(), [](const Finding* f) { return !f->describesImage; });
  Finding best = *tied.front();
  for (std::size_t i = 1; i < tied.size(); ++i) {
    best.claim += "; or " + tied[i]->claim;
    best.subject += " | " + tied[i]->subject;
  }
  if (tied.size() > 1) {
    best.claim += " (the scenes cannot tell these apart)";
    best.certainty = Certainty::Likely;
  }
  return best;
}

// A second pixel to probe where the worst one showed nothing: the brightest
// failing pixel as drawn. The worst often lies in shadow, where diffuse,
// specular and every cosine are 0 and a 0 proves nothing.
// The shader inputs that hold a quantity only one term of the sum uses and
// that the arrival check saw change the image (`arrived`), by term as the
// term fit names them ("specular[0]"). A material's coefficient speaks for
// a light's term only where there is one light.
std::map<std::string, std::vector<std::string>> termInputsRead(const BindingPlan& plan, std::size_t lights,
                                                               const std::vector<std::string>& arrived) {
  std::map<std::string, std::vector<std::string>> read;
  for (const auto& b : plan.inputs) {
    if (!b.quantity || std::find(arrived.begin(), arrived.end(), b.variable) == arrived.end()) continue;
    const std::string at = fmt::format("[{}]", b.quantity->light);
    switch (b.quantity->kind) {
      case QuantityKind::MaterialEmissive: read["emissive"].push_back(b.variable); break;
      case QuantityKind::LightAmbient: case QuantityKind::LightAmbientProduct: read["ambient" + at].push_back(b.variable); break;
      case QuantityKind::LightDiffuse: case QuantityKind::LightDiffuseProduct: read["diffuse" + at].push_back(b.variable); break;
      case QuantityKind::LightSpecular: case QuantityKind::LightSpecularProduct: read["specular" + at].push_back(b.variable); break;
      case QuantityKind::MaterialAmbient: if (lights == 1) read["ambient[0]"].push_back(b.variable); break;
      case QuantityKind::MaterialDiffuse: if (lights == 1) read["diffuse[0]"].push_back(b.variable); break;
      case QuantityKind::MaterialSpecular: case QuantityKind::MaterialShininess:
        if (lights == 1) read["specular[0]"].push_back(b.variable);
        break;
      default: break;
    }
  }
  return read;
}

std::optional<std::pair<int, int>> brightestFailing(const Comparison& c, const FloatImage& drawn) {
  std::optional<std::pair<int, int>> best;
  float brightest = -1.0f;
  for (std::size_t i = 0; i < c.verdicts.size() && i * 4 + 2 < drawn.rgba.size(); ++i) {
    if (c.verdicts[i] != PixelVerdict::Fails) continue;
    const float sum = drawn.rgba[i * 4] + drawn.rgba[i * 4 + 1] + drawn.rgba[i * 4 + 2];
    if (sum > brightest) brightest = sum, best = std::pair{int(i % std::size_t(drawn.width)), int(i / std::size_t(drawn.width))};
  }
  return best;
}

// The divergence probe for a failed step, in one failing scene: preferably
// one whose sphere is moved (on the unit sphere at the origin P = N in model
// space, and a probe could not tell them apart).
void probeDivergence(StepResult& result, const StepSpec& step, const BindingPlan& plan,
                     SceneContext& context, Renderer& renderer, const std::vector<const FloatImage*>& drawnImages) {
  const auto moved = [](const SceneSpec& s) {
    const auto& m = s.scene.model;
    return m.translateWorld != glm::dvec3(0.0) || m.scale != glm::dvec3(1.0) || m.rotationDegrees != 0.0;
  };
  std::size_t chosen = result.scenes.size();
  for (std::size_t i = 0; i < result.scenes.size(); ++i) {
    const auto& c = result.scenes[i].comparison;
    if (result.scenes[i].status != Status::Fail || !c || !c->worst || !c->worst->fails()) continue;
    if (chosen == result.scenes.size() || (moved(step.scenes[i]) && !moved(step.scenes[chosen]))) chosen = i;
  }
  if (chosen == result.scenes.size()) return;
  const SceneSpec& spec = step.scenes[chosen];
  const auto& worst = *result.scenes[chosen].comparison->worst;
  const reference::Mesh mesh = meshFor(spec);
  auto& probes = result.scenes[chosen].probes;
  const reference::Scene delivered = sceneAsDelivered(plan, spec.scene);
  probes = findDivergence(spec, delivered, step, context.shaders, plan, mesh, worst.x, worst.y, context.validator, renderer);
  const FloatImage* drawn = chosen < drawnImages.size() ? drawnImages[chosen] : nullptr;
  if ((!probes || !probes->firstDiverging()) && drawn && drawn->width > 0) {
    const auto second = brightestFailing(*result.scenes[chosen].comparison, *drawn);
    if (second && *second != std::pair{worst.x, worst.y}) {
      auto again = findDivergence(spec, delivered, step, context.shaders, plan, mesh, second->first, second->second,
                                  context.validator, renderer);
      if (again && again->firstDiverging()) probes = std::move(again);
    }
  }
  // A value lost to a second declaration of its name (GlslHiddenLocal):
  // the AST proves why the variable kept its old value.
  if (!probes || !probes->firstDiverging()) return;
  ProbedVariable* first = &probes->variables.back();  // the first that diverges is the last probed
  const bool perVertex = step.model.evaluation == reference::Evaluation::PerVertex;
  const PreparedSource& source = perVertex ? context.validated.vertex : context.validated.fragment;
  for (const auto& hidden : (perVertex ? context.validated.vertexFacts : context.validated.fragmentFacts).hiddenLocals) {
    const SourceLine outer = source.map(hidden.outerLine);
    if (hidden.name == first->name && outer.file == first->file && outer.line == first->line) first->lostToLine = source.map(hidden.line).line;
  }
}

// A local read before anything is written to it (GlslUnsetRead), in a
// failing step: the AST proves the read. The compiler may fold whatever
// meets an undefined value (llvmpipe made a lamp loop's sum a constant), so
// what the image as a whole shows proves nothing about the code there: an
// input that changed no pixel, a term the image lacks, a wrong model it
// looks like. Those claims are not made beside it; the probes of single
// values and the watched operations measure what they name, and stay.
void sayUnsetReads(StepResult& result, const ValidationResult& validated) {
  const auto failing = std::find_if(result.scenes.begin(), result.scenes.end(), [](const SceneResult& s) { return s.status == Status::Fail; });
  if (failing == result.scenes.end()) return;
  bool any = false;
  for (const auto* stage : {&validated.vertex, &validated.fragment}) {
    const GlslFacts& facts = stage == &validated.vertex ? validated.vertexFacts : validated.fragmentFacts;
    for (const auto& u : facts.unsetReads) {
      const SourceLine at = stage->map(u.line);
      addFinding(result, {finding_kind::kUnsetLocal,
                          fmt::format("`{}` is read at {}:{} before anything is written to it, so its value is undefined in GLSL ES "
                                      "and so is whatever it reaches; give it a value where it is declared",
                                      u.name, at.file, at.line),
                          u.name, Certainty::Proven, failing->name, at.file, at.line});
      any = true;
    }
  }
  if (any)
    std::erase_if(result.findings, [](const Finding& f) {
      return f.kind == finding_kind::kDoesNotArrive || f.kind == finding_kind::kTermFit || f.kind == finding_kind::kWrongModel;
    });
}

// A scene drawn and judged, with what its diagnosis needs afterwards: the
// verdict of every scene comes first, so that it can be sent before any
// diagnosis starts (the diagnosis has a time limit of its own).
struct JudgedScene {
  const SceneSpec* spec = nullptr;
  reference::Mesh mesh;
  reference::Scene delivered;
  FloatImage drawn;
  CompareSettings settings;
  std::shared_ptr<const reference::ReferenceImage> closest;  // the accepted model's image nearest the drawn one
  reference::ShadingModel matchedModel;
  bool closestIsAVariant = false;
  // The lecture's model's image and failing pixels, when a variant is closer.
  std::pair<std::shared_ptr<const reference::ReferenceImage>, int> lecture;
  std::vector<UndefinedUse> undefinedUsesShown;
};

// The scene's sentence of what is wrong, from what was measured.
std::string measuredWhy(const Comparison& comparison, const CompareSettings& settings) {
  std::ostringstream why;
  if (comparison.surfacePixels > 0 && comparison.surfaceShowingBackground == comparison.surfacePixels) {
    // Measured: every covered pixel has the background's colour. That nothing
    // was drawn is only the likeliest reading, so it is asked, not said.
    why << "all " << comparison.surfacePixels
        << " pixels the sphere covers show the background colour (nothing drawn? is gl_Position right? is every fragment discarded?); ";
  }
  const int offPixels = comparison.failingPixels - comparison.nanPixels - comparison.implausibleEdgePixels;
  why << comparison.failingPixels << " of " << comparison.comparedPixels + comparison.edgePixels << " pixels wrong: " << offPixels
      << " off by more than " << settings.tolerance;
  if (comparison.maxAllowed > settings.tolerance * 1.5) why << " (up to " << comparison.maxAllowed << " where the lighting is stiff)";
  if (comparison.worst && comparison.worst->fails()) {
    why << "; worst at (" << comparison.worst->x << ", " << comparison.worst->y << "): expected " << formatRgb(comparison.worst->expected)
        << ", got " << formatRgb(comparison.worst->actual);
  }
  if (comparison.nanPixels > 0 && comparison.firstNan) {
    why << "; " << comparison.nanPixels << " NaN, first at (" << comparison.firstNan->x << ", " << comparison.firstNan->y << ")";
  }
  if (comparison.implausibleEdgePixels > 0) {
    why << "; " << comparison.implausibleEdgePixels << " at the edge, neither background nor surface";
  }
  return why.str();
}

// Draws the scene and compares it with the reference: its verdict and the
// measured reason. Nothing here searches or probes; what is kept for that
// is returned, for a scene that was drawn.
std::optional<JudgedScene> judgeScene(const SceneSpec& spec, const StepSpec& step, const BindingPlan& plan, const CheckOptions& options,
                                      Renderer& renderer, StepResult& stepResult, const SceneContext& context, SceneResult& result,
                                      const std::function<std::shared_ptr<const reference::ReferenceImage>()>& lectureImage) {
  result.name = spec.name;
  auto conflict = tieConflict(plan, spec.scene, context.program.activeAttributes);
  if (conflict.empty()) conflict = undeliverable(plan, spec.scene);
  if (!conflict.empty()) {
    result.status = Status::Skipped;
    result.reason = std::move(conflict);
    return std::nullopt;
  }
  JudgedScene judged;
  judged.spec = &spec;
  judged.mesh = meshFor(spec);
  const Delivery inputs = deliver(plan, spec.scene, judged.mesh);

  DrawRequest request;
  request.width = spec.scene.width;
  request.height = spec.scene.height;
  request.background = {float(spec.scene.background.r), float(spec.scene.background.g), float(spec.scene.background.b)};
  request.inputs = &inputs;
  request.indices = &judged.mesh.indices;
  DrawResult drawn = renderer.draw(request);
  result.drawMs = drawn.drawMs;
  result.readbackMs = drawn.readbackMs;
  if (drawn.firstDrawOfProgram) stepResult.timings.firstDrawMs = drawn.drawMs;
  for (auto& p : drawn.uploadProblems) stepResult.warnings.push_back("scene " + spec.name + ": " + p);
  if (!drawn.error.empty()) {
    result.status = Status::Error;
    result.reason = "renderer: " + drawn.error;
    return std::nullopt;
  }

  // The watched program's alpha carries its flags: taken out before anything reads the image.
  const std::vector<std::uint32_t> undefinedFlags =
      context.program.watch ? takeUndefinedFlags(drawn.image) : std::vector<std::uint32_t>{};

  judged.settings = spec.compare;
  if (options.strict) judged.settings.tolerance = spec.strictTolerance;
  judged.settings.stopOnceFailed = options.verdictOnly;
  const CompareSettings& settings = judged.settings;
  result.tolerance = settings.tolerance;

  // The lecture's model first, then each combination of the step's accepted
  // variants: the first that passes wins; else the closest is reported.
  judged.delivered = sceneAsDelivered(plan, spec.scene);
  std::optional<Comparison> best;
  judged.matchedModel = step.model;
  for (const auto& candidate : reference::acceptedModels(step.model, step.variants)) {
    const auto referenceStart = Clock::now();
    // Shared, not copied: a 256² image is megabytes, and the worker's cache keeps it too.
    // The lecture's model's image comes from the prefetch (the time is then the wait for it).
    std::shared_ptr<const reference::ReferenceImage> image;
    if (candidate.name.empty()) {
      image = lectureImage();
      if (options.references) options.references->remember(spec, judged.delivered, candidate.model, image);
    } else if (options.references) {
      image = options.references->imageFor(spec, judged.delivered, judged.mesh, candidate.model);
    } else {
      image = std::make_shared<const reference::ReferenceImage>(
          reference::renderReference(judged.delivered, judged.mesh, candidate.model, spec.edgeBandPixels));
    }
    result.referenceMs += msSince(referenceStart);
    if (!image->ok()) {
      result.status = Status::Error;
      result.reason = "reference: " + image->error;
      return std::nullopt;
    }
    const auto compareStart = Clock::now();
    Comparison c = compareImages(drawn.image, *image, settings);
    result.compareMs += msSince(compareStart);
    if (!best || c.failingPixels < best->failingPixels) {
      // The lecture's own image stays at hand for the term fit when a variant displaces it.
      if (best && result.variant.empty()) judged.lecture = {std::move(judged.closest), best->failingPixels};
      best = std::move(c);
      judged.closest = std::move(image);
      result.variant = candidate.name;
      judged.matchedModel = candidate.model;
    }
    if (best->passed(settings)) break;
  }
  Comparison comparison = std::move(*best);
  judged.closestIsAVariant = !result.variant.empty();
  if (comparison.alphaNotOnePixels > 0) {
    stepResult.warnings.push_back("scene " + spec.name + ": " + std::to_string(comparison.alphaNotOnePixels) +
                                  " pixels have alpha ≠ 1; on a web page the canvas would blend them");
  }
  if (comparison.infPixels > 0) {
    stepResult.warnings.push_back("scene " + spec.name + ": " + std::to_string(comparison.infPixels) + " pixels hold ±Inf");
  }
  result.status = comparison.passed(settings) ? Status::Pass : Status::Fail;
  // Undefined at a compared pixel fails the scene even where the image hides it.
  std::string undefined;
  if (context.program.watch) {
    const auto uses = undefinedUses(undefinedFlags, comparison, drawn.image, context.program.watch->operations.size());
    for (const auto& u : uses)
      if (u.shown > 0) judged.undefinedUsesShown.push_back(u);
    if (!uses.empty()) {
      undefined = undefinedSentence(*context.program.watch, uses, comparison.comparedPixels);
      for (auto& f : undefinedFindings(*context.program.watch, uses, spec.name)) addFinding(stepResult, std::move(f));
      result.status = Status::Fail;
    }
  }
  if (result.status == Status::Fail && !options.diagnose) {
    result.reason = undefined.empty() ? "the image differs from the reference" : undefined;
  } else if (result.status == Status::Fail && comparison.passed(settings)) {
    result.reason = undefined;  // the colours are right; the operation is what fails
  } else if (result.status == Status::Fail) {
    result.variant.clear();
    const std::string why = measuredWhy(comparison, settings);
    result.reason = undefined.empty() ? why : undefined + "; " + why;
    if (!options.artifactsDirectory.empty()) {
      const auto written = writeSceneArtifacts(options.artifactsDirectory, step.id, spec.name, drawn.image, *judged.closest, comparison,
                                               settings.tolerance);
      result.artifacts = written.files;
      if (!written.error.empty()) stepResult.warnings.push_back("scene " + spec.name + ": artifacts: " + written.error);
    }
  }
  result.comparison = std::move(comparison);
  judged.drawn = std::move(drawn.image);
  return judged;
}

// What a judged scene's verdict is explained by: where a NaN was made, the
// harness's own uploads, first use, inputs that never arrive, a wrong model
// or a change of the sum's terms. Each a finding; the verdict stays, except
// that uploads that did not arrive make the scene the harness's `error`.
void explainScene(const JudgedScene& judged, const StepSpec& step, const BindingPlan& plan, const CheckOptions& options,
                  Renderer& renderer, StepResult& stepResult, SceneContext& context, SceneResult& result) {
  const SceneSpec& spec = *judged.spec;
  const reference::Mesh& mesh = judged.mesh;
  const reference::Scene& delivered = judged.delivered;
  const CompareSettings& settings = judged.settings;
  const reference::ReferenceImage& expected = *judged.closest;
  const Comparison& comparison = *result.comparison;
  if (options.explainHiddenNan) {
    result.nanSource = nanSourceSentence(spec, context.shaders, context.program, plan, mesh, context.validator, renderer,
                                         &result.nanSourcePixels);
    // A passing scene can still be unstable: NaN made where the answer is
    // undefined, or hidden by max(NaN, 0). A hypothesis like any diagnosis.
    if (result.status == Status::Pass && !result.nanSource.empty()) result.diagnosis = "unstable: " + result.nanSource;
  }
  if (result.status != Status::Fail || !options.diagnose || comparison.passed(settings)) return;
  // This scene's findings, in the order they are said: where a NaN came
  // from, then first use, then inputs that never arrive, then a wrong model.
  std::vector<Finding> found;
  // The watch measured where an undefined value was made that shows: no search.
  if (!judged.undefinedUsesShown.empty()) {
    const auto& u = judged.undefinedUsesShown.front();
    const auto& op = context.program.watch->operations[std::size_t(u.operation)];
    found.push_back(nanFinding({op.where.file, op.where.line, op.text, undefinedBecause(op.kind), u.x, u.y, u.pixels}, spec.name));
  } else if ((comparison.nanPixels > 0 || comparison.infPixels > 0) && (!context.nanSearched || !result.nanSource.empty())) {
    context.nanSearched = true;
    const auto source = findNanSource(spec, context.shaders, plan, mesh, context.validator, renderer);
    context.program.restore(renderer);
    if (source) found.push_back(nanFinding(*source, spec.name));
  }
  const auto probeAt = coveredProbePixel(comparison, expected);
  if (!context.selfChecked && probeAt) {
    context.selfChecked = true;
    // The harness first: a value that did not arrive is our error, not the shader's.
    for (const auto& p : uploadsThatDidNotArrive(options.corruptUploads, spec, context.shaders, plan, mesh, probeAt->first, probeAt->second,
                                                 context.validator, renderer))
      context.selfCheckFailure += (context.selfCheckFailure.empty() ? "" : "; ") + p;
    context.program.restore(renderer);
  }
  if (!context.selfCheckFailure.empty()) {
    result.status = Status::Error;
    result.reason = context.selfCheckFailure;
    result.diagnosis.clear();
    return;
  }
  if (!context.firstUseDone && probeAt) {
    context.firstUseDone = true;
    for (auto& p : firstUseProblems(spec, context.shaders, plan, mesh, expected.raster, probeAt->first, probeAt->second, context.validator,
                                    renderer))
      found.push_back({finding_kind::kFirstUse, p, p, Certainty::Likely, spec.name});
    context.program.restore(renderer);
  }
  // An input that never arrives explains more than any wrong model: said before it.
  for (auto& f : inputsThatDoNotArrive(spec, judged.matchedModel, plan, mesh, expected, judged.drawn, renderer, &context.arrived))
    found.push_back(std::move(f));
  // What the image is: a catalogued wrong model or a change of the sum's
  // terms. The step names the one that explains its failing scenes best.
  // On a tie the term fit, which names the part of the sum, comes first.
  std::vector<Finding> explanations;
  std::map<std::string, double> termShares, shares;
  // Fitted on the closest accepted variant and, when that is another, on
  // the lecture's model too: a mistake is a change of what the student
  // meant to write, and the closest variant may only be closest by chance.
  const auto inputsRead = termInputsRead(plan, delivered.lights.size(), context.arrived);
  const auto notCarried = coefficientsNotCarried(plan, int(delivered.lights.size()));
  std::vector<Finding> fitted = fitTerms({&judged.drawn, &delivered, &mesh, &judged.matchedModel, &expected, spec.edgeBandPixels, settings,
                                          comparison.failingPixels, spec.name, inputsRead, notCarried},
                                         &termShares);
  if (judged.closestIsAVariant && judged.lecture.first) {
    std::map<std::string, double> lectureShares;
    auto onLecture = fitTerms({&judged.drawn, &delivered, &mesh, &step.model, judged.lecture.first.get(), spec.edgeBandPixels, settings,
                               judged.lecture.second, spec.name, inputsRead, notCarried},
                              &lectureShares);
    const auto explainedBy = [](const std::vector<Finding>& f) { return f.empty() ? -1.0 : double(f.front().pixelsExplained) / f.front().pixelsFailing; };
    if (explainedBy(onLecture) > explainedBy(fitted)) fitted = std::move(onLecture), termShares = std::move(lectureShares);
  }
  for (auto& f : fitted) explanations.push_back(std::move(f));
  for (const auto& [subject, share] : termShares) shares[readingKey(finding_kind::kTermFit, subject)] = share;
  if (auto f = wrongModelFinding(judged.drawn, delivered, mesh, step, judged.matchedModel, spec, settings, comparison.failingPixels, &shares)) {
    sayTheGuessedBinding(*f, plan, bindingRequestFor(step, context.shaders, options));
    explanations.push_back(std::move(*f));
  }
  context.sceneShares.push_back(std::move(shares));
  int mostExplained = 0;
  for (const auto& f : explanations) mostExplained = std::max(mostExplained, f.pixelsExplained);
  for (auto& f : explanations)
    if (f.pixelsExplained == mostExplained) context.explanations.push_back(std::move(f));
  for (auto& f : found) addFinding(stepResult, std::move(f));
}

// The findings as the reports say them: none for a passing step, best
// first, and each failing scene's one-line diagnosis (JSON "diagnosis",
// kept for its readers) from its findings.
void concludeFindings(StepResult& result) {
  if (result.status == Status::Pass) result.findings.clear();  // a passing step carries no claim
  orderFindings(result.findings);
  for (auto& scene : result.scenes) {
    if (scene.status == Status::Pass || scene.status == Status::Skipped) continue;
    for (const auto& f : result.findings)
      if (f.scene == scene.name) scene.diagnosis += (scene.diagnosis.empty() ? "" : "; ") + f.claim;
    if (result.diagnosis.empty() && !scene.diagnosis.empty()) result.diagnosis = "scene " + scene.name + ": " + scene.diagnosis;
  }
}

}  // namespace

CheckOptions checkOptionsFor(const StepSpec& step, std::map<std::string, std::string> explicitBindings,
                             std::map<std::string, std::string> shared, std::map<std::string, std::vector<double>> constants) {
  for (const auto& [name, quantity] : step.bundledBindings) shared.try_emplace(name, quantity);
  CheckOptions options;
  options.bindings = std::move(explicitBindings);
  options.constants = std::move(constants);
  options.sharedBindings = std::move(shared);
  return options;
}

StepResult checkStep(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options, Validator& validator,
                     Renderer& renderer) {
  StepResult result;
  result.id = step.id;

  const auto validateStart = Clock::now();
  const ValidationResult validated = validator.validate(shaders);
  result.timings.validateMs = msSince(validateStart);
  result.diagnostics = validated.diagnostics;
  // Located warnings stay diagnostics (file:line:col), so editors annotate them too.
  if (!validated.ok()) return invalid(std::move(result), "the shaders do not compile or link (glslang)");
  for (const auto* inputs : {&validated.interface.attributes, &validated.interface.uniforms})
    for (const auto& v : *inputs) result.inputsDeclared.push_back(v.name);
  if (!validated.unwrittenVaryings.empty()) {
    // Undefined: whatever llvmpipe shows, no image of it is a verdict (the browser shows something else, or the same by chance).
    result.status = Status::Fail;
    result.reason = "varying '" + validated.unwrittenVaryings.front() +
                    "' is read by the fragment shader but the vertex shader never writes it, so what it holds is undefined; assign it in main()";
    return result;
  }
  if (!validated.undrawable.empty()) {
    // Neither pass nor fail would be true: the step is the harness's to answer for (DESIGN: error).
    result.status = Status::Error;
    result.reason = "phongcheck cannot judge this shader: " + validated.undrawable;
    return result;
  }
  if (!validated.writesColour) {
    // Nothing to compare: an unwritten output is undefined (GLSL ES 1.00 §7.2), so no image is a verdict.
    result.status = Status::Fail;
    result.reason = "the fragment shader never writes gl_FragColor, so the colour on the canvas is undefined; assign gl_FragColor in main()";
    return result;
  }

  const BindingPlan plan = planBindings(validated.interface, bindingRequestFor(step, shaders, options));
  result.warnings.insert(result.warnings.end(), plan.warnings.begin(), plan.warnings.end());
  if (!plan.ok()) {
    result.diagnostics.insert(result.diagnostics.end(), plan.diagnostics.begin(), plan.diagnostics.end());
    return invalid(std::move(result), "the shaders' inputs cannot be bound");
  }

  // The scenes' references are computed on a second thread from here on (where a core is free), while Mesa compiles and draws.
  std::vector<const SceneSpec*> judgedScenes;
  for (const auto& scene : step.scenes)
    if (options.sceneLimit == 0 || judgedScenes.size() < options.sceneLimit) judgedScenes.push_back(&scene);
  std::vector<WantedReference> wanted;
  for (const SceneSpec* scene : judgedScenes) wanted.push_back({scene, sceneAsDelivered(plan, scene->scene), step.model});
  ReferencePrefetch references(std::move(wanted), options.references, options.referencesAhead);

  DrawnProgram program{validated, options.watchUndefined ? watchUndefinedOperations(validated) : std::nullopt};
  if (program.watch && !watchedProgramCompiles(*program.watch, shaders, validator, renderer, result, program.activeAttributes))
    program.watch.reset();
  if (!program.watch && !compileInRenderer(validated, renderer, result, &program.activeAttributes)) {
    return invalid(std::move(result), "Mesa does not compile or link what glslang accepted");
  }
  SceneContext context{shaders, validated, program, validator};
  std::vector<std::optional<JudgedScene>> judged;
  for (std::size_t i = 0; i < judgedScenes.size(); ++i) {
    judged.push_back(judgeScene(*judgedScenes[i], step, plan, options, renderer, result, context, result.scenes.emplace_back(),
                                [&] { return references.take(i); }));
    // One failing scene is the step's verdict; the scenes after it are not drawn.
    const Status scene = result.scenes.back().status;
    if (options.verdictOnly && scene != Status::Pass && scene != Status::Skipped) break;
  }
  result.status = worstOf(result.scenes);
  const bool diagnosing = (result.status == Status::Fail && options.diagnose) || options.explainHiddenNan;
  if (!diagnosing) {
    concludeFindings(result);
    return result;
  }
  if (options.onVerdict) {
    StepResult verdict = result;
    concludeFindings(verdict);
    options.onVerdict(verdict);
  }
  for (std::size_t i = 0; i < judged.size(); ++i)
    if (judged[i]) explainScene(*judged[i], step, plan, options, renderer, result, context, result.scenes[i]);
  result.status = worstOf(result.scenes);  // uploads that did not arrive make a scene `error`
  if (result.status == Status::Fail && options.diagnose) {
    std::vector<const FloatImage*> drawnImages;
    for (const auto& j : judged) drawnImages.push_back(j ? &j->drawn : nullptr);
    probeDivergence(result, step, plan, context, renderer, drawnImages);
  }
  std::erase_if(context.explanations, [&](const Finding& f) { return refutedByProbes(f, result.scenes); });
  if (auto best = bestExplanation(context.explanations, context.sceneShares)) addFinding(result, std::move(*best));
  // An input one scene saw change nothing but another saw change the image does reach the colour.
  std::erase_if(result.findings, [&](const Finding& f) {
    return f.kind == finding_kind::kDoesNotArrive && std::find(context.arrived.begin(), context.arrived.end(), f.subject) != context.arrived.end();
  });
  sayUnsetReads(result, context.validated);
  // A probe compares values at one pixel; where an attribute is not what was
  // sent, the pixel shows another point of the sphere and every value there
  // differs: no divergence claim. Nor one without a variable that diverges.
  const bool geometryWrong = std::any_of(result.findings.begin(), result.findings.end(),
                                         [](const Finding& f) { return f.kind == finding_kind::kFirstUse; });
  for (const auto& scene : result.scenes) {
    const auto* first = scene.probes ? scene.probes->firstDiverging() : nullptr;
    if (!first || geometryWrong) continue;
    Finding f{finding_kind::kDivergence, scene.probes->sentence(), first->name, Certainty::Likely, scene.name, first->file, first->line};
    f.namesSuspect = scene.probes->namesSuspect();
    addFinding(result, std::move(f));
  }
  concludeFindings(result);
  return result;
}

}  // namespace phongcheck
