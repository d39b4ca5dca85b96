// The scene loader: defaults, overrides, and a clear error (file, line, key) for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "scene/SceneJson.hpp"
#include "scene/SceneKeys.hpp"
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
  const auto s = loadSceneFromString(
      kGood, "good.yaml", {"resolution.spacing=0.025", "numerics.gamma=0.05", "fluid.0.max=[0.3, 0.5, 0.2]"});
  EXPECT_DOUBLE_EQ(s.spacing, 0.025);
  EXPECT_DOUBLE_EQ(s.numerics.gamma, 0.05);
  EXPECT_DOUBLE_EQ(s.fluid[0].max.x(), 0.3);
  EXPECT_THROW(loadSceneFromString(kGood, "good.yaml", {"resolution.spacing=-1"}), SceneError);
  // The PPE preconditioner: 0 is Jacobi alone, a coarse cell below one spacing is refused.
  EXPECT_DOUBLE_EQ(loadSceneFromString(kGood, "good.yaml", {"numerics.ppe_coarse_cell=0"}).numerics.ppe_coarse_cell,
                   0.0);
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

// overlap.around: the region is the probes' bounding box (a height probe's column from the
// floor to the highest water), grown by margin coarse spacings, clipped to the tank.
TEST(SceneLoader, OverlapAroundBuildsTheRegionAroundTheProbes) {
  std::string text = std::string(kGood) + "overlap: {spacing: 0.025, around: [P1, H1], margin: 2}\n";
  const auto s = loadSceneFromString(text, "around.yaml");
  ASSERT_TRUE(s.overlap);
  const Box& r = s.overlap->region;
  const double m = 2 * 0.05;
  EXPECT_DOUBLE_EQ(r.min.x(), 0.2 - m);  // H1's x
  EXPECT_DOUBLE_EQ(r.max.x(), 0.6 + m);  // P1's x
  EXPECT_DOUBLE_EQ(r.min.y(), 0.2 - m);  // P1's y
  EXPECT_DOUBLE_EQ(r.max.y(), 0.25 + m);
  EXPECT_DOUBLE_EQ(r.min.z(), 0.0);      // clipped to the floor
  EXPECT_DOUBLE_EQ(r.max.z(), 0.3 + m);  // the water's top
  // a margin that reaches past the tank is clipped to it
  const auto wide =
      loadSceneFromString(std::string(kGood) + "overlap: {spacing: 0.025, around: [P1], margin: 20}\n", "around.yaml");
  EXPECT_DOUBLE_EQ(wide.overlap->region.max.x(), 1.0);
  EXPECT_DOUBLE_EQ(wide.overlap->region.min.y(), 0.0);
}

// A region face between two planes of the fine lattice leaves a slab of no imaginary cell and a
// face with no inflow cell: the built region and a given one grow outward to the lattice
// (origin tank.min); a face already on a plane, or on the tank, is kept as written.
TEST(SceneLoader, OverlapRegionGrowsToTheFineLattice) {
  const auto built = loadSceneFromString(std::string(kGood) + "overlap: {spacing: 0.03, around: [P1, H1], margin: 2}\n",
                                         "around.yaml");
  const Box& r = built.overlap->region;
  EXPECT_NEAR(r.min.x(), 0.09, 1e-12);  // H1's 0.2 - 0.1, down to 3 x 0.03
  EXPECT_NEAR(r.max.x(), 0.72, 1e-12);  // P1's 0.6 + 0.1, up to 24 x 0.03
  EXPECT_NEAR(r.min.y(), 0.09, 1e-12);
  EXPECT_NEAR(r.max.y(), 0.36, 1e-12);
  EXPECT_NEAR(r.max.z(), 0.42, 1e-12);  // the water's 0.3 + 0.1, up to 14 x 0.03
  EXPECT_EQ(r.min.z(), 0.0);
  const auto given = loadSceneFromString(
      std::string(kGood) + "overlap: {spacing: 0.03, region: {min: [0.1, 0.0, 0.0], max: [0.81, 0.5, 0.6]}}\n",
      "region.yaml");
  const Box& g = given.overlap->region;
  EXPECT_NEAR(g.min.x(), 0.09, 1e-12);
  EXPECT_NEAR(g.max.x(), 0.81, 1e-12);
  EXPECT_EQ(g.max.x(), 0.81);  // on a plane (27 x 0.03): as written, to the bit
  EXPECT_EQ(g.max.y(), 0.5);   // the tank's wall, not on the lattice: kept
  EXPECT_EQ(g.max.z(), 0.6);
}

TEST(SceneLoader, OverlapAroundNamesAProbeOrTheLineAndKeyAreGiven) {
  const std::string base = std::string(kGood) + "overlap:\n  spacing: 0.025\n";
  auto bad = [&](const std::string& tail) {
    try {
      loadSceneFromString(base + tail, "around.yaml");
    } catch (const SceneError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted: " << tail;
    return SceneError("", 0, "", "");
  };
  const auto unknown = bad("  around: [P1, H7]\n");
  EXPECT_EQ(unknown.key(), "overlap.around[1]");
  EXPECT_EQ(unknown.line(), 17);
  EXPECT_NE(std::string(unknown.what()).find("H7"), std::string::npos);
  EXPECT_EQ(bad("  around: [P1]\n  region: {min: [0.0, 0.0, 0.0], max: [0.5, 0.5, 0.3]}\n").key(), "overlap.around");
  EXPECT_EQ(bad("  band_layers: 2\n").key(), "overlap");
  EXPECT_EQ(bad("  around: []\n").key(), "overlap.around");
  // a region built too thin for its band is refused as a given one would be, with the box it built
  const auto thin = bad("  around: [P1]\n  margin: 0.5\n");
  EXPECT_EQ(thin.key(), "overlap.around");
  EXPECT_NE(std::string(thin.what()).find("built:"), std::string::npos);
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

// The key table (scene/SceneKeys.cpp): the loader enforces every row's range and words, and
// what sceneToJson prints (run.json, `overmps check`) loads back to the same scene.
namespace {
const std::string kWithOverlap = std::string(kGood) + R"(overlap:
  spacing: 0.025
  region: {min: [0.45, 0.0, 0.0], max: [0.85, 0.5, 0.4]}
)";

nlohmann::ordered_json valueAfterSet(const SceneKey& k, const std::string& value) {
  return sceneKeyValue(k, loadSceneFromString(kWithOverlap, "good.yaml", {k.path + "=" + value}));
}

std::string text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// Values just outside a range, and one inside that is not the key's default.
std::pair<std::vector<double>, double> probeValues(const SceneKey& k, double dflt) {
  using K = Range::Kind;
  const auto& r = k.range;
  switch (r.kind) {
    case K::Positive:
      return {{0.0, -1.0}, dflt > 0 ? 1.1 * dflt : 1e-4};
    case K::NonNegative:
      return {{-1e-3}, dflt > 0 ? 1.1 * dflt : 1e-4};
    case K::Closed:
      return {{r.lo - 1, r.hi + 1}, std::floor((r.lo + r.hi) / 2) == dflt ? r.lo : std::floor((r.lo + r.hi) / 2)};
    case K::Open:
      return {{r.lo, r.hi}, 0.25 * r.lo + 0.75 * r.hi};
    case K::PositiveAtMost:
      return {{0.0, 2 * r.hi}, 0.5 * r.hi};
    case K::ZeroOrAtLeast:
      return {{r.lo / 2, -1.0}, dflt == 0 ? r.lo : 0.0};
    default:
      return {{}, dflt};
  }
}
}  // namespace

TEST(SceneKeys, EveryRowHasAMeaningAndItsSectionBeforeIt) {
  std::set<std::string> seen{""};
  for (const auto& k : sceneKeys()) {
    EXPECT_FALSE(k.meaning.empty()) << k.path;
    EXPECT_TRUE(seen.count(k.parent())) << k.path << " comes before its section " << k.parent();
    EXPECT_TRUE(seen.insert(k.path).second) << k.path << " is in the table twice";
  }
}

TEST(SceneKeys, EveryNumberIsCheckedAgainstItsRange) {
  int checked = 0;
  for (const auto& k : sceneKeys()) {
    const bool isInt = std::holds_alternative<Field<int>>(k.value);
    if (!isInt && !std::holds_alternative<Field<double>>(k.value)) continue;
    if (k.range.kind == Range::Kind::Any) continue;
    const double dflt =
        sceneKeyValue(k, k.required ? loadSceneFromString(kWithOverlap, "g.yaml") : defaultScene()).get<double>();
    const auto [bad, good] = probeValues(k, dflt);
    for (double b : bad) {
      const std::string v = isInt ? std::to_string(long(b)) : text(b);
      try {
        loadSceneFromString(kWithOverlap, "good.yaml", {k.path + "=" + v});
        ADD_FAILURE() << k.path << " accepted " << v << " outside " << k.range.describe();
      } catch (const SceneError& e) {
        EXPECT_EQ(e.key(), k.path) << e.what();
        EXPECT_NE(std::string(e.what()).find("must"), std::string::npos) << e.what();
      }
    }
    const std::string v = isInt ? std::to_string(long(good)) : text(good);
    EXPECT_NEAR(valueAfterSet(k, v).get<double>(), good, 1e-6 * std::abs(good)) << k.path << "=" << v;
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(SceneKeys, ModesAreWordsOfTheTable) {
  int modes = 0;
  for (const auto& k : sceneKeys()) {
    const auto* c = std::get_if<Choice>(&k.value);
    if (!c) continue;
    ++modes;
    for (const auto& w : c->choices) EXPECT_EQ(valueAfterSet(k, w), w) << k.path;
    try {
      loadSceneFromString(kWithOverlap, "good.yaml", {k.path + "=sideways"});
      ADD_FAILURE() << k.path << " accepted 'sideways'";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), k.path);
      EXPECT_NE(std::string(e.what()).find("must be '" + c->choices[0] + "'"), std::string::npos) << e.what();
    }
  }
  // numerics.gradient, .source, .shifting, .wall_pressure, .obstacle_walls, .free_surface,
  // .artificial_viscosity_form, output.vtk_precision, overlap.gradient, .virtual_neighbour,
  // .band, .exchange, .crossing, .exchange_cells, .fill, .birth_placement
  EXPECT_EQ(modes, 16);
  EXPECT_EQ(loadSceneFromString(kGood, "g.yaml", {"numerics.gradient=conservative"}).numerics.gradient,
            Gradient::Conservative);
}

TEST(SceneKeys, TheResolvedSceneLoadsBackToItself) {
  // Non-default values in every section, so that a key the loader skipped would show.
  const std::vector<std::string> sets{
      "physics.density=998", "geometry.tank.open_top=false", "time.courant=0.3",       "output.checkpoint_steps=7",
      "numerics.gamma=0.02", "numerics.gradient=difference", "numerics.wall_layers=4", "overlap.band=paper",
      "overlap.chi0=0.4",    "overlap.max_dt=2e-4"};
  auto first = sceneToJson(loadSceneFromString(kWithOverlap, "good.yaml", sets));
  first.erase("file");
  const auto again = sceneToJson(loadSceneFromString(first.dump(), "resolved.yaml"));
  auto second = again;
  second.erase("file");
  EXPECT_EQ(first, second);
  EXPECT_EQ(first["overlap"]["band"], "paper");
  EXPECT_EQ(first["geometry"]["tank"]["open_top"], false);
}

TEST(SceneKeys, ListsOfWordsAreBitsInTheTablesOrder) {
  const auto dflt = sceneToJson(loadSceneFromString(kGood, "g.yaml"));
  EXPECT_EQ(dflt["output"]["vtk_types"], nlohmann::ordered_json({"fluid"}));
  EXPECT_EQ(dflt["output"]["vtk_fields"].size(), 6u);
  EXPECT_EQ(dflt["output"]["vtk_precision"], "float32");
  const auto s = loadSceneFromString(kGood, "g.yaml", {"output.vtk_types=[wall, fluid]", "output.vtk_fields=[]"});
  EXPECT_EQ(s.vtk_types, vtkTypeBit(Kind::Fluid) | vtkTypeBit(Kind::Wall));
  EXPECT_EQ(s.vtk_fields, 0u);
  EXPECT_EQ(sceneToJson(s)["output"]["vtk_types"], nlohmann::ordered_json({"fluid", "wall"}));
  auto refused = [](const std::string& set) {
    try {
      loadSceneFromString(kGood, "g.yaml", {set});
    } catch (const SceneError& e) {
      return e.key() + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_NE(refused("output.vtk_types=[]").find("output.vtk_types: "), std::string::npos);
  EXPECT_NE(refused("output.vtk_types=[]").find("must not be empty"), std::string::npos);
  EXPECT_NE(refused("output.vtk_types=[fluid, fluid]").find("output.vtk_types[1]: "), std::string::npos);
  EXPECT_NE(refused("output.vtk_types=[fluid, fluid]").find("given twice"), std::string::npos);
  EXPECT_NE(refused("output.vtk_types=[water]").find("is none of: fluid, wall, dummy"), std::string::npos);
  EXPECT_NE(refused("output.vtk_fields=pressure").find("expected a list of words"), std::string::npos);
}
