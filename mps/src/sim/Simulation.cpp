#include "sim/Simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "geometry/ParticleGenerator.hpp"
#include "output/AtomicFile.hpp"
#include "output/Checkpoint.hpp"
#include "output/ProbeCsv.hpp"
#include "output/VtkSeries.hpp"
#include "scene/SceneJson.hpp"
#include "sim/Factory.hpp"

namespace overmps {

Simulation::Simulation(const Scene& scene)
    : scene_(scene),
      coarse_(makeLevel(scene, scene.spacing, std::nullopt)),
      probes_(scene),
      before_(std::make_unique<CheckpointWriter>()) {
  coarse_->prepare();
  initial_fluid_ = coarse_->particles().count(Kind::Fluid);
  initial_volume_ = double(initial_fluid_) * std::pow(scene.spacing, 3);
  if (scene.overlap) {
    // Fine walls and dummies a few layers beyond the region, fine fluid only inside it.
    Box clip = scene.overlap->region;
    const double pad = scene.numerics.wall_layers * scene.overlap->spacing;
    clip.min.array() -= pad;
    clip.max.array() += pad;
    fine_ = makeLevel(scene, scene.overlap->spacing, clip);
    coupling_ = std::make_unique<OverlapCoupling>(scene, *coarse_);
    coupling_->removal(*fine_);
    fine_->setHooks(coupling_.get());
    coupling_->sampleCoarse(1);
    fine_->prepare();
    stats_.fine_fluid_max = stats_.fine_fluid_initial = fine_->particles().count(Kind::Fluid);
  }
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
  if (fine_) l.push_back(fine_.get());
  return l;
}

double Simulation::volumeDrift() const {
  if (!fine_) return 0.0;
  const double vc = coupling_->coarseVolumeInRegion();
  const double vf = double(fine_->particles().count(Kind::Fluid)) * std::pow(scene_.overlap->spacing, 3);
  return vc > 0 ? (vf - vc) / vc : 0.0;
}

/// The fine level over one coarse step: as many sub-steps as its own Courant limit needs,
/// with the coarse values at the imaginary cells interpolated linearly in time between the
/// start and the end of the coarse step. Before each sub-step, births; after it, removals.
bool Simulation::stepFine(double dt) {
  const double lf = scene_.overlap->spacing;
  const double umax = fine_->maxFluidSpeed();
  const double cap = scene_.overlap->max_dt > 0 ? scene_.overlap->max_dt : scene_.max_dt * lf / scene_.spacing;
  double dtf = std::min(dt, cap);
  if (umax > 0) dtf = std::min(dtf, scene_.courant * lf / umax);
  const int sub = std::max(1, int(std::ceil(dt / dtf - 1e-9)));
  for (int k = 1; k <= sub; ++k) {
    coupling_->setTheta(double(k) / sub);
    const int born = coupling_->birth(*fine_);
    stats_.births += born;
    if (born > 0) fine_->rebuildNeighbors();
    fine_->step(dt / sub);
    stats_.removals += coupling_->removal(*fine_);
    ++stats_.fine_substeps;
    stats_.particle_steps += double(fine_->particles().size());
    if (!(fine_->maxFluidSpeed() <= scene_.numerics.max_speed)) return false;
  }
  return true;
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
  before_->clear();
  saveStepState(*before_);
  failure_ = Failure{};
  if (fine_) coupling_->keepStart();  // the values sampled at the end of the last step are the start's
  const auto st = coarse_->step(dt);
  double umax = coarse_->maxFluidSpeed();
  bool ok = umax <= scene_.numerics.max_speed;
  if (ok && fine_) {
    coupling_->sampleCoarse(1);
    ok = stepFine(dt);
    umax = std::max(umax, fine_->maxFluidSpeed());
  }
  std::string reason = ok ? "" : std::isfinite(umax) ? "speed" : "nan";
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
  stats_.collisions += st.collisions;
  stats_.energy += st.energy;
  if (scene_.diagnostics_interval > 0 && time_ >= stats_.next_diagnostics - 1e-9 * scene_.max_dt)
    recordDiagnostics();
  stats_.particle_steps += double(coarse_->particles().size());
  if (fine_) {
    const auto nf = fine_->particles().count(Kind::Fluid);
    stats_.fine_fluid_max = std::max(stats_.fine_fluid_max, nf);
    const double drift = volumeDrift();
    // While only a trickle has entered the region the ratio means little: the maximum is
    // taken once the region holds 5 % of the water.
    if (coupling_->coarseVolumeInRegion() > 0.05 * initial_volume_)
      stats_.volume_drift_max = std::max(stats_.volume_drift_max, std::abs(drift));
    if (stats_.history.empty() || time_ >= stats_.history.back()[0] + 0.01 - 1e-12)
      stats_.history.push_back({time_, double(nf), double(stats_.births), double(stats_.removals), drift});
  }
  return true;
}

namespace {
/// How far x lies past the fluid domain's face: its distance to the tank box when outside it,
/// else the shortest way out of the obstacle holding it (faces on the tank's boundary aside).
double depthPastFace(const Box& tank, const std::vector<Box>& obstacles, const Vec3& x) {
  const Vec3 out = (tank.min - x).cwiseMax(x - tank.max).cwiseMax(0.0);
  if (out.squaredNorm() > 0) return out.norm();
  double depth = 0;
  for (const auto& o : obstacles) {
    if (!o.containsOpen(x)) continue;
    double d = INFINITY;
    for (int a = 0; a < 3; ++a) {
      if (o.min[a] > tank.min[a]) d = std::min(d, x[a] - o.min[a]);
      if (o.max[a] < tank.max[a]) d = std::min(d, o.max[a] - x[a]);
    }
    depth = std::max(depth, d);
  }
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
/// (A fine particle there is outside the region: the coupling removes it.)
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

nlohmann::ordered_json Simulation::summary(const std::string& status, double wall_s, double cpu_s,
                                           double end_time) const {
  const auto& p = coarse_->particles();
  const double l3 = std::pow(scene_.spacing, 3);
  const std::size_t fluid = p.count(Kind::Fluid);
  nlohmann::ordered_json j;
  j["status"] = status;
  if (!provenance_.is_null()) j["provenance"] = provenance_;
  j["end_time"] = time_;
  j["requested_end_time"] = end_time;
  j["steps"] = stats_.steps;
  j["wall_time_s"] = wall_s;
  j["cpu_time_s"] = cpu_s;
  j["threads"] = omp_get_max_threads();
  j["particles"] = {{"fluid", fluid},
                    {"wall", p.count(Kind::Wall)},
                    {"dummy", p.count(Kind::Dummy)},
                    {"total", p.size()}};
  j["particle_steps_per_s"] = wall_s > 0 ? stats_.particle_steps / wall_s : 0.0;
  j["ppe_iterations"] = {{"mean", stats_.steps ? double(stats_.ppe_iterations_sum) / stats_.steps : 0.0},
                         {"max", stats_.ppe_iterations_max},
                         {"unconverged_steps", stats_.ppe_unconverged}};
  j["dt"] = {{"min", stats_.steps ? stats_.dt_min : 0.0}, {"max", stats_.dt_max}};
  // in still water: the largest spurious speed; a diverged run's includes the step undone
  j["max_speed"] = std::max(stats_.max_speed, failure_.max_speed);
  j["max_speed_time"] = stats_.max_speed_time;
  j["max_pressure"] = stats_.max_pressure;  // of any fluid particle
  j["max_pressure_time"] = stats_.max_pressure_time;
  j["collisions"] = stats_.collisions;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && scene_.tank.contains(p.pos[i])) ++inside;
  j["fluid_volume"] = {{"initial", initial_volume_},
                       {"final", double(inside) * l3},
                       {"final_all", double(fluid) * l3}};
  if (!failure_.reason.empty()) j["diverged"] = {{"reason", failure_.reason}, {"time", time_}};
  const Strays s = strays();
  j["penetrations"] = {{"final", s.in_walls + s.through_walls},
                       {"max", stats_.max_penetrations},
                       {"max_depth", stats_.max_penetration_depth}};
  j["above_roof"] = s.above_roof;
  // Where the water is: coarse particles beyond the wall layers are removed and counted
  // (fluid.final == fluid.initial - over_rim - through_walls); fine particles that leave the
  // region are removed, the coarse level holding that water.
  j["lost"] = {{"fluid", {{"initial", initial_fluid_}, {"final", fluid}}},
               {"over_rim", stats_.over_rim},
               {"through_walls", stats_.through_walls},
               {"in_walls", {{"final", s.in_walls}, {"max", stats_.max_penetrations}}},
               {"above_roof", {{"final", s.above_roof}, {"max", stats_.max_above_roof}}},
               {"fine_removed", stats_.removals}};
  // The first particle through a wall; in a run that stopped for it, maybe in the step undone.
  const bool before = stats_.first_through_time >= 0;
  if (before || failure_.through_time >= 0) {
    const Vec3& x = before ? stats_.first_through_at : failure_.through_at;
    j["lost"]["first_through_wall"] = {{"time", before ? stats_.first_through_time : failure_.through_time},
                                       {"where", {x.x(), x.y(), x.z()}}};
  }
  const auto& t = coarse_->times();
  j["phase_times_s"] = {{"explicit", t.explicit_s},
                        {"neighbors", t.neighbors_s},
                        {"density_surface", t.density_surface_s},
                        {"ppe_assembly", t.ppe_assembly_s},
                        {"ppe_solve", t.ppe_solve_s},
                        {"correction", t.correction_s},
                        {"regularisation", t.regularisation_s}};
  {
    const auto& e = stats_.energy;
    j["energy"] = {{"viscous", e.viscous},
                   {"collisions", e.collisions},
                   {"pressure", e.pressure},
                   {"regularisation", e.regularisation}};
    auto cols = nlohmann::ordered_json::array();
    for (const char* c : kDiagnosticsNames) cols.push_back(c);
    auto rows = nlohmann::ordered_json::array();
    for (const auto& d : stats_.diagnostics) rows.push_back(d);
    j["diagnostics"] = {{"interval", scene_.diagnostics_interval}, {"columns", cols}, {"rows", rows}};
  }
  if (fine_) {
    const auto& f = fine_->particles();
    auto hist = nlohmann::ordered_json::array();
    for (const auto& h : stats_.history) hist.push_back({h[0], h[1], h[2], h[3], h[4]});
    j["overlap"] = {
        {"spacing", scene_.overlap->spacing},
        {"imaginary_cells", coupling_->cells()},
        {"inflow_cells", coupling_->inflowCells()},
        {"fine_particles", {{"fluid_initial", stats_.fine_fluid_initial},
                            {"fluid_max", stats_.fine_fluid_max},
                            {"fluid_final", f.count(Kind::Fluid)},
                            {"wall", f.count(Kind::Wall)},
                            {"dummy", f.count(Kind::Dummy)}}},
        {"births", stats_.births},
        {"removals", stats_.removals},
        {"fine_substeps", stats_.fine_substeps},
        {"volume_drift", {{"final", volumeDrift()}, {"max_abs", stats_.volume_drift_max}}},
        {"history_columns", {"time", "fine_fluid", "births", "removals", "volume_drift"}},
        {"history", hist}};
    const auto& ft = fine_->times();
    j["phase_times_s"]["fine"] = {{"explicit", ft.explicit_s},         {"neighbors", ft.neighbors_s},
                                  {"density_surface", ft.density_surface_s}, {"ppe_assembly", ft.ppe_assembly_s},
                                  {"ppe_solve", ft.ppe_solve_s},       {"correction", ft.correction_s},
                                  {"regularisation", ft.regularisation_s}};
  }
  j["scene"] = sceneToJson(scene_);
  return j;
}

Simulation::Outcome Simulation::run(const std::filesystem::path& out, double end_time,
                                    const std::function<void(const Progress&)>& progress) {
  using Clock = std::chrono::steady_clock;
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
    probes_.sample(levels(), values);
    csv.row(time_, values);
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
    writeFileAtomically(out / "run.json", summary(status, wall(), cpu(), end_time).dump(2) + "\n");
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
