// A run gives the same bits on 1 and on 2 threads: every sum in a step is taken in an order
// fixed by the data (particle rows, fixed blocks of PPE rows), never by the threads.
#include <gtest/gtest.h>
#include <omp.h>

#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"

using namespace overmps;

namespace {
Particles runSteps(int threads, const std::vector<std::string>& sets, int steps) {
  omp_set_num_threads(threads);
  const Scene s = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic.yaml", sets);
  Simulation sim(s);
  for (int k = 0; k < steps; ++k) EXPECT_TRUE(sim.step(sim.nextDt()));
  omp_set_num_threads(omp_get_num_procs());
  return sim.coarse().particles();
}
}  // namespace

TEST(Threads, OneAndTwoThreadsGiveTheSameBits) {
  // 0.02 m: 4 050 fluid particles, so the PPE has several blocks of 2048 rows and many
  // aggregates; the water is disturbed (a column 0.2 m wide, 0.55 m high released in the 0.6 m
  // tank) so the pressure matters.
  for (const char* pre : {"numerics.ppe_coarse_cell=4", "numerics.ppe_coarse_cell=0"}) {
    const std::vector<std::string> sets{"resolution.spacing=0.02", "fluid.0.max=[0.2, 0.3, 0.55]",
                                        "output.vtk_interval=0", pre};
    const Particles a = runSteps(1, sets, 12), b = runSteps(2, sets, 12);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(a.count(Kind::Fluid), 4000u);
    std::size_t moving = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.pos[i], b.pos[i]) << pre << " particle " << i;
      ASSERT_EQ(a.vel[i], b.vel[i]) << pre << " particle " << i;
      ASSERT_EQ(a.p[i], b.p[i]) << pre << " particle " << i;
      moving += a.vel[i].norm() > 1e-3;
    }
    EXPECT_GT(moving, 1000u) << "the test needs a flow";
  }
}

TEST(Threads, OverlapWithBufferBandGivesTheSameBitsOnOneAndTwoThreads) {
  // hydrostatic-overlap: the fine level's buffer band takes the coarse pressure as Dirichlet
  // values (PpeProblem::fixed), so its PPE has rows next to prescribed particles that are in no
  // aggregate; 40 coarse steps with their fine sub-steps.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    const Scene s = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic-overlap.yaml", {"output.vtk_interval=0"});
    Simulation sim(s);
    for (int k = 0; k < 40; ++k) EXPECT_TRUE(sim.step(sim.nextDt()));
    omp_set_num_threads(omp_get_num_procs());
    EXPECT_NE(sim.fine(), nullptr);
    return std::pair{sim.coarse().particles(), sim.fine()->particles()};
  };
  const auto a = run(1), b = run(2);
  for (const auto& [x, y] : {std::pair{&a.first, &b.first}, std::pair{&a.second, &b.second}}) {
    ASSERT_EQ(x->size(), y->size());
    for (std::size_t i = 0; i < x->size(); ++i) {
      ASSERT_EQ(x->pos[i], y->pos[i]) << "particle " << i;
      ASSERT_EQ(x->vel[i], y->vel[i]) << "particle " << i;
      ASSERT_EQ(x->p[i], y->p[i]) << "particle " << i;
    }
  }
  std::size_t pressed = 0;
  for (double p : a.second.p) pressed += p > 100;
  EXPECT_GT(pressed, 1000u) << "the fine level needs a pressure field";
}
