// Cost of the parts of a step against particle count (issue 6): neighbour search, PPE
// assembly, one PPE solve, one full step, for a still-water block of about N fluid particles
// in its tank (walls and dummies included in the level); the PPE solve with Jacobi alone and
// with the two-level preconditioner (second argument: coarse cell, 0 = Jacobi). Run:
//   cmake -S . -B build -DOVERMPS_BENCH=ON && cmake --build build --target overmps_bench
//   build/bin/overmps_bench --benchmark_counters_tabular=true
// The 1 against 2 threads ratio of a full step: --benchmark_filter=FullStepThreads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <map>
#include <memory>

#include "pressure/LaplacianPpe.hpp"
#include "scene/Scene.hpp"
#include "sim/Factory.hpp"

using namespace overmps;

namespace {
/// A cube of water filling a tank of 2 x 1 x 1 (relative), about n fluid particles.
Scene blockScene(long n) {
  Scene s;
  s.name = "bench";
  const double l0 = std::cbrt(2.0 * 1.0 * 0.5 / double(n));
  s.tank = {Vec3::Zero(), Vec3(2.0, 1.0, 1.0)};
  s.fluid = {{Vec3::Zero(), Vec3(2.0, 1.0, 0.5)}};
  s.spacing = l0;
  s.end_time = 1;
  s.max_dt = 0.2 * l0 / 3.0;
  return s;
}

/// One prepared level per size, shared by the benchmarks (generation is not what is measured).
Level& levelFor(long n) {
  static std::map<long, std::unique_ptr<Level>> cache;
  auto& l = cache[n];
  if (!l) {
    l = makeLevel(blockScene(n), blockScene(n).spacing, std::nullopt);
    l->prepare();
    l->step(blockScene(n).max_dt);  // a pressure field to warm-start from
  }
  return *l;
}

/// The PPE unknowns of a level: particles with a row that are not on the free surface.
std::vector<std::uint8_t> unknowns(const Level& l) {
  const auto& p = l.particles();
  std::vector<std::uint8_t> u(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) u[i] = l.active()[i] && !p.surface[i];
  return u;
}

void setCounters(benchmark::State& st, const Level& l) {
  st.counters["particles"] = double(l.particles().size());
  st.counters["fluid"] = double(l.particles().count(Kind::Fluid));
  st.counters["particles_per_s"] =
      benchmark::Counter(double(l.particles().size()) * double(st.iterations()), benchmark::Counter::kIsRate);
}
}  // namespace

static void NeighbourSearch(benchmark::State& st) {
  Level& l = levelFor(st.range(0));
  for (auto _ : st) l.rebuildNeighbors();
  setCounters(st, l);
}

static void PpeAssembly(benchmark::State& st) {
  Level& l = levelFor(st.range(0));
  const auto& p = l.particles();
  const auto unknown = unknowns(l);
  std::vector<double> div(p.size(), 0.0);
  const double dt = blockScene(st.range(0)).max_dt;
  PpeProblem pb{p, l.neighbors(), l.constants(), dt, 1000.0, unknown, div};
  LaplacianPpe ppe(4.5e-10, 1e-6, 2000);
  ppe.assemble(pb);  // warm-up: the first call allocates (page faults), steps reuse the memory
  for (auto _ : st) ppe.assemble(pb);
  st.counters["rows"] = double(ppe.matrix().rows());
  setCounters(st, l);
}

/// Args: particles, coarse cell of the preconditioner in spacings (0: Jacobi alone).
static void PpeSolve(benchmark::State& st) {
  Level& l = levelFor(st.range(0));
  const auto& p = l.particles();
  const auto unknown = unknowns(l);
  // A source as after one gravity step: (1 - gamma) rho/dt times the divergence of g dt over the
  // floor layer (eq. (9) at rest).
  const double dt = blockScene(st.range(0)).max_dt;
  std::vector<double> src(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && p.pos[i].z() < l.spacing())
      src[i] = 0.99 * 1000.0 / dt * (-9.8 * 1e-3 / l.spacing());
  PpeProblem pb{p, l.neighbors(), l.constants(), dt, 1000.0, unknown, src};
  LaplacianPpe ppe(4.5e-10, 1e-6, 5000, double(st.range(1)), Numerics{}.ppe_coarse_size);
  int iterations = 0;
  {  // warm-up, as in a run: the first solve allocates
    std::vector<double> pressure(p.size(), 0.0);
    ppe.solve(pb, pressure);
  }
  for (auto _ : st) {
    st.PauseTiming();
    std::vector<double> pressure(p.size(), 0.0);  // cold start: the worst case
    st.ResumeTiming();
    iterations = ppe.solve(pb, pressure).iterations;
  }
  st.counters["cg_iterations"] = iterations;
  setCounters(st, l);
}

static void FullStep(benchmark::State& st) {
  Level& l = levelFor(st.range(0));
  const double dt = blockScene(st.range(0)).max_dt;
  for (auto _ : st) l.step(dt);
  setCounters(st, l);
}

/// Args: particles, OpenMP threads. The same step on 1 and on 2 threads, alternated three
/// times in one invocation, so that the ratio of the two comes from one period of the machine
/// (what else runs on a shared machine changes from minute to minute).
static void FullStepThreads(benchmark::State& st) {
  Level& l = levelFor(st.range(0));
  const double dt = blockScene(st.range(0)).max_dt;
  const int before = omp_get_max_threads();
  omp_set_num_threads(int(st.range(1)));
  for (auto _ : st) l.step(dt);
  omp_set_num_threads(before);
  st.counters["threads"] = double(st.range(1));
  setCounters(st, l);
}

// Wall time throughout (UseRealTime): the rates are then particles per wall second, whatever
// the thread count (CPU time would count only the main thread's share).
BENCHMARK(NeighbourSearch)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(PpeAssembly)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(PpeSolve)
    ->ArgsProduct({{10000, 100000, 1000000}, {0, long(Numerics{}.ppe_coarse_cell)}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(FullStep)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(FullStepThreads)
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (int round = 0; round < 3; ++round) b->Args({100000, 1})->Args({100000, 2});
    })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
