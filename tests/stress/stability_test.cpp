// The stability suite (issue 7): still water for 10 s, the time step swept on the dam break,
// harder impacts, overlapping runs. Every run must keep the contract of expectCleanRun (it
// completes, or stops with exit 3 and a reason; never garbage in probes.csv; no particle lost
// uncounted); a run that completes must stay within bounds, each set from a measurement stated
// beside it (2026-12-12, this 2-core machine, one thread; docs/validation.md "Stability").
// Those figures are of the plain method (before issue 12's defaults: numerics.free_surface
// dirichlet, no artificial viscosity, no wall guard); where the defaults were measured since,
// the comment says "defaults".
// What the solver does not manage yet is a test that demands it, listed as a known failure
// (ctest label known-failure, tests/stress/CMakeLists.txt).
#include "stability_runs.hpp"

using namespace stress;

namespace {
constexpr double kRhoG = 1000.0 * 9.8;
const Sane kSane{1.0e6, 2.0};  // 1 MPa is 100 m of water; the tanks are 1 m tall

// ---------------------------------------------------------------------------------------------
// Still water, 0.4 m deep, 10 s.

/// Bounds of still water once a run has completed: its largest (spurious) speed, the noise of
/// the floor probe (z = 0.05 m) against rho g h, the drift of the level gauge, particles in
/// the walls (how many at once, how deep past the face).
struct StillBounds {
  double speed, floor_sd, floor_mean_rel, level_dev, level_end, penetrations, depth;
};

void expectStillWater(const Run& r, bool mustComplete, const StillBounds& b) {
  expectCleanRun(r, 10.0, kSane);
  if (mustComplete) {
    ASSERT_EQ(r.rc, 0) << "stopped at t = " << r.info["end_time"] << ": " << r.info["diverged"];
  }
  if (r.rc != 0) return;
  const double rgh = kRhoG * (0.4 - 0.05);
  EXPECT_LT(r.info["max_speed"].get<double>(), b.speed);
  EXPECT_LT(stddev(r, "floor", 1.0, 10.0), b.floor_sd);
  EXPECT_NEAR(mean(r, "floor", 1.0, 10.0), rgh, b.floor_mean_rel * rgh);
  EXPECT_LT(maxDeviation(r, "level", 0.4), b.level_dev);
  EXPECT_NEAR(mean(r, "level", 9.5, 10.0), 0.4, b.level_end);
  EXPECT_LE(r.info["penetrations"]["max"].get<double>(), b.penetrations);
  EXPECT_LT(r.info["penetrations"]["max_depth"].get<double>(), b.depth);
  EXPECT_EQ(r.info["lost"]["above_roof"]["max"].get<int>(), 0);
  EXPECT_EQ(r.info["lost"]["through_walls"].get<int>(), 0);
}

// At 0.05 m with the step capped at 1 ms (the solver's default) over 10 s, measured: largest
// speed 0.54 m/s (at 4.3 s), floor probe 3 323 Pa on average (-3.1 % of rho g h = 3 430) with a
// standard deviation of 24 Pa over 1-10 s, level gauge within 0.066 m of 0.4 m (0.390 m over
// the last 0.5 s), at most 8 particles in walls at once, the deepest 0.014 m (0.28 l0) past the
// face. The bounds leave about 1.5-2 times the measured value.
const StillBounds kCoarse{0.8, 50.0, 0.05, 0.1, 0.03, 20, 0.025};
}  // namespace

// hydrostatic.yaml with time.max_dt = 1 ms: 10 000 steps, 65 s of CPU.
TEST(StillWater, CoarseStaysAtRestForTenSeconds) {
  const auto r = runScene("still-coarse", kCases + "/hydrostatic.yaml",
                          "--end-time 10 --set output.vtk_interval=0 --set time.max_dt=1e-3");
  expectStillWater(r, true, kCoarse);
}

// hydrostatic.yaml as shipped (time.max_dt = 2 ms). Defaults, to 20 s (2026-12-17): holds,
// largest speed after 0.5 s 0.056 m/s, floor +2.6 % of rho g h, level 0.395-0.404 m, none in
// walls (docs/validation.md, "Numerics: the variants"). Plain method: the largest speed grows from
// 0.1 m/s (1 s) to 0.24 m/s (2.6 s), then the column collapses (surface flags spread inward,
// the pressure goes) and falls through the floor: the first particle is through at 3.132 s,
// more than 1 % at 3.142 s, where the run stops (318 in walls). 9 s of CPU. With
// numerics.collision_distance = 0.75 it holds the 10 s (0.26 m/s, floor standard deviation
// 16.6 Pa).
TEST(StillWater, CoarseAtTwoMillisecondsHoldsOrStopsCleanly) {
  const auto r =
      runScene("still-coarse-2ms", kCases + "/hydrostatic.yaml", "--end-time 10 --set output.vtk_interval=0");
  expectStillWater(r, false, kCoarse);
}

// 0.025 m (16 layers) in a tank of half the length and width (still-water-fine.yaml), step
// 1 ms. Defaults: see docs/validation.md. Plain method: the largest speed grows from 0.07 m/s (0.5 s) to 0.19 m/s (1.5
// s), then the column collapses as at 2 ms above: the first particle is through the floor at 2.030 s, the run stops
// at 2.046 s (308 in walls). 24 s of CPU. With a 0.5 ms step it collapses at 2.2 s; in hydrostatic.yaml's full tank at
// 0.025 m the speed reaches 0.66 m/s at 3 s. With numerics.collision_distance = 0.75 it holds the 10 s: 0.27 m/s, floor
// -1.4 % with a standard deviation of 20.5 Pa, level within 0.025 m, 8 in walls 0.003 m deep (132 s of CPU).
TEST(StillWater, FineHoldsOrStopsCleanly) {
  const auto r = runScene("still-fine", kScenes + "/still-water-fine.yaml", "");
  expectStillWater(r, false, kCoarse);
}

// What issue 7 asks: the fine column at rest for 10 s, within the coarse bounds. Defaults, to
// 20 s (2026-12-17): holds, largest speed after 0.5 s 0.087 m/s, floor +1.0 %, level
// 0.396-0.409 m, none in walls.
TEST(StillWater, FineStaysAtRestForTenSeconds) {
  const auto r = runScene("still-fine-strict", kScenes + "/still-water-fine.yaml", "");
  expectStillWater(r, true, kCoarse);
}

// ---------------------------------------------------------------------------------------------
// The time step on the dam break (dambreak-05.yaml: kleefsman-uni-coarse at 0.05 m) to the P1
// impact, 0.5 s. dt = min(max_dt, C l0 / max|u|): at rest the cap sets it, in the flow (up to
// 3.9 m/s) the Courant number C once C l0 / u < max_dt.

namespace {
struct StepCase {
  const char* name;
  double courant, max_dt;
  bool clean;  // measured: ran to 0.5 s with no particle through a wall (then it must again)
  const char* measured;
};

// Measured (one thread): with the cap lifted to 10 ms (the Courant rule sets dt from about
// 0.05 s on) C = 0.1 completes but loses 14 particles through the floor, and from C = 0.2 on
// more than 1 % go through the floor under the front (x = 1.5-1.8 m) and the run stops; the
// caps up to 2 ms run clean, 5 ms completes losing 38.
const StepCase kStepCases[] = {
    {"courant_0_1", 0.1, 1e-2, false,
     "completes; 14 through the floor (the first at 0.393 s), 72 in walls, particle pressure up to 151 kPa, 12 s CPU"},
    {"courant_0_2", 0.2, 1e-2, false, "stops at 0.497 s (52 through walls, the first at 0.353 s), 7 s CPU"},
    {"courant_0_3", 0.3, 1e-2, false, "stops at 0.464 s (the first through at 0.330 s), 4 s CPU"},
    {"courant_0_4", 0.4, 1e-2, false, "stops at 0.413 s (the first through at 0.307 s), 3 s CPU"},
    {"courant_0_5", 0.5, 1e-2, false, "stops at 0.412 s (the first through at 0.319 s), 3 s CPU"},
    {"max_dt_0_5ms", 0.2, 5e-4, true, "speed 3.91 m/s, P1 34.2 kPa, 10 in walls 0.022 m deep, 45 s CPU"},
    {"max_dt_1ms", 0.2, 1e-3, true, "speed 3.90 m/s, P1 40.2 kPa, 14 in walls 0.021 m deep, 23 s CPU"},
    {"max_dt_2ms", 0.2, 2e-3, true, "speed 3.70 m/s, P1 7.4 kPa, 18 in walls 0.030 m deep, 12 s CPU"},
    {"max_dt_5ms", 0.2, 5e-3, false, "completes; 38 through the floor (the first at 0.330 s), P1 4.0 kPa, 7 s CPU"},
};

void PrintTo(const StepCase& c, std::ostream* os) {
  *os << c.name << " (courant " << c.courant << ", max_dt " << c.max_dt << ")";
}

class DamBreakStep : public ::testing::TestWithParam<StepCase> {};
}  // namespace

// A completed run: speed below 8 m/s (measured at most 3.91: the front of a 0.55 m column,
// 2 sqrt(g H) = 4.6 m/s); every fluid particle's pressure below 500 kPa (measured at most
// 151 kPa) and P1 below 150 kPa (measured at most 40.2). A clean one besides: nothing through
// a wall, at most 40 particles in walls (measured 18), none deeper than l0 past the face
// (measured 0.6 l0).
TEST_P(DamBreakStep, BoundedOrStopsCleanly) {
  const auto& c = GetParam();
  const auto r =
      runScene(std::string("step-") + c.name, kScenes + "/dambreak-05.yaml",
               "--set time.courant=" + std::to_string(c.courant) + " --set time.max_dt=" + std::to_string(c.max_dt));
  SCOPED_TRACE(c.measured);
  expectCleanRun(r, 0.5, kSane);
  if (c.clean) {
    ASSERT_EQ(r.rc, 0) << "measured: " << c.measured;
  }
  if (r.rc != 0) return;
  EXPECT_LT(r.info["max_speed"].get<double>(), 8.0);
  EXPECT_LT(r.info["max_pressure"].get<double>(), 5.0e5);
  EXPECT_LT(maxOf(r, "P1"), 1.5e5);
  if (!c.clean) return;
  EXPECT_EQ(r.info["lost"]["through_walls"].get<int>(), 0);
  EXPECT_LE(r.info["penetrations"]["max"].get<int>(), 40);
  EXPECT_LT(r.info["penetrations"]["max_depth"].get<double>(), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Sweep, DamBreakStep, ::testing::ValuesIn(kStepCases),
                         [](const auto& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------------------------------------
// Harder impacts than the paper's, at 0.05 m.

namespace {
/// A violent run: it completes with the fastest fluid particle and the highest pressure of any
/// fluid particle bounded (about 2 and 4 times the largest measured), or stops cleanly. `strict`
/// (what issue 7 asks): it completes with no particle through a wall, at most 40 in walls at
/// once and none deeper than l0 past the face (the dam break's bounds).
void expectImpactBounded(const Run& r, double end_time, bool strict, double speed, double pressure) {
  expectCleanRun(r, end_time, kSane);
  if (strict) {
    ASSERT_EQ(r.rc, 0) << "stopped at t = " << r.info["end_time"] << ": " << r.info["diverged"];
  }
  if (r.rc != 0) return;
  EXPECT_LT(r.info["max_speed"].get<double>(), speed);
  EXPECT_LT(r.info["max_pressure"].get<double>(), pressure);
  if (!strict) return;
  EXPECT_EQ(r.info["lost"]["through_walls"].get<int>(), 0);
  EXPECT_LE(r.info["penetrations"]["max"].get<int>(), 40);
  EXPECT_LT(r.info["penetrations"]["max_depth"].get<double>(), 0.05);
}
}  // namespace

// tall-column.yaml: the MARIN tank and box with a column 0.8 m tall (0.55 in the paper), to 1 s.
// Measured: it completes, but from t = 0.867 s the run-up on the far wall pushes particles
// through it (the first at z = 0.64 m): 10 lost so, 98 in walls at most, 0.152 m deep; 9 above
// the roof at most; P1 58.8 kPa, particle pressure up to 82 kPa (0.43 s), speed 5.62 m/s.
// 71 s of CPU. With numerics.collision_distance = 0.75 none goes through (29 in walls at most,
// but 0.062 m deep). Defaults (2026-12-17): completes, none through or in walls, speed
// 4.19 m/s, particle pressure up to 27.1 kPa.
TEST(Impact, TallColumnBoundedOrStopsCleanly) {
  const auto r = runScene("tall", kScenes + "/tall-column.yaml", "");
  expectImpactBounded(r, 1.0, false, 12.0, 3.5e5);
}

TEST(Impact, TallColumnKeepsEveryParticleInTheTank) {
  const auto r = runScene("tall-strict", kScenes + "/tall-column.yaml", "");
  expectImpactBounded(r, 1.0, true, 12.0, 3.5e5);
}

// overturn.yaml: no box, a 0.8 m column in a slab 0.2 m wide, to 2 s: the front hits the far
// wall at about 0.55 s, runs up it and falls back. Measured: from t = 0.684 s particles of the
// front go through the floor (the first at x = 0.40 m); at 0.944 s more than 1 % have, and the
// run stops (105 in walls at most). 17 s of CPU. With numerics.collision_distance = 0.75 (pairs
// collide where a fluid particle passes between four wall particles, 0.71 l0 from each) it
// completes clean: speed 4.5 m/s, particle pressure 58.9 kPa, at most 4 in walls 0.0125 m deep
// (37 s of CPU, 6 times the collisions). Defaults (2026-12-17): completes, none through or in
// walls, speed 3.69 m/s, particle pressure up to 8.6 kPa.
TEST(Impact, OverturnBoundedOrStopsCleanly) {
  const auto r = runScene("overturn", kScenes + "/overturn.yaml", "");
  expectImpactBounded(r, 2.0, false, 10.0, 3.0e5);
}

TEST(Impact, OverturnKeepsEveryParticleInTheTank) {
  const auto r = runScene("overturn-strict", kScenes + "/overturn.yaml", "");
  expectImpactBounded(r, 2.0, true, 10.0, 3.0e5);
}

// ---------------------------------------------------------------------------------------------
// Overlapping runs: fine particles born and removed stay within bounds, the fine pressure at
// the truncated boundary stays bounded.

namespace {
/// The fine level's books balance (final = initial + births - removals), its fluid count stays
/// within 10 % over a full region's lattice count (births placed birth_clearance l_f apart
/// could overfill it; measured +0.0 % in still water), and its probes stay below `pressure`.
void expectFineLevelBounded(const Run& r, double region_volume, double lf, double pressure,
                            const std::vector<std::string>& fine_probes) {
  const auto& o = r.info["overlap"];
  const auto& f = o["fine_particles"];
  EXPECT_EQ(f["fluid_final"].get<long>(),
            f["fluid_initial"].get<long>() + o["births"].get<long>() - o["removals"].get<long>());
  EXPECT_LE(f["fluid_max"].get<double>(), 1.1 * region_volume / std::pow(lf, 3));
  for (const auto& name : fine_probes) EXPECT_LT(maxDeviation(r, name, 0.0), pressure) << name;
}
}  // namespace

// overlap-still.yaml: hydrostatic-overlap.yaml (0.05 m, a fine region of 0.025 m under the
// surface, step 2 ms) with probes in the imaginary cells of two truncated faces, 2 s.
// Measured (2026-12-25; birth_clearance 0.6 or 0.8, either placement, alike): fine fluid
// count 1 721-1 728 every 0.01 s against 1 728 for the full region (-0.4 %), 8 births and 10
// removals, largest speed 0.059 m/s, none in a wall; over 0.2-2 s floor 3 382 +- 1 Pa (rho g h
// 3 430), band_side 2 930 +- 2 (2 940), band_top 1 369 +- 19 (1 372). The 20 kPa bound catches
// an explosion, the count bounds a fine level that fills or drains. 37 s of CPU.
TEST(Overlap, StillWaterFineLevelStaysBounded) {
  const auto r = runScene("overlap-still", kScenes + "/overlap-still.yaml", "");
  expectCleanRun(r, 2.0, kSane);
  ASSERT_EQ(r.rc, 0);
  const double full = 0.3 * 0.3 * 0.3 / std::pow(0.025, 3);
  for (const auto& h : r.info["overlap"]["history"])
    EXPECT_NEAR(h[1].get<double>(), full, 0.06 * full) << "t = " << h[0];
  expectFineLevelBounded(r, 0.3 * 0.3 * 0.3, 0.025, 2.0e4, {"floor", "band_side", "band_top"});
  EXPECT_LT(r.info["max_speed"].get<double>(), 6.0);
  EXPECT_LE(r.info["penetrations"]["max"].get<int>(), 10);
  EXPECT_LT(r.info["penetrations"]["max_depth"].get<double>(), 0.0125);  // 0.5 l_f; measured 0.0003
}

// overlap-overturn.yaml to 0.65 s: the overturn slab with a fine region (0.025 m) at the far
// wall; the front enters the region through its truncated face from 0.42 s on. Measured under
// the defaults (2026-12-21): 765 births, no removal, the fine volume within 0.23 % of the coarse
// water in the region after every coarse step while the fine level holds 200 particles.
TEST(Overlap, DamBreakThroughTheRegionStaysBounded) {
  const auto r = runScene("overlap-overturn", kScenes + "/overlap-overturn.yaml", "--end-time 0.65");
  expectCleanRun(r, 0.65, kSane);
  ASSERT_EQ(r.rc, 0);
  const auto& o = r.info["overlap"];
  EXPECT_GT(o["births"].get<long>(), 500);
  EXPECT_LT(o["volume_drift"]["max_abs"].get<double>(), 0.02);  // issue 13's 2 %; measured 0.23 %
  expectFineLevelBounded(r, 1.0 * 0.2 * 0.7, 0.025, 1.0e5, {"band", "wall_low"});
  EXPECT_LT(r.info["max_speed"].get<double>(), 10.0);
}
