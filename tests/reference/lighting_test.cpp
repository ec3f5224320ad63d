#include "reference/lighting.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using reference::EyeLight;
using reference::LightingOptions;
using reference::Specular;

reference::Material white(double shininess) {
  reference::Material m;
  m.ambient = {0.1, 0.2, 0.3};
  m.diffuse = {1, 1, 1};
  m.specular = {1, 1, 1};
  m.shininess = shininess;
  return m;
}

EyeLight lightAt(glm::dvec3 p) {
  EyeLight l;
  l.light.ambient = {1, 1, 1};
  l.light.diffuse = {0.5, 0.6, 0.7};
  l.light.specular = {1, 1, 1};
  l.light.positionWorld = p;
  l.positionEye = p;
  return l;
}

// The surface point (0,0,-2) faces the eye at the origin: N = (0,0,1).
const glm::dvec3 kP{0, 0, -2}, kN{0, 0, 1};

TEST(Lighting, LightAlongTheNormalGivesFullDiffuse) {
  // L = N, so N·L = 1: diffuse = Id·Kd.
  const auto t = reference::lightPoint(kP, kN, {lightAt({0, 0, 0})}, white(10), {});
  EXPECT_NEAR(t.diffuse.g, 0.6, 1e-15);
}

TEST(Lighting, APointNormalisedInWorldSpaceIsTheWorldPointMadeUnit) {
  // The camera 5 along world z, looking down −z: eyeFromWorld moves by (0, 0, −5).
  const glm::dvec3 originEye{0, 0, -5};
  const glm::dvec3 pointWorld{0, 3, 4};  // |P| = 5, so normalize(P) = (0, 0.6, 0.8)
  EyeLight light = lightAt({1, 2, 3});  // in eye space; only its eye position is used here
  light.worldOriginEye = originEye;
  LightingOptions o;
  o.pointNormalised = reference::PointNormalised::InWorld;
  const glm::dvec3 towards = reference::towardsLight(pointWorld + originEye, light, o);
  EXPECT_NEAR(glm::length(towards - (light.positionEye - (glm::dvec3{0, 0.6, 0.8} + originEye))), 0.0, 1e-12);
  o.pointNormalised = reference::PointNormalised::InEye;  // the eye-space P (0, 3, −1) made unit instead
  EXPECT_NEAR(glm::length(reference::towardsLight(pointWorld + originEye, light, o) -
                          (light.positionEye - glm::normalize(glm::dvec3{0, 3, -1}))), 0.0, 1e-12);
}

TEST(Lighting, LightBehindTheSurfaceGivesNoDiffuseButAmbient) {
  // L = −N: max(0, N·L) = 0; ambient Ia·Ka stays.
  const auto t = reference::lightPoint(kP, kN, {lightAt({0, 0, -5})}, white(10), {});
  EXPECT_EQ(t.diffuse, glm::dvec3(0.0));
  EXPECT_NEAR(t.ambient.b, 0.3, 1e-15);
}

TEST(Lighting, UnclampedDiffuseGoesNegative) {
  LightingOptions o;
  o.clampNDotL = false;
  const auto t = reference::lightPoint(kP, kN, {lightAt({0, 0, -5})}, white(10), o);
  EXPECT_NEAR(t.diffuse.r, -0.5, 1e-15);
}

TEST(Lighting, MirrorDirectionGivesFullSpecularAtAnyShininess) {
  // Light at (0,0,0) = eye: R = reflect(−L, N) = N = V, so R·V = 1 and 1^Se = 1.
  for (double se : {1.0, 20.0, 1000.0}) {
    const auto t = reference::lightPoint(kP, kN, {lightAt({0, 0, 0})}, white(se), {});
    EXPECT_NEAR(t.specular.r, 1.0, 1e-15) << se;
  }
}

TEST(Lighting, PhongSpecularFollowsTheCosinePower) {
  // Light at 90° to the eye direction, 45° from N: L = (1,0,1)/√2 at the point;
  // R = reflect(−L, N) = (−1,0,1)/√2, V = (0,0,1): R·V = 1/√2, spec = (1/√2)^Se.
  const glm::dvec3 lightPos = kP + glm::dvec3(3, 0, 3);
  const auto t = reference::lightPoint(kP, kN, {lightAt(lightPos)}, white(8), {});
  EXPECT_NEAR(t.specular.r, std::pow(1.0 / std::sqrt(2.0), 8), 1e-14);
}

TEST(Lighting, BlinnPhongUsesTheHalfVector) {
  // Same light: H = normalize(L + V) is 22.5° from N, so N·H = cos(π/8).
  LightingOptions o;
  o.specular = Specular::BlinnPhong;
  const auto t = reference::lightPoint(kP, kN, {lightAt(kP + glm::dvec3(3, 0, 3))}, white(8), o);
  EXPECT_NEAR(t.specular.r, std::pow(std::cos(M_PI / 8), 8), 1e-14);
}

TEST(Lighting, ReflectingLAboutNLosesTheHighlight) {
  // reflect(L, N) points into the surface: with light at the eye R·V = −1 → 0.
  LightingOptions o;
  o.reflectLAboutN = true;
  const auto t = reference::lightPoint(kP, kN, {lightAt({0, 0, 0})}, white(10), o);
  EXPECT_EQ(t.specular.r, 0.0);
}

TEST(Lighting, AttenuationForms) {
  reference::Light l;
  l.attenuation = reference::Attenuation::InverseDistance;
  EXPECT_DOUBLE_EQ(reference::attenuation(l, 4.0), 0.25);
  l.attenuation = reference::Attenuation::InverseSquare;
  EXPECT_DOUBLE_EQ(reference::attenuation(l, 4.0), 1.0 / 16.0);
  l.attenuation = reference::Attenuation::OpenGL;
  l.attenuationCoefficients = {0.5, 0.0, 0.0};  // 1/0.5 = 2, capped at 1
  EXPECT_DOUBLE_EQ(reference::attenuation(l, 4.0), 1.0);
  l.attenuationCoefficients = {1.0, 0.5, 0.25};  // 1/(1 + 2 + 4)
  EXPECT_DOUBLE_EQ(reference::attenuation(l, 4.0), 1.0 / 7.0);
}

TEST(Lighting, AttenuationScalesDiffuseAndSpecularButNotAmbient) {
  // Light 2 units from the point along N, 1/d²: diffuse and specular ×1/4.
  auto l = lightAt({0, 0, 0});
  l.light.attenuation = reference::Attenuation::InverseSquare;
  const auto t = reference::lightPoint(kP, kN, {l}, white(10), {});
  EXPECT_NEAR(t.diffuse.r, 0.5 / 4, 1e-15);
  EXPECT_NEAR(t.specular.r, 1.0 / 4, 1e-15);
  EXPECT_NEAR(t.ambient.r, 0.1, 1e-15);
}

TEST(Lighting, EmissiveOnceOrPerLight) {
  auto m = white(10);
  m.emissive = {0.2, 0, 0};
  const std::vector<EyeLight> two{lightAt({0, 0, -5}), lightAt({0, 0, -6})};  // both behind: only Ka, Ke
  LightingOptions perLight;
  perLight.emissivePerLight = true;
  EXPECT_NEAR(reference::lightPoint(kP, kN, two, m, {}).emissive.r, 0.2, 1e-15);
  EXPECT_NEAR(reference::lightPoint(kP, kN, two, m, perLight).emissive.r, 0.4, 1e-15);
}

}  // namespace
