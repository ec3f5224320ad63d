#include "harness/study/study.h"

#include "harness/bind/delivery.h"
#include "harness/source/read_source.h"
#include "reference/analytic_sphere.h"
#include "reference/reference_image.h"

#include <algorithm>
#include <cmath>

namespace phongcheck {
namespace {

// Against the exact sphere, over the centres both the mesh (as the
// rasteriser says llvmpipe covers it) and the exact sphere surely cover.
void measureError(const FloatImage& drawn, const reference::ReferenceImage& meshCoverage, const reference::ReferenceImage& exact,
                  StudyPoint& point) {
  double sumSquares = 0.0;
  for (int y = 0; y < drawn.height; ++y) {
    for (int x = 0; x < drawn.width; ++x) {
      if (meshCoverage.raster.coverageAt(x, y) != reference::Coverage::Covered ||
          exact.raster.coverageAt(x, y) != reference::Coverage::Covered)
        continue;
      const auto rgba = drawn.at(x, y);
      const glm::dvec3 want = exact.colourAt(x, y);
      for (int c = 0; c < 3; ++c) {
        const double d = canvasStored(rgba[std::size_t(c)]) - canvasStored(want[c]);
        sumSquares += d * d;
        point.maxError = std::max(point.maxError, std::abs(d));
      }
      ++point.pixels;
    }
  }
  point.rmse = point.pixels > 0 ? std::sqrt(sumSquares / (3.0 * point.pixels)) : 0.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

StudySweep defaultSweep(const SceneSpec& scene) {
  StudySweep sweep;
  for (int slices = 8; slices <= 256; slices *= 2) sweep.tessellations.emplace_back(slices, slices / 2);
  sweep.imageSizes = {128, 256, 512};
  sweep.scene = scene;
  return sweep;
}

std::vector<StudyPoint> measureSweep(const std::vector<StudyModel>& models, const StudySweep& sweep, Validator& validator,
                                     Renderer& renderer) {
  std::vector<StudyPoint> points;
  const auto fail = [&](const std::string& model, const std::string& why) {
    points.push_back({model, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, why});
    return points;
  };
  struct Prepared {
    ValidationResult validated;
    BindingPlan plan;
  };
  std::vector<Prepared> prepared;
  for (const auto& model : models) {
    ShaderPair shaders;
    for (int i = 0; i < 2; ++i) {
      auto read = readShaderFile(i == 0 ? model.step->vertexShader : model.step->fragmentShader);
      if (!read.error.empty()) return fail(model.name, read.error);
      (i == 0 ? shaders.vertex : shaders.fragment) = std::move(read.source);
    }
    Prepared p{validator.validate(shaders), {}};
    if (!p.validated.ok()) return fail(model.name, "the bundled shaders do not compile");
    p.plan = planBindings(p.validated.interface, bindingRequestFor(*model.step, shaders, model.options));
    if (!p.plan.ok()) return fail(model.name, "the bundled shaders' inputs cannot be bound");
    prepared.push_back(std::move(p));
  }

  // Models interleaved at each point, so a slow spell of the machine does
  // not land on one model's whole curve.
  for (int size : sweep.imageSizes) {
    SceneSpec scene = sweep.scene;
    scene.scene.width = scene.scene.height = size;
    std::vector<reference::ReferenceImage> exact;
    for (const auto& model : models) exact.push_back(reference::renderAnalyticSphere(scene.scene, model.step->model, scene.edgeBandPixels));
    for (const auto& [slices, stacks] : sweep.tessellations) {
      scene.slices = slices;
      scene.stacks = stacks;
      const reference::Mesh mesh = meshFor(scene);
      for (std::size_t m = 0; m < models.size(); ++m) {
        StudyPoint point{models[m].name, slices, stacks, int(mesh.triangleCount()), size};
        // A fresh program each point: compile and the JIT are measured, not cached.
        const CompileResult compiled = renderer.compile(prepared[m].validated.vertex.text, prepared[m].validated.fragment.text);
        if (!compiled.ok) return fail(models[m].name, "Mesa refused the bundled shaders");
        point.compileMs = compiled.compileMs;
        const Delivery inputs = deliver(prepared[m].plan, scene.scene, mesh);
        const auto& bg = scene.scene.background;
        const DrawRequest draw{size, size, {float(bg.r), float(bg.g), float(bg.b)}, &inputs, &mesh.indices};
        DrawResult drawn = renderer.draw(draw);
        if (!drawn.error.empty()) return fail(models[m].name, "renderer: " + drawn.error);
        point.firstDrawMs = drawn.drawMs;
        std::vector<double> warm;
        for (int k = 0; k < sweep.warmDraws; ++k) {
          drawn = renderer.draw(draw);
          warm.push_back(drawn.drawMs);
        }
        point.drawMsMedian = median(warm);
        const auto coverage = reference::renderReference(scene.scene, mesh, models[m].step->model, scene.edgeBandPixels);
        measureError(drawn.image, coverage, exact[m], point);
        points.push_back(point);
      }
    }
  }
  return points;
}

}  // namespace phongcheck
