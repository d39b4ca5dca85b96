// The overlapping technique: the covered length of eqs. (12)-(15), and one-way coupling.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "overlap/CoveredLength.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"

using namespace overmps;

namespace {
/// The test oracle: the overlap of eqs. (12)-(15) as one formula,
/// l = max(0, min(x_r, x_c + R) - max(x_l, x_c - R)) (FACTS.md, "Reading notes").
double coveredLengthDirect(double x_l, double x_r, double x_c, double R) {
  return std::max(0.0, std::min(x_r, x_c + R) - std::max(x_l, x_c - R));
}
}  // namespace

// Hand-computed cases, one per branch; coarse cube half-edge R = 0.02, cell half-edge r = 0.01.
TEST(CoveredLength, EachBranchOfTheText) {
  const double R = 0.02;
  // d_min >= R: the cell [0.03, 0.05] lies beyond the cube [-0.02, 0.02].
  EXPECT_DOUBLE_EQ(coveredLength(0.03, 0.05, 0.0, R), 0.0);
  EXPECT_DOUBLE_EQ(coveredLength(-0.05, -0.03, 0.0, R), 0.0);
  // one side, d_max > R: cell [0.01, 0.03] sticks out; covered 0.02 - 0.01 = 0.01 (= R + r - d).
  EXPECT_NEAR(coveredLength(0.01, 0.03, 0.0, R), 0.01, 1e-15);
  EXPECT_NEAR(coveredLength(-0.035, -0.015, 0.0, R), 0.005, 1e-15);
  // one side, d_max <= R: cell [0.0, 0.02] inside the cube: 2r.
  EXPECT_NEAR(coveredLength(0.0, 0.02, 0.0, R), 0.02, 1e-15);
  EXPECT_NEAR(coveredLength(0.002, 0.018, 0.0, R), 0.016, 1e-15);
  // straddling, d_max > R: cell [-0.005, 0.025]: R + d_min = 0.02 + 0.005.
  EXPECT_NEAR(coveredLength(-0.005, 0.025, 0.0, R), 0.025, 1e-15);
  // straddling, d_max <= R: cell [-0.01, 0.01]: 2r.
  EXPECT_NEAR(coveredLength(-0.01, 0.01, 0.0, R), 0.02, 1e-15);
}

TEST(CoveredLength, EqualsTheDirectOverlapFormula) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  for (int k = 0; k < 20000; ++k) {
    const double xl = u(rng), xc = u(rng), R = 0.02, r = 0.01;
    EXPECT_NEAR(coveredLength(xl, xl + 2 * r, xc, R), coveredLengthDirect(xl, xl + 2 * r, xc, R), 1e-15)
        << xl << " " << xc;
  }
}

// The coarse particles of an overlapping run equal, bit for bit, those of the same scene
// run without `overlap:` (fixed thread count): fine particles never act on coarse ones.
TEST(Overlap, CoarseLevelIsUntouchedByTheFineOne) {
  const std::string base = std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml";
  Scene withFine = loadScene(base, {"time.end=0.05"});
  Scene alone = withFine;
  alone.overlap.reset();
  Simulation a(withFine), b(alone);
  ASSERT_NE(a.fine(), nullptr);
  for (int k = 0; k < 8; ++k) {
    const double dt = a.nextDt();
    ASSERT_EQ(dt, b.nextDt());
    ASSERT_TRUE(a.step(dt));
    ASSERT_TRUE(b.step(dt));
  }
  const auto& pa = a.coarse().particles();
  const auto& pb = b.coarse().particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_EQ(pa.pos[i], pb.pos[i]) << i;
    ASSERT_EQ(pa.vel[i], pb.vel[i]) << i;
    ASSERT_EQ(pa.p[i], pb.p[i]) << i;
  }
  EXPECT_GT(a.fine()->particles().count(Kind::Fluid), 0u);
}
