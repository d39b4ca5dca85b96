#include "sim/Simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/Stopwatch.hpp"
#include "geometry/ParticleGenerator.hpp"
#include "output/AtomicFile.hpp"
#include "output/Checkpoint.hpp"
#include "output/ProbeCsv.hpp"
#include "output/VtkSeries.hpp"
#include "sim/Factory.hpp"
#include "sim/RunSummary.hpp"
#include "wall/ObstacleFace.hpp"

namespace overmps {

Simulation::Simulation(const Scene& scene)
    : scene_(scene),
      coarse_(makeLevel(scene, scene.spacing, std::nullopt)),
      probes_(scene),
      before_(std::make_unique<CheckpointWriter>()) {
  coarse_->prepare();
  initial_fluid_ = coarse_->particles().count(Kind::Fluid);
  initial_volume_ = double(initial_fluid_) * std::pow(scene.spacing, 3);
  if (scene.overlap) overlap_ = makeOverlap(scene, *coarse_);
  recordDiagnostics();
}

void Simulation::recordDiagnostics() {
  if (scene_.diagnostics_interval <= 0) return;
  const auto& p = coarse_->particles();
  const double m = coarse_->mass();
  double ke = 0, pe = 0, u2 = 0;
  std::vector<double> xs;
  xs.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    ke += 0.5 * m * p.vel[i].squaredNorm();
    u2 = std::max(u2, p.vel[i].squaredNorm());
    pe -= m * scene_.gravity.dot(p.pos[i]);
    xs.push_back(p.pos[i].x());
  }
  double lo = 0, hi = 0;
  if (!xs.empty()) {
    const std::size_t k = std::size_t(0.001 * double(xs.size() - 1));
    std::nth_element(xs.begin(), xs.begin() + k, xs.end());
    lo = xs[k];
    std::nth_element(xs.begin(), xs.end() - 1 - k, xs.end());
    hi = xs[xs.size() - 1 - k];
  }
  const auto& e = stats_.energy;
  stats_.diagnostics.push_back(
      {time_, ke, pe, e.viscous, e.collisions, e.pressure, e.regularisation, lo, hi, std::sqrt(u2)});
  stats_.next_diagnostics = time_ + scene_.diagnostics_interval;
}

std::vector<const Level*> Simulation::levels() const {
  std::vector<const Level*> l{coarse_.get()};
  if (overlap_) l.push_back(&overlap_->fine());
  return l;
}

Simulation::~Simulation() = default;

double Simulation::nextDt() const {
  const double umax = coarse_->maxFluidSpeed();
  double dt = scene_.max_dt;
  if (umax > 0) dt = std::min(dt, scene_.courant * scene_.spacing / umax);
  // Land on the output times exactly (the surface comparison reads t = 0.56 s, say).
  if (scene_.vtk_interval > 0) {
    const double left = next_output_ - time_;
    if (left > 1e-12 && left < dt) dt = left;
  }
  return dt;
}

bool Simulation::step(double dt) {
  // The state before the step, for a rollback: the sections a checkpoint holds, into a buffer
  // kept from step to step (no allocation once it has grown).
  auto t0 = Clock::now();
  before_->clear();
  saveStepState(*before_);
  stats_.times.rollback_s += since(t0);  // after the copy: a step undone drops it with the rest
  failure_ = Failure{};
  const auto st = coarse_->step(dt);
  double umax = coarse_->maxFluidSpeed();
  bool ok = umax <= scene_.numerics.max_speed;
  double fineSteps = 0;
  if (ok && overlap_) {
    const auto a = overlap_->advance(dt);
    ok = a.ok;
    fineSteps = a.particle_steps;
    umax = std::max(umax, overlap_->fine().maxFluidSpeed());
  }
  std::string reason = ok ? "" : std::isfinite(umax) ? "speed" : "nan";
  t0 = Clock::now();
  const Strays strays_now = ok ? strays() : Strays{};
  if (double(stats_.through_walls + strays_now.through_walls) >
      scene_.numerics.max_lost_fraction * double(initial_fluid_))
    ok = false, reason = "through_walls";
  if (!ok) {
    CheckpointReader r("(the state before the step)", before_->payload());
    loadStepState(r);
    failure_.reason = reason;
    failure_.max_speed = std::isfinite(umax) ? umax : 1e300;
    if (strays_now.through_walls > 0 && stats_.first_through_time < 0)
      failure_.through_time = time_ + dt, failure_.through_at = strays_now.through_at;
    return false;
  }
  if (strays_now.through_walls > 0 && stats_.first_through_time < 0)
    stats_.first_through_time = time_ + dt, stats_.first_through_at = strays_now.through_at;
  time_ += dt;
  ++stats_.steps;
  stats_.ppe_iterations_last = st.ppe.iterations;
  stats_.ppe_iterations_max = std::max(stats_.ppe_iterations_max, st.ppe.iterations);
  stats_.ppe_iterations_sum += st.ppe.iterations;
  stats_.ppe_unconverged += !st.ppe.converged;
  stats_.dt_min = std::min(stats_.dt_min, dt);
  stats_.dt_max = std::max(stats_.dt_max, dt);
  recordExtremes(umax, strays_now);
  if (strays_now.through_walls + strays_now.over_rim > 0) removeLeavers();
  stats_.times.checks_s += since(t0);
  stats_.collisions += st.collisions;
  stats_.energy += st.energy;
  if (scene_.diagnostics_interval > 0 && time_ >= stats_.next_diagnostics - 1e-9 * scene_.max_dt) {
    t0 = Clock::now();
    recordDiagnostics();
    stats_.times.diagnostics_s += since(t0);
  }
  stats_.particle_steps += fineSteps;
  stats_.particle_steps += double(coarse_->particles().size());
  if (overlap_) overlap_->record(time_);
  return true;
}

namespace {
/// How far x lies past the fluid domain's face: its distance to the tank box when outside it,
/// else the shortest way out of the obstacle holding it (faces on the tank's boundary aside).
double depthPastFace(const Box& tank, const std::vector<Box>& obstacles, const Vec3& x) {
  const Vec3 out = (tank.min - x).cwiseMax(x - tank.max).cwiseMax(0.0);
  if (out.squaredNorm() > 0) return out.norm();
  double depth = 0;
  for (const auto& o : obstacles)
    if (o.containsOpen(x)) depth = std::max(depth, nearestFreeFace(o, tank, x).depth);
  return depth;
}
}  // namespace

Strays Simulation::strays() const {
  GeometrySpec g{scene_.tank, scene_.open_top, scene_.obstacles, {}, scene_.spacing, 0, {}};
  if (scene_.open_top) g.tank.max.z() = INFINITY;
  Strays s;
  for (const Level* l : levels()) {
    // The wall and dummy layers end wall_layers spacings out from the tank (and at the top of
    // an open tank): a fluid particle beyond them below the rim went through a wall, one above
    // the rim left over it.
    Box shell = scene_.tank;
    shell.min.array() -= scene_.numerics.wall_layers * l->spacing();
    shell.max.array() += scene_.numerics.wall_layers * l->spacing();
    if (scene_.open_top) shell.max.z() = INFINITY;
    const auto& p = l->particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::Fluid) continue;
      if (scene_.open_top && p.pos[i].z() > scene_.tank.max.z()) {
        ++(shell.contains(p.pos[i]) ? s.above_roof : s.over_rim);
        continue;
      }
      if (inFluidDomain(g, p.pos[i])) continue;
      if (shell.contains(p.pos[i]))
        ++s.in_walls;
      else if (s.through_walls++ == 0)
        s.through_at = p.pos[i];
      s.depth = std::max(s.depth, depthPastFace(g.tank, scene_.obstacles, p.pos[i]));
    }
  }
  return s;
}

/// Removes the coarse fluid particles beyond the wall layers, counting them by the way they
/// left: over the rim of an open tank, or through a wall. Either would fall outside for ever.
/// (A fine particle there is outside the region: the overlap removes it.)
void Simulation::removeLeavers() {
  auto& p = coarse_->particles();
  Box shell = scene_.tank;
  shell.min.array() -= scene_.numerics.wall_layers * scene_.spacing;
  shell.max.array() += scene_.numerics.wall_layers * scene_.spacing;
  if (scene_.open_top) shell.max.z() = INFINITY;
  std::vector<std::uint8_t> gone(p.size(), 0);
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || shell.contains(p.pos[i])) continue;
    gone[i] = 1, ++n;
    ++(scene_.open_top && p.pos[i].z() > scene_.tank.max.z() ? stats_.over_rim : stats_.through_walls);
  }
  if (n == 0) return;
  p.erase(gone);
  coarse_->rebuildNeighbors();
}

/// Largest speed and pressure so far and when; the most fluid particles in walls and above the
/// roof at once.
void Simulation::recordExtremes(double umax, const Strays& s) {
  if (umax > stats_.max_speed) stats_.max_speed = umax, stats_.max_speed_time = time_;
  for (const Level* l : levels()) {
    const auto& p = l->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::Fluid && p.p[i] > stats_.max_pressure)
        stats_.max_pressure = p.p[i], stats_.max_pressure_time = time_;
  }
  stats_.max_penetrations = std::max(stats_.max_penetrations, s.in_walls + s.through_walls);
  stats_.max_above_roof = std::max(stats_.max_above_roof, s.above_roof);
  stats_.max_penetration_depth = std::max(stats_.max_penetration_depth, s.depth);
}

Simulation::Outcome Simulation::run(const std::filesystem::path& out, double end_time,
                                    const std::function<void(const Progress&)>& progress) {
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  // A restarted run counts the time its predecessors took up to the checkpoint.
  const double wall0 = resume_ ? resume_->wall_s : 0.0, cpu0 = resume_ ? resume_->cpu_s : 0.0;
  auto wall = [&] { return wall0 + std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto cpu = [&] { return cpu0 + double(std::clock() - c0) / CLOCKS_PER_SEC; };

  std::filesystem::create_directories(out);
  // Rows written after the checkpoint (by a run killed later) are dropped and computed again.
  if (resume_) std::filesystem::resize_file(out / "probes.csv", resume_->csv_bytes);
  ProbeCsv csv(out / "probes.csv", probes_.names(), resume_.has_value());
  VtkSeries vtk(out, VtkOptions::of(scene_));
  if (resume_ && scene_.vtk_interval > 0) vtk.resume(resume_->frames);
  std::vector<double> values;
  auto sample = [&] {
    if (probes_.size() == 0) return;
    const auto s0 = Clock::now();
    probes_.sample(levels(), values);
    csv.row(time_, values);
    stats_.times.probes_s += since(s0);
  };
  auto particles = [&] {
    std::vector<const Particles*> v;
    for (const Level* l : levels()) v.push_back(&l->particles());
    return v;
  };
  auto frame = [&] {
    vtk.write(time_, particles());
    next_output_ += scene_.vtk_interval;
  };
  auto writeSummary = [&](const std::string& status) {
    writeFileAtomically(out / "run.json", runSummary(*this, status, wall(), cpu(), end_time).dump(2) + "\n");
  };
  long checkpointStep = stats_.steps;
  double checkpointWall = wall();
  auto checkpoint = [&] {
    saveCheckpoint(out / "checkpoint.bin", {csv.bytes(), vtk.frames(), end_time, omp_get_max_threads(), wall(), cpu()});
    checkpointStep = stats_.steps;
    checkpointWall = wall();
  };
  auto checkpointDue = [&] {
    return (scene_.checkpoint_steps > 0 && stats_.steps - checkpointStep >= scene_.checkpoint_steps) ||
           (scene_.checkpoint_wall_s > 0 && wall() - checkpointWall >= scene_.checkpoint_wall_s);
  };
  if (!resume_) {
    sample();
    if (scene_.vtk_interval > 0) frame();
    checkpoint();
  }
  resume_.reset();
  const double eps = 1e-9 * scene_.max_dt;
  while (time_ < end_time - eps) {
    if (stop_ && stop_()) {
      checkpoint();
      writeSummary("interrupted");
      return Outcome::Interrupted;
    }
    double dt = std::min(nextDt(), end_time - time_);
    if (!step(dt)) {
      // The state is the last good one: write it, and say so.
      if (scene_.vtk_interval > 0) vtk.write(time_, particles());
      writeSummary("diverged");
      return Outcome::Diverged;
    }
    sample();
    if (scene_.vtk_interval > 0 && time_ >= next_output_ - eps) frame();
    if (progress)
      progress({time_, end_time, dt, wall(), stats_.steps, stats_.ppe_iterations_last, coarse_->particles().size()});
    if (checkpointDue()) checkpoint();
  }
  checkpoint();
  writeSummary("ok");
  return Outcome::Done;
}

}  // namespace overmps
