#include "harness/bind/binding_plan.h"
#include "harness/bind/delivery.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

namespace {

using phongcheck::GlslType;
using phongcheck::ProgramInterface;

phongcheck::BindingRequest request(std::map<std::string, std::string> binds = {}) {
  phongcheck::BindingRequest r;
  r.explicitBindings = std::move(binds);
  r.fileForMessages = "s.vert";
  return r;
}

reference::Scene sceneWithRotation() {
  reference::Scene scene;
  scene.model.rotationDegrees = 30;
  scene.model.rotationAxis = {1, 1, 0};
  scene.model.scale = {2, 1, 0.5};
  scene.model.translateWorld = {0.3, 0, 0};
  scene.material.shininess = 27.9;
  return scene;
}

const phongcheck::UniformValue* uniform(const phongcheck::Delivery& d, const std::string& name) {
  for (const auto& u : d.uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

TEST(Binding, ConventionNamesBindWithoutHelp) {
  ProgramInterface interface;
  interface.attributes = {{"a_Position", GlslType::Vec4}, {"a_Normal", GlslType::Vec3}};
  interface.uniforms = {{"u_MvpMatrix", GlslType::Mat4}};
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_TRUE(plan.ok());
  EXPECT_TRUE(plan.warnings.empty());
  ASSERT_NE(plan.boundTo(phongcheck::QuantityKind::Normal), nullptr);
  EXPECT_EQ(plan.boundTo(phongcheck::QuantityKind::Normal)->variable, "a_Normal");
}

// Angel's and three.js's model matrix beside a model-view one: the world's, not the eye's.
TEST(Binding, AnUnprefixedModelMatrixIsTheWorldFromModelMatrix) {
  ProgramInterface interface;
  interface.attributes = {{"vPosition", GlslType::Vec4}, {"vNormal", GlslType::Vec3}};
  interface.uniforms = {{"modelMatrix", GlslType::Mat4}, {"modelViewMatrix", GlslType::Mat4}, {"projectionMatrix", GlslType::Mat4}};
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_TRUE(plan.ok());
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  ASSERT_NE(plan.boundTo(phongcheck::QuantityKind::WorldFromModel), nullptr);
  EXPECT_EQ(plan.boundTo(phongcheck::QuantityKind::WorldFromModel)->variable, "modelMatrix");
  ASSERT_NE(plan.boundTo(phongcheck::QuantityKind::EyeFromModel), nullptr);
  EXPECT_EQ(plan.boundTo(phongcheck::QuantityKind::EyeFromModel)->variable, "modelViewMatrix");
}

// What the conventions chose from a name alone is marked as such; the user's words are not.
TEST(Binding, ABindingChosenByNameAloneIsMarked) {
  ProgramInterface interface;
  interface.attributes = {{"a_Position", GlslType::Vec4}, {"a_Normal", GlslType::Vec3}};
  interface.uniforms = {{"u_LightPosition", GlslType::Vec3}, {"u_MvpMatrix", GlslType::Mat4}};
  const auto byName = phongcheck::planBindings(interface, request());
  ASSERT_NE(byName.boundTo(phongcheck::QuantityKind::LightPositionWorld), nullptr);
  EXPECT_TRUE(byName.boundTo(phongcheck::QuantityKind::LightPositionWorld)->byName);
  const auto said = phongcheck::planBindings(interface, request({{"u_LightPosition", "light[0].position_world"}}));
  ASSERT_NE(said.boundTo(phongcheck::QuantityKind::LightPositionWorld), nullptr);
  EXPECT_FALSE(said.boundTo(phongcheck::QuantityKind::LightPositionWorld)->byName);
}

TEST(Binding, ImpossibleTypeIsAnErrorNamingBoth) {
  ProgramInterface interface;
  interface.uniforms = {{"u_MvpMatrix", GlslType::Mat3}};
  const auto plan = phongcheck::planBindings(interface, request());
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.diagnostics[0].message.find("u_MvpMatrix is declared mat3"), std::string::npos);
  EXPECT_NE(plan.diagnostics[0].message.find("needs mat4"), std::string::npos);
}

TEST(Binding, MissingRequiredInputIsAnErrorSayingHowToBind) {
  ProgramInterface interface;
  interface.attributes = {{"a_Position", GlslType::Vec4}};
  auto r = request();
  r.required = {*phongcheck::parseQuantity("position"), *phongcheck::parseQuantity("normal")};
  const auto plan = phongcheck::planBindings(interface, r);
  ASSERT_EQ(plan.diagnostics.size(), 1u);
  EXPECT_NE(plan.diagnostics[0].message.find("needs normal"), std::string::npos);
  EXPECT_NE(plan.diagnostics[0].message.find("--bind NAME=normal"), std::string::npos);
}

TEST(Binding, UnplacedNameWarnsWithClosestGuess) {
  ProgramInterface interface;
  interface.uniforms = {{"u_MvpMatrx", GlslType::Mat4}};
  const auto plan = phongcheck::planBindings(interface, request());
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_NE(plan.warnings[0].find("u_MvpMatrix"), std::string::npos) << plan.warnings[0];
}

// A sampler and texture coordinates hold nothing phongcheck delivers:
// telling the user to bind them to a QUANTITY sent them looking for one.
TEST(Binding, AnInputNoQuantityFitsGetsNoBindingAdvice) {
  ProgramInterface interface;
  interface.attributes = {{"a_uv1", GlslType::Vec2}};
  interface.uniforms = {{"u_Checker", GlslType::Sampler2D}};
  const auto plan = phongcheck::planBindings(interface, request());
  ASSERT_EQ(plan.warnings.size(), 2u);
  for (const auto& w : plan.warnings) {
    EXPECT_EQ(w.find("--bind"), std::string::npos) << w;
    EXPECT_NE(w.find("no quantity phongcheck delivers has its type"), std::string::npos) << w;
  }
}

TEST(Binding, AttributeQuantityOnAUniformIsRefused) {
  ProgramInterface interface;
  interface.uniforms = {{"u_n", GlslType::Vec3}};
  const auto plan = phongcheck::planBindings(interface, request({{"u_n", "normal"}}));
  EXPECT_FALSE(plan.ok());
}

TEST(Delivery, Vec4NormalHasWZeroAndVec4PositionWOne) {
  ProgramInterface interface;
  interface.attributes = {{"p", GlslType::Vec4}, {"n", GlslType::Vec4}};
  const auto plan = phongcheck::planBindings(interface, request({{"p", "position"}, {"n", "normal"}}));
  const auto mesh = reference::makeUvSphere(4, 2);
  const auto d = phongcheck::deliver(plan, reference::Scene{}, mesh);
  ASSERT_EQ(d.attributes.size(), 2u);
  EXPECT_EQ(d.attributes[0].components, 4);
  EXPECT_EQ(d.attributes[0].data[3], 1.0f);
  EXPECT_EQ(d.attributes[1].data[3], 0.0f);
  EXPECT_EQ(d.attributes[1].data[1], mesh.normalsModel[0].y);
}

TEST(Delivery, NormalMatrixAsMat3IsTheInverseTransposeOfTheModelMatrix) {
  // Under non-uniform scale the normal matrix is not the model matrix: check
  // it against GLM's inverse transpose of the same placement.
  ProgramInterface interface;
  interface.uniforms = {{"u_NormalMatrix", GlslType::Mat3}, {"u_N4", GlslType::Mat4}};
  const auto plan = phongcheck::planBindings(interface, request({{"u_N4", "normal_world_from_model"}}));
  const auto scene = sceneWithRotation();
  const auto d = phongcheck::deliver(plan, scene, reference::makeUvSphere(4, 2));
  const glm::dmat4 model = reference::worldFromModel(scene.model);
  const glm::dmat3 expected3 = glm::inverseTranspose(glm::dmat3(model));
  const glm::dmat4 expected4 = glm::inverseTranspose(model);
  const auto* n3 = uniform(d, "u_NormalMatrix");
  const auto* n4 = uniform(d, "u_N4");
  ASSERT_TRUE(n3 && n4);
  ASSERT_EQ(n3->floats.size(), 9u);
  ASSERT_EQ(n4->floats.size(), 16u);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(n3->floats[std::size_t(i)], glm::value_ptr(expected3)[i], 1e-6);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(n4->floats[std::size_t(i)], glm::value_ptr(expected4)[i], 1e-6);
}

TEST(Delivery, IntShininessIsTruncatedAndTheReferenceUsesIt) {
  // uniform1i(loc, 27.9) delivers 27 in WebGL; the reference must light with 27.
  ProgramInterface interface;
  interface.uniforms = {{"u_shiny", GlslType::Int}, {"u_shinyF", GlslType::Float}};
  const auto plan = phongcheck::planBindings(interface, request({{"u_shiny", "material.shininess"}, {"u_shinyF", "material.shininess"}}));
  const auto scene = sceneWithRotation();
  const auto d = phongcheck::deliver(plan, scene, reference::makeUvSphere(4, 2));
  EXPECT_EQ(uniform(d, "u_shiny")->ints, std::vector<int>{27});
  EXPECT_FLOAT_EQ(uniform(d, "u_shinyF")->floats[0], 27.9f);
  EXPECT_EQ(phongcheck::sceneAsDelivered(plan, scene).material.shininess, 27.0);
}

TEST(Delivery, AbsentLightIsNeutral) {
  // Light 1 is not in the scene: black, disabled, attenuation (1, 0, 0),
  // and at the eye, where L = V makes nothing of the program's undefined.
  ProgramInterface interface;
  interface.uniforms = {{"d", GlslType::Vec4}, {"on", GlslType::Bool}, {"att", GlslType::Vec3}, {"pos", GlslType::Vec3}};
  const auto plan = phongcheck::planBindings(interface, request({{"d", "light[1].diffuse"},
                                                                  {"on", "light[1].enabled"},
                                                                  {"att", "light[1].attenuation"},
                                                                  {"pos", "light[1].position_world"}}));
  reference::Scene scene;
  scene.lights.push_back(reference::Light{{1, 1, 1}, {0.1, 0.1, 0.1}, {1, 1, 1}, {1, 1, 1}});
  scene.camera.eyeWorld = {0.5, 2.0, 4.0};
  const auto d = phongcheck::deliver(plan, scene, reference::makeUvSphere(4, 2));
  EXPECT_EQ(uniform(d, "d")->floats, (std::vector<float>{0, 0, 0, 1}));
  EXPECT_EQ(uniform(d, "on")->ints, std::vector<int>{0});
  EXPECT_EQ(uniform(d, "att")->floats, (std::vector<float>{1, 0, 0}));
  EXPECT_EQ(uniform(d, "pos")->floats, (std::vector<float>{0.5f, 2.0f, 4.0f}));
}

TEST(Delivery, ConstantsFollowTheDeclaredType) {
  ProgramInterface interface;
  interface.uniforms = {{"u_isBlinn", GlslType::Bool}, {"u_mode", GlslType::Int}, {"u_gain", GlslType::Float}};
  auto r = request();
  r.constants = {{"u_isBlinn", {2.0}}, {"u_mode", {1.7}}, {"u_gain", {0.25}}};
  const auto d = phongcheck::deliver(phongcheck::planBindings(interface, r), reference::Scene{}, reference::makeUvSphere(4, 2));
  EXPECT_EQ(uniform(d, "u_isBlinn")->ints, std::vector<int>{1});
  EXPECT_EQ(uniform(d, "u_mode")->ints, std::vector<int>{1});
  EXPECT_EQ(uniform(d, "u_gain")->floats, std::vector<float>{0.25f});
}

// A vertex colour the page fills with white (a tint on the lit colour) is
// `set` like a uniform: the same value at every vertex, and it wins over
// the convention that would make it Kd. The size must be the declared one;
// a matrix attribute, which spans several slots, cannot be set.
TEST(Delivery, AnAttributeSetToAConstantHasThatValueAtEveryVertex) {
  ProgramInterface interface;
  interface.attributes = {{"a_Position", GlslType::Vec4}, {"a_Color", GlslType::Vec4}, {"a_Gain", GlslType::Float}};
  auto r = request();
  r.constants = {{"a_Color", {1.0, 1.0, 1.0, 1.0}}, {"a_Gain", {0.5}}};
  const auto plan = phongcheck::planBindings(interface, r);
  ASSERT_TRUE(plan.ok());
  const auto mesh = reference::makeUvSphere(4, 2);
  const auto d = phongcheck::deliver(plan, reference::Scene{}, mesh);
  const auto stream = [&](const std::string& name) {
    for (const auto& a : d.attributes)
      if (a.name == name) return &a;
    return static_cast<const phongcheck::AttributeStream*>(nullptr);
  };
  ASSERT_NE(stream("a_Color"), nullptr);
  EXPECT_EQ(stream("a_Color")->components, 4);
  EXPECT_EQ(stream("a_Color")->data, std::vector<float>(mesh.positionsModel.size() * 4, 1.0f));
  ASSERT_NE(stream("a_Gain"), nullptr);
  EXPECT_EQ(stream("a_Gain")->data, std::vector<float>(mesh.positionsModel.size(), 0.5f));

  r.constants = {{"a_Color", {1.0, 1.0, 1.0}}};
  EXPECT_FALSE(phongcheck::planBindings(interface, r).ok());
  interface.attributes.push_back({"a_Instance", GlslType::Mat4});
  r.constants = {{"a_Instance", std::vector<double>(16, 0.0)}};
  EXPECT_FALSE(phongcheck::planBindings(interface, r).ok());
}

}  // namespace

namespace {

// 16 lamps, of which the conventions bind the first 8 (no scene has more):
// the 32 unbound slots were 32 warnings per step, now one line. An array
// no convention knows is told how to bind its first element, where the
// user binds names.
TEST(Binding, UnboundArraySlotsShareOneWarning) {
  ProgramInterface interface;
  for (int i = 0; i < 16; ++i)
    for (const char* field : {"pos", "ambi", "diff", "spec"})
      interface.uniforms.push_back({"u_LampSet[" + std::to_string(i) + "]." + field, GlslType::Vec3});
  interface.uniforms.push_back({"u_tints[0]", GlslType::Vec3});
  interface.uniforms.push_back({"u_tints[1]", GlslType::Vec3});
  auto r = request();
  r.manifestName = "phongcheck.toml";
  const auto plan = phongcheck::planBindings(interface, r);
  ASSERT_EQ(plan.warnings.size(), 2u);
  EXPECT_EQ(plan.warnings[0],
            "uniform u_LampSet[8..15].pos/ambi/diff/spec are not bound to anything and stay 0 (the array holds more lights than any scene has)");
  EXPECT_EQ(plan.warnings[1],
            "uniform u_tints[0..1] are not bound to anything and stay 0; bind it under [bind] in phongcheck.toml: \"u_tints[0]\" = \"QUANTITY\"");
  r.manifestName.clear();  // `check`: names are bound on the command line
  EXPECT_NE(phongcheck::planBindings(interface, r).warnings[1].find("bind it with --bind u_tints[0]=QUANTITY"), std::string::npos);
}

// A field no convention knows, in slots whose other fields are bound, is
// not "more lights than any scene has": it gets the advice, not that claim.
TEST(Binding, AnUnknownFieldAmongBoundSlotsIsNotCalledASpareLight) {
  ProgramInterface interface;
  for (int i = 0; i < 2; ++i)
    for (const char* field : {"pos", "falloff"})
      interface.uniforms.push_back({"u_LampSet[" + std::to_string(i) + "]." + field, GlslType::Vec3});
  const auto plan = phongcheck::planBindings(interface, request());
  ASSERT_EQ(plan.warnings.size(), 1u);
  EXPECT_EQ(plan.warnings[0].find("more lights than any scene has"), std::string::npos) << plan.warnings[0];
  EXPECT_NE(plan.warnings[0].find("u_LampSet[0..1].falloff"), std::string::npos) << plan.warnings[0];
  EXPECT_NE(plan.warnings[0].find("bind it with --bind u_LampSet[0].falloff=QUANTITY"), std::string::npos) << plan.warnings[0];
}

const phongcheck::InputBinding* bindingOf(const phongcheck::BindingPlan& plan, const std::string& variable) {
  for (const auto& b : plan.inputs)
    if (b.variable == variable) return &b;
  return nullptr;
}

std::string quantityOf(const phongcheck::BindingPlan& plan, const std::string& variable) {
  const auto* b = bindingOf(plan, variable);
  return b && b->quantity ? phongcheck::quantityName(*b->quantity) : "";
}

// Seen in a course project: a lamp array and a head light, each a struct
// array of one. Both were light 0, so a one-light scene lit the surface
// twice. Two sets of lights are two lights: the set declared second takes
// the indices after the first's.
TEST(Binding, TwoLightStructArraysAreTwoLightsNotOneTwice) {
  ProgramInterface interface;
  for (const char* base : {"u_LampSet", "u_headLight"})
    for (const char* field : {"pos", "diff"}) interface.uniforms.push_back({std::string(base) + "[0]." + field, GlslType::Vec3});
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_EQ(quantityOf(plan, "u_LampSet[0].pos"), "light[0].position_world");
  EXPECT_EQ(quantityOf(plan, "u_LampSet[0].diff"), "light[0].diffuse");
  EXPECT_EQ(quantityOf(plan, "u_headLight[0].pos"), "light[1].position_world");
  EXPECT_EQ(quantityOf(plan, "u_headLight[0].diff"), "light[1].diffuse");
  // Sets whose indices do not meet keep them (u_Lamp0Pos beside u_LampSet[1].pos).
  ProgramInterface apart;
  apart.uniforms = {{"u_Lamp0Pos", GlslType::Vec3}, {"u_LampSet[1].pos", GlslType::Vec3}};
  const auto kept = phongcheck::planBindings(apart, request());
  EXPECT_EQ(quantityOf(kept, "u_Lamp0Pos"), "light[0].position_world");
  EXPECT_EQ(quantityOf(kept, "u_LampSet[1].pos"), "light[1].position_world");
}

// Seen in an outside project (the textbook's style with specular added):
// the material named for what it is, each a listed name.
TEST(Binding, AMaterialNamedForWhatItIs) {
  ProgramInterface interface;
  interface.uniforms = {{"u_AmbientMat", GlslType::Vec3}, {"u_DiffuseMat", GlslType::Vec3}, {"u_SpecularMat", GlslType::Vec3},
                        {"u_Shininess", GlslType::Float}};
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_TRUE(plan.warnings.empty());
  EXPECT_EQ(quantityOf(plan, "u_AmbientMat"), "material.ambient");
  EXPECT_EQ(quantityOf(plan, "u_DiffuseMat"), "material.diffuse");
  EXPECT_EQ(quantityOf(plan, "u_SpecularMat"), "material.specular");
  EXPECT_EQ(quantityOf(plan, "u_Shininess"), "material.shininess");
}

// A light struct's on/off field under the names course code gives it.
TEST(Binding, ALightStructsIsLitFieldIsItsOnOffFlag) {
  ProgramInterface interface;
  interface.uniforms = {{"u_LampSet[0].isLit", GlslType::Float}, {"u_LampSet[1].isLit", GlslType::Float}, {"u_light0.lightOn", GlslType::Bool}};
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_EQ(quantityOf(plan, "u_LampSet[0].isLit"), "light[0].enabled");
  EXPECT_EQ(quantityOf(plan, "u_LampSet[1].isLit"), "light[1].enabled");
  EXPECT_EQ(quantityOf(plan, "u_light0.lightOn"), "light[2].enabled");  // a second set, after u_LampSet's two
}

// Switches per term (an outside project's `ambi_on`, `diff_on`, `spec_on`)
// left unbound stayed 0 and made every step black.
TEST(Binding, ALightStructsPerTermSwitchesAreItsOnOffFlags) {
  ProgramInterface interface;
  interface.uniforms = {{"u_LampSet[0].ambi_on", GlslType::Float}, {"u_LampSet[0].diff_on", GlslType::Float},
                        {"u_LampSet[1].spec_on", GlslType::Float}};
  const auto plan = phongcheck::planBindings(interface, request());
  EXPECT_EQ(quantityOf(plan, "u_LampSet[0].ambi_on"), "light[0].enabled");
  EXPECT_EQ(quantityOf(plan, "u_LampSet[0].diff_on"), "light[0].enabled");
  EXPECT_EQ(quantityOf(plan, "u_LampSet[1].spec_on"), "light[1].enabled");
}

}  // namespace
