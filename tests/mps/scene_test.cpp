// The scene loader: defaults, overrides, and a clear error (file, line, key) for bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "scene/SceneLoader.hpp"

using namespace overmps;

namespace {
const char* kGood = R"(name: t
physics: {density: 1000.0, viscosity: 1.0e-6, gravity: [0.0, 0.0, -9.8]}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.0, 0.5, 0.6], open_top: true}
  obstacles:
    - {min: [0.6, 0.1, 0.0], max: [0.7, 0.3, 0.2]}
fluid:
  - {min: [0.0, 0.0, 0.0], max: [0.4, 0.5, 0.3]}
resolution: {spacing: 0.05}
time: {end: 1.0}
probes:
  pressure: {P1: [0.6, 0.2, 0.05]}
  height: {H1: [0.2, 0.25]}
output: {vtk_interval: 0.1}
)";

/// Replaces `from` by `to` in the good scene, expects a SceneError, returns it.
SceneError badScene(const std::string& from, const std::string& to) {
  std::string text = kGood;
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  try {
    loadSceneFromString(text, "bad.yaml");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << to;
  return SceneError("", 0, "", "");
}
}  // namespace

TEST(SceneLoader, ReadsTheKeysAndFillsDefaults) {
  const auto s = loadSceneFromString(kGood, "good.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.spacing, 0.05);
  EXPECT_DOUBLE_EQ(s.courant, 0.2);  // default
  EXPECT_DOUBLE_EQ(s.numerics.gamma, 0.01);
  ASSERT_EQ(s.pressure_probes.size(), 1u);
  EXPECT_EQ(s.pressure_probes[0].name, "P1");
  ASSERT_EQ(s.height_probes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.height_probes[0].y, 0.25);
  EXPECT_EQ(s.obstacles.size(), 1u);
}

TEST(SceneLoader, OverridesApplyBeforeValidation) {
  const auto s = loadSceneFromString(kGood, "good.yaml", {"resolution.spacing=0.025", "numerics.gamma=0.05",
                                                          "fluid.0.max=[0.3, 0.5, 0.2]"});
  EXPECT_DOUBLE_EQ(s.spacing, 0.025);
  EXPECT_DOUBLE_EQ(s.numerics.gamma, 0.05);
  EXPECT_DOUBLE_EQ(s.fluid[0].max.x(), 0.3);
  EXPECT_THROW(loadSceneFromString(kGood, "good.yaml", {"resolution.spacing=-1"}), SceneError);
  // The PPE preconditioner: 0 is Jacobi alone, a coarse cell below one spacing is refused.
  EXPECT_DOUBLE_EQ(loadSceneFromString(kGood, "good.yaml", {"numerics.ppe_coarse_cell=0"}).numerics.ppe_coarse_cell, 0.0);
  try {
    loadSceneFromString(kGood, "good.yaml", {"numerics.ppe_coarse_cell=0.5"});
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "numerics.ppe_coarse_cell");
  }
  EXPECT_THROW(loadSceneFromString(kGood, "good.yaml", {"numerics.ppe_coarse_size=0"}), SceneError);
  EXPECT_THROW(loadSceneFromString(kGood, "good.yaml", {"novalue"}), SceneError);
}

TEST(SceneLoader, UnknownKeyIsNamedWithLineAndSuggestion) {
  auto e = badScene("resolution:", "resolutoin:");
  EXPECT_EQ(e.key(), "resolutoin");
  EXPECT_EQ(e.line(), 9);
  EXPECT_NE(std::string(e.what()).find("did you mean 'resolution'"), std::string::npos) << e.what();
  EXPECT_EQ(e.file(), "bad.yaml");
}

TEST(SceneLoader, NestedUnknownKey) {
  auto e = badScene("open_top: true", "open_tip: true");
  EXPECT_EQ(e.key(), "geometry.tank.open_tip");
  EXPECT_EQ(e.line(), 4);
}

TEST(SceneLoader, WrongTypes) {
  EXPECT_EQ(badScene("spacing: 0.05", "spacing: fine").key(), "resolution.spacing");
  EXPECT_EQ(badScene("open_top: true", "open_top: maybe").key(), "geometry.tank.open_top");
  EXPECT_EQ(badScene("P1: [0.6, 0.2, 0.05]", "P1: [0.6, 0.2]").key(), "probes.pressure.P1");
  EXPECT_EQ(badScene("end: 1.0", "end: .nan").key(), "time.end");
}

TEST(SceneLoader, NonPositiveSizes) {
  auto e = badScene("spacing: 0.05", "spacing: 0");
  EXPECT_EQ(e.key(), "resolution.spacing");
  EXPECT_EQ(e.line(), 9);
  EXPECT_EQ(badScene("end: 1.0", "end: -2").key(), "time.end");
  EXPECT_EQ(badScene("max: [0.4, 0.5, 0.3]", "max: [0.0, 0.5, 0.3]").key(), "fluid[0]");
}

TEST(SceneLoader, FluidOutsideTheTankOrInAnObstacle) {
  auto e = badScene("max: [0.4, 0.5, 0.3]", "max: [1.4, 0.5, 0.3]");
  EXPECT_EQ(e.key(), "fluid[0]");
  EXPECT_EQ(e.line(), 8);
  auto o = badScene("max: [0.4, 0.5, 0.3]", "max: [0.65, 0.5, 0.3]");
  EXPECT_EQ(o.key(), "fluid[0]");
  EXPECT_NE(std::string(o.what()).find("obstacle"), std::string::npos);
}

TEST(SceneLoader, ProbesOutsideTheTankOrInsideAnObstacle) {
  EXPECT_EQ(badScene("P1: [0.6, 0.2, 0.05]", "P1: [1.6, 0.2, 0.05]").key(), "probes.pressure.P1");
  EXPECT_EQ(badScene("P1: [0.6, 0.2, 0.05]", "P1: [0.65, 0.2, 0.05]").key(), "probes.pressure.P1");
  EXPECT_EQ(badScene("H1: [0.2, 0.25]", "H1: [0.2, 0.75]").key(), "probes.height.H1");
}

TEST(SceneLoader, MissingRequiredKeyAndMissingFile) {
  EXPECT_EQ(badScene("time: {end: 1.0}", "time: {courant: 0.2}").key(), "time.end");
  try {
    loadScene("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/scene.yaml");
  }
}

TEST(SceneLoader, YamlSyntaxErrorNamesTheLine) {
  auto e = badScene("resolution: {spacing: 0.05}", "resolution: {spacing: 0.05");
  EXPECT_GE(e.line(), 9);
  EXPECT_NE(std::string(e.what()).find("YAML"), std::string::npos);
}
