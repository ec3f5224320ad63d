#include "harness/probe/probe_run.h"

#include "harness/bind/delivery.h"
#include "reference/mesh.h"

namespace phongcheck {
namespace {

constexpr const char* kTypes[] = {"float", "vec3", "vec4", "vec2", "int", "bool"};

ProbeOutcome invalidProbe(ProbeOutcome out, std::string reason, std::vector<Diagnostic> diagnostics = {}) {
  out.step.status = Status::Invalid;
  out.step.reason = std::move(reason);
  out.step.diagnostics.insert(out.step.diagnostics.end(), diagnostics.begin(), diagnostics.end());
  return out;
}

}  // namespace

ProbeOutcome runProbe(const StepSpec& step, const ShaderPair& shaders, const CheckOptions& options, const ProbeRequest& request,
                      Validator& validator, Renderer& renderer) {
  ProbeOutcome out;
  out.step.id = step.id;
  const auto original = validator.validate(shaders);
  if (!original.ok()) return invalidProbe(std::move(out), "the shaders do not compile as they are", original.diagnostics);

  // Where and what the expression is: the first stage and type glslang accepts.
  std::optional<ProbeSite> site;
  std::vector<Diagnostic> firstErrors;
  std::string shapeError;
  std::vector<Stage> stages{Stage::Fragment, Stage::Vertex};
  if (request.stage) stages = {*request.stage};
  for (Stage stage : stages) {
    const ProbeSite candidate{stage, request.expression, request.afterLine};
    for (const char* type : kTypes) {
      const auto query = instrumentForTypeQuery(shaders, candidate, type, shapeError);
      if (!query) break;
      const auto checked = validator.validate(*query);
      if (checked.ok()) {
        site = candidate;
        out.type = type;
        break;
      }
      // The first error is about the expression; later ones are glslang's cascade from it.
      if (firstErrors.empty() && !checked.diagnostics.empty()) firstErrors = {checked.diagnostics.front()};
    }
    if (site) break;
  }
  if (!site) {
    // The validator's words about the stage that could hold the line first.
    if (firstErrors.empty() && !shapeError.empty()) return invalidProbe(std::move(out), shapeError);
    return invalidProbe(std::move(out), "'" + request.expression + "' is not an expression valid at that point of either shader",
                        firstErrors);
  }
  out.stage = stageName(site->stage);
  std::string error;
  const auto probed = instrumentForProbe(shaders, *site, out.type, error);
  if (!probed) return invalidProbe(std::move(out), error);
  const auto validated = validator.validate(*probed);
  if (!validated.ok()) return invalidProbe(std::move(out), "the instrumented shaders do not compile", validated.diagnostics);

  BindingRequest bindingRequest = bindingRequestFor(step, shaders, options);
  bindingRequest.required.clear();  // a probe needs what the expression reads, not what the step requires
  const BindingPlan plan = planBindings(validated.interface, bindingRequest);
  out.step.warnings = plan.warnings;
  if (!plan.ok()) return invalidProbe(std::move(out), "the shaders' inputs cannot be bound", plan.diagnostics);
  if (!compileInRenderer(validated, renderer, out.step)) return invalidProbe(std::move(out), "Mesa refused the instrumented shaders");

  const SceneSpec* scene = &step.scenes.front();
  for (const auto& s : step.scenes)
    if (s.name == request.scene) scene = &s;
  if (!request.scene.empty() && scene->name != request.scene) return invalidProbe(std::move(out), "the step has no scene '" + request.scene + "'");
  out.scene = scene->name;
  const reference::Mesh mesh = meshFor(*scene);
  const Delivery inputs = deliver(plan, scene->scene, mesh);
  DrawRequest draw{scene->scene.width, scene->scene.height, {0.0f, 0.0f, 0.0f}, &inputs, &mesh.indices};
  const DrawResult drawn = renderer.draw(draw);
  if (!drawn.error.empty()) {
    out.step.status = Status::Error;
    out.step.reason = "renderer: " + drawn.error;
    return out;
  }
  out.x = request.pixel ? request.pixel->first : scene->scene.width / 2;
  out.y = request.pixel ? request.pixel->second : scene->scene.height / 2;
  if (out.x < 0 || out.y < 0 || out.x >= scene->scene.width || out.y >= scene->scene.height) {
    return invalidProbe(std::move(out), "pixel outside the " + std::to_string(scene->scene.width) + "x" + std::to_string(scene->scene.height) + " image");
  }
  const auto rgba = drawn.image.at(out.x, out.y);
  const int n = out.type == "vec4" ? 4 : out.type == "vec3" ? 3 : out.type == "vec2" ? 2 : 1;
  for (int i = 0; i < n; ++i) out.value.push_back(rgba[std::size_t(i)]);
  out.components = n;
  if (request.all) out.region = {0, 0, scene->scene.width, scene->scene.height};
  else if (request.region) out.region = *request.region;
  const auto [x0, y0, w, h] = out.region;
  if (w > 0 || h > 0) {
    if (x0 < 0 || y0 < 0 || w < 1 || h < 1 || x0 + w > scene->scene.width || y0 + h > scene->scene.height) {
      return invalidProbe(std::move(out), "region outside the " + std::to_string(scene->scene.width) + "x" +
                                              std::to_string(scene->scene.height) + " image");
    }
    out.regionValues.reserve(std::size_t(w) * h * std::size_t(n));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        for (int i = 0; i < n; ++i) out.regionValues.push_back(drawn.image.at(x, y)[std::size_t(i)]);
  }
  out.step.status = Status::Pass;
  return out;
}

}  // namespace phongcheck
