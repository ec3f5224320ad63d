#include "reference/conditioning.h"
#include "reference/reference_image.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using reference::Undefined;

constexpr double e = reference::kFp32InputError;

// Eye space: the eye at the origin, the surface point (0, 0, −2) facing it.
const glm::dvec3 kP{0, 0, -2}, kN{0, 0, 1};

struct LitPoint {
  reference::Scene scene;
  reference::ShadingModel model;
  reference::ShadingContext context;
};

// A light at `lightEye` (eye space = world space: the camera sits at the
// origin looking down −z), Ks = Is = 1, Kd = Id = `diffuse`.
LitPoint setup(glm::dvec3 lightEye, double shininess, reference::Specular specular = reference::Specular::Phong, double diffuse = 0.0) {
  LitPoint s;
  s.scene.camera.eyeWorld = {0, 0, 0};
  s.scene.camera.targetWorld = {0, 0, -1};
  reference::Light light;
  light.positionWorld = lightEye;
  light.diffuse = glm::dvec3(diffuse);
  light.specular = glm::dvec3(1.0);
  s.scene.lights = {light};
  s.scene.material.diffuse = glm::dvec3(1.0);
  s.scene.material.specular = glm::dvec3(1.0);
  s.scene.material.shininess = shininess;
  s.model.kind = reference::ModelKind::Lighting;
  s.model.evaluation = reference::Evaluation::PerPixel;
  s.model.lighting.specular = specular;
  return s;
}

reference::Conditioning condition(LitPoint& s, glm::dvec3 P = kP, glm::dvec3 N = kN) {
  s.context = reference::makeShadingContext(s.scene);
  return reference::conditionAt(s.model, P, N, true, s.context);
}

TEST(Conditioning, DiffuseAlongTheNormalMovesByTheAngleErrorsOfNAndL) {
  // N·L = 1, no specular: the spread is Id·Kd·(dN + dL + e) + e·|sum|, with
  // dN = 2e (a unit N), dL = e + e·(|light| + |P|)/d; light (0,0,2): d = 4.
  LitPoint s = setup({0, 0, 2}, 1.0, reference::Specular::None, 1.0);
  const auto c = condition(s);
  const double dL = e + e * (2.0 + 2.0) / 4.0;
  EXPECT_NEAR(c.spread.r, (2 * e + dL + e) + e * 1.0, 1e-18);
  EXPECT_EQ(c.undefined, Undefined::None);
}

TEST(Conditioning, TheHighlightPeakGrowsStifferWithShininess) {
  // The light behind the eye: R = V at the point, R·V = 1. The specular
  // term's spread there is 1 − (1 − dc)^Se, which grows with Se.
  double previous = 0.0;
  for (double se : {1.0, 100.0, 10000.0}) {
    LitPoint s = setup({0, 0, 1}, se);
    const double spread = condition(s).spread.r;
    EXPECT_GT(spread, previous) << "Se " << se;
    previous = spread;
  }
  EXPECT_GT(previous, 1.0 / 255.0);  // Se = 10⁴: beyond the canvas tolerance
  LitPoint gentle = setup({0, 0, 1}, 20.0);
  EXPECT_LT(condition(gentle).spread.r, 1.0 / 255.0);
}

TEST(Conditioning, InverseSquareAttenuationIsStiffNearTheLight) {
  LitPoint s = setup({0, 0, -1.9}, 1.0, reference::Specular::None, 1.0);
  s.scene.lights[0].attenuation = reference::Attenuation::InverseSquare;
  const double nearSpread = condition(s).spread.r / 100.0;  // Att = 100 at d = 0.1: per unit of colour
  s.scene.lights[0].positionWorld = {0, 0, -1.0};
  const double farSpread = condition(s).spread.r / 1.0;
  EXPECT_GT(nearSpread, 5.0 * farSpread);  // the relative spread follows 2δd/d
}

TEST(Conditioning, UndefinedAnswersAreNamed) {
  LitPoint zeroPow = setup({0, 0, -5}, 0.0);  // light behind the point: R·V < 0, pow(0, 0)
  EXPECT_EQ(condition(zeroPow).undefined, Undefined::PowZeroToZero);
  LitPoint definedPow = setup({0, 0, 1}, 0.0);  // R·V = 1: pow(1, 0) = 1
  EXPECT_EQ(condition(definedPow).undefined, Undefined::None);
  LitPoint halfway = setup({0, 0, -5}, 20.0, reference::Specular::BlinnPhong);  // L = −V
  EXPECT_EQ(condition(halfway).undefined, Undefined::HalfVectorZero);
  LitPoint phong = setup({0, 0, -5}, 20.0, reference::Specular::Phong);  // Phong's R is fine there
  EXPECT_EQ(condition(phong).undefined, Undefined::None);
  LitPoint onPoint = setup(kP, 20.0);
  EXPECT_EQ(condition(onPoint).undefined, Undefined::LightAtPoint);
  LitPoint zeroNormal = setup({0, 0, 1}, 20.0);
  EXPECT_EQ(condition(zeroNormal, kP, glm::dvec3(0.0)).undefined, Undefined::ZeroNormal);
}

TEST(LongDouble, TheDoubleSumAgreesWithLongDoubleAndWithTheExactPeak) {
  // At the peak the exact answer is known: Is·Ks·1^Se = 1.
  LitPoint s = setup({0, 0, 1}, 10000.0);
  s.context = reference::makeShadingContext(s.scene);
  const auto exact = reference::lightPointLongDouble(kP, kN, s.context.lights, s.scene.material, s.model.lighting);
  EXPECT_NEAR(exact.r, 1.0, 1e-15);
  // Over a whole stiff per-pixel image the two agree to ~1e-12.
  reference::Scene scene;
  scene.width = scene.height = 63;
  reference::Light light;
  light.positionWorld = {0, 0, 6};
  light.specular = light.diffuse = glm::dvec3(1.0);
  scene.lights = {light};
  scene.material.diffuse = glm::dvec3(0.5);
  scene.material.specular = glm::dvec3(1.0);
  scene.material.shininess = 10000.0;
  reference::ShadingModel model;
  model.kind = reference::ModelKind::Lighting;
  model.evaluation = reference::Evaluation::PerPixel;
  reference::PrecisionAudit audit;
  (void)reference::renderReference(scene, reference::makeUvSphere(16, 8), model, 0.01, &audit);
  EXPECT_GT(audit.points, 1000);
  EXPECT_LT(audit.largestRelativeError, 1e-11);
}

}  // namespace
