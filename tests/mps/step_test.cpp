// Simulation::step's contract on failure: the state is the one before the step, to the byte a
// checkpoint holds, and the run goes on from it as if the step had never been tried. A step of
// 0.1-0.2 s in still water (the scenes' cap is 2 ms) fails: 0.1 s by a speed above
// numerics.max_speed on the coarse level (43 m/s, measured), 0.2 s by more than 1 % of the
// water through the floor, after the fine level has taken its step (overlap.max_dt = 0.2 s
// makes that one sub-step, not 200), with its births and removals.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "output/Checkpoint.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"
#include "support/support.hpp"

using namespace overmps;

namespace {
// The steps fail under the plain method (Dirichlet surface, no artificial viscosity, no wall
// guard, the gradient over n0, no dummies in the PPE); the default numerics keep the water in
// the tank and slow through a 0.1 s step, and so does the plain method with the density floor
// and the dummies (measured 2026-12-22).
const std::vector<std::string>& kPlain = support::plainMethodKeys();

Scene scene(const std::string& name) {
  std::vector<std::string> sets = kPlain;
  if (name == "hydrostatic-overlap") sets.push_back("overlap.max_dt=0.2");
  return loadScene(std::string(OVERMPS_CASES) + "/" + name + ".yaml", sets);
}

/// Everything the next steps depend on, as a checkpoint holds it.
std::string state(const Simulation& sim) {
  CheckpointWriter w;
  sim.save(w);
  return w.payload();
}

std::string firstDifference(const std::string& a, const std::string& b) {
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  return "sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + ", first difference at byte " +
         std::to_string(k);
}

void goodSteps(Simulation& sim, int n) {
  for (int k = 0; k < n; ++k) ASSERT_TRUE(sim.step(sim.nextDt())) << "step " << k;
}

struct Failing {
  const char* scene;
  double dt;
  const char* reason;
};
}  // namespace

TEST(StepFailure, LeavesTheStateAsACheckpointHoldsIt) {
  for (const Failing& f : {Failing{"hydrostatic", 0.2, "through_walls"}, Failing{"hydrostatic-overlap", 0.1, "speed"},
                           Failing{"hydrostatic-overlap", 0.2, "through_walls"}}) {
    SCOPED_TRACE(std::string(f.scene) + ", dt " + std::to_string(f.dt));
    Simulation sim(scene(f.scene));
    goodSteps(sim, 3);
    const std::string before = state(sim);
    const double t = sim.time();
    ASSERT_FALSE(sim.step(f.dt));
    EXPECT_EQ(sim.failure().reason, f.reason);
    EXPECT_EQ(sim.time(), t);
    const std::string after = state(sim);
    EXPECT_TRUE(before == after) << firstDifference(before, after);
  }
}

// The particles, the coupling's samples and the run's figures after 3 steps, a failed one and
// 3 more equal those of 6 steps (the phase timings aside, which are wall time).
TEST(StepFailure, TheRunGoesOnAsIfTheStepHadNotBeenTried) {
  Simulation tried(scene("hydrostatic-overlap")), straight(scene("hydrostatic-overlap"));
  goodSteps(tried, 3);
  ASSERT_FALSE(tried.step(0.2));
  goodSteps(tried, 3);
  goodSteps(straight, 6);
  EXPECT_EQ(tried.time(), straight.time());
  const Level* a[] = {&tried.coarse(), tried.fine()};
  const Level* b[] = {&straight.coarse(), straight.fine()};
  for (int l = 0; l < 2; ++l) {
    const Particles& p = a[l]->particles();
    const Particles& q = b[l]->particles();
    ASSERT_EQ(p.size(), q.size()) << "level " << l;
    EXPECT_TRUE(p.pos == q.pos && p.vel == q.vel && p.p == q.p && p.n == q.n && p.kind == q.kind &&
                p.surface == q.surface)
        << "level " << l;
  }
  const RunStats &s = tried.stats(), &r = straight.stats();
  const OverlapStats &so = tried.overlap()->stats(), &ro = straight.overlap()->stats();
  EXPECT_EQ(s.steps, r.steps);
  EXPECT_EQ(so.births, ro.births);
  EXPECT_EQ(so.removals, ro.removals);
  EXPECT_EQ(so.substeps, ro.substeps);
  EXPECT_EQ(s.max_speed, r.max_speed);
  EXPECT_EQ(s.particle_steps, r.particle_steps);
  EXPECT_EQ(s.first_through_time, r.first_through_time);
}

// run.json of a run stopped by a failed step reports what that step saw: the reason, the
// speed it reached and the first particle it took through a wall, and the state before it.
TEST(StepFailure, RunJsonReportsTheStepUndone) {
  const support::TempDir dir("overmps_step");
  std::vector<std::string> sets = kPlain;
  sets.insert(sets.end(), {"time.max_dt=0.2", "time.courant=1", "output.vtk_interval=0"});
  Scene s = loadScene(std::string(OVERMPS_CASES) + "/hydrostatic.yaml", sets);
  Simulation sim(s);
  EXPECT_EQ(sim.run(dir.path(), 1.0, {}), Simulation::Outcome::Diverged);
  const auto j = support::readJson(dir / "run.json");
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["status"], "diverged");
  EXPECT_EQ(j["diverged"]["reason"], "through_walls");
  EXPECT_EQ(j["end_time"].get<double>(), 0.0);
  EXPECT_EQ(j["steps"].get<long>(), 0);
  EXPECT_EQ(j["max_speed"].get<double>(), sim.failure().max_speed);
  EXPECT_GT(sim.failure().max_speed, 1.0);
  EXPECT_NEAR(j["lost"]["first_through_wall"]["time"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(j["lost"]["through_walls"].get<long>(), 0);  // none removed: the step was undone
}

// The time-scale correction (numerics.pressure_wave_speed): the pressure that stops water
// moving into the floor grows as the step shrinks without it, and does not once dt < l0 / c.
TEST(TimeScaleCorrection, TheImpactPressureDoesNotGrowAsTheStepShrinks) {
  // The largest fluid pressure after one step, less that of the water at rest.
  const auto impact = [](double c, double dt) {
    double most[2] = {0, 0};
    for (int moving = 0; moving < 2; ++moving) {
      Simulation sim(loadScene(std::string(OVERMPS_CASES) + "/hydrostatic.yaml",
                               {"numerics.pressure_wave_speed=" + std::to_string(c)}));
      auto& p = sim.coarse().particles();
      for (std::size_t i = 0; i < p.size(); ++i)
        if (moving && p.kind[i] == Kind::Fluid) p.vel[i] = Vec3(0, 0, -1.0);  // 1 m/s toward the floor
      EXPECT_TRUE(sim.step(dt));
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::Fluid) most[moving] = std::max(most[moving], p.p[i]);
    }
    return most[1] - most[0];
  };
  // l0 = 0.05 m: l0 / 40 m/s = 1.25 ms, above both steps.
  const double off = impact(0, 2.5e-4) / impact(0, 5e-4);
  const double on = impact(40, 2.5e-4) / impact(40, 5e-4);
  // Measured: 1.50 without, 0.75 with (the density-error share of the source falls with dt).
  EXPECT_GT(off, 1.25) << "without the correction the halved step raises the impact";
  EXPECT_LT(on, 1.0) << "with it the halved step does not raise the impact";
  EXPECT_GT(impact(40, 5e-4), 0.0);
}

// numerics.artificial_viscosity_laplacian: the Laplacian (7) beside a form of its own. With the
// form's alpha 0 the step is the Laplacian form's to the byte; beside the approach form it
// takes energy of its own (the sum of the two dampings takes more than either alone).
TEST(ArtificialViscosity, TheLaplacianBesideAFormAddsItsOwnDamping) {
  // the particles' state after the steps (a checkpoint also holds the scene, which differs)
  using Motion = std::pair<std::vector<Vec3>, std::vector<Vec3>>;
  const auto run = [](std::vector<std::string> keys, Motion* st = nullptr) {
    keys.insert(keys.end(), {"resolution.spacing=0.05", "output.vtk_interval=0"});
    Simulation sim(loadScene(std::string(OVERMPS_CASES) + "/kleefsman-uni-coarse.yaml", keys));
    for (int k = 0; k < 40; ++k) EXPECT_TRUE(sim.step(1e-3)) << "step " << k;
    if (st) *st = {sim.coarse().particles().pos, sim.coarse().particles().vel};
    return sim.stats().energy.viscous;
  };
  Motion lap, beside;
  run({"numerics.artificial_viscosity=0.2"}, &lap);
  run({"numerics.artificial_viscosity_form=approach", "numerics.artificial_viscosity=0",
       "numerics.artificial_viscosity_laplacian=0.2"},
      &beside);
  EXPECT_TRUE(lap == beside) << "the Laplacian beside a form of alpha 0 is the Laplacian form";

  const std::string approach = "numerics.artificial_viscosity_form=approach";
  const double own = run({approach, "numerics.artificial_viscosity=0.8"});
  const double lapOnly = run({"numerics.artificial_viscosity=0.1"});
  const double both =
      run({approach, "numerics.artificial_viscosity=0.8", "numerics.artificial_viscosity_laplacian=0.1"});
  EXPECT_LT(own, 0.0);
  EXPECT_LT(lapOnly, 0.0);
  EXPECT_LT(both, own) << "the Laplacian beside the approach form takes energy of its own";
  EXPECT_LT(both, lapOnly);
}
