// The height gauge (probes/ProbeSampler.hpp): exact on a resting lattice at every whole footprint
// width; on a lattice stretched past it, a wider footprint ripples less (a regular lattice of
// 1.2 spacings moving past the gauge: 25 % of the level at width 1, 12 % at width 2, by hand).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "probes/ProbeSampler.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"

using namespace overmps;

namespace {
Scene still(double width) {
  return loadScene(std::string(OVERMPS_CASES) + "/hydrostatic.yaml",
                   {"numerics.height_gauge_width=" + std::to_string(width)});
}
}  // namespace

TEST(HeightGauge, ExactOnARestingLatticeAtEveryWholeWidth) {
  for (double width : {1.0, 2.0, 3.0}) {
    const Scene scene = still(width);
    Simulation sim(scene);
    const ProbeSampler gauge(scene);
    // 8 layers of 0.05 m; anywhere between the particles, clear of the walls by the footprint
    for (double x : {0.3, 0.31, 0.325})
      EXPECT_NEAR(gauge.heightAt(sim.coarse(), x, 0.15), 0.4, 1e-12) << "width " << width << ", x " << x;
  }
}

TEST(HeightGauge, AWiderFootprintRipplesLessOnAStretchedLattice) {
  const auto ripple = [](double width) {
    const Scene scene = still(width);
    Simulation sim(scene);
    const ProbeSampler gauge(scene);
    auto& p = sim.coarse().particles();
    const auto rest = p.pos;
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 24; ++k) {  // the stretched lattice moved past the gauge by one of its spacings
      const double shift = k * 1.2 * 0.05 / 24;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid) p.pos[i].x() = 0.3 + 1.2 * (rest[i].x() - 0.3) + shift;
      const double h = gauge.heightAt(sim.coarse(), 0.3, 0.15);
      lo = std::min(lo, h), hi = std::max(hi, h);
    }
    return (hi - lo) / (0.4 / 1.2);
  };
  const double one = ripple(1), two = ripple(2);
  EXPECT_NEAR(one, 0.25, 0.02);
  EXPECT_NEAR(two, 0.12, 0.02);
  EXPECT_LT(two, 0.6 * one);
}
