#include "sim/Simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "geometry/ParticleGenerator.hpp"
#include "output/AtomicFile.hpp"
#include "output/ProbeCsv.hpp"
#include "output/VtkSeries.hpp"
#include "scene/SceneJson.hpp"
#include "sim/Factory.hpp"

namespace overmps {

Simulation::Simulation(const Scene& scene)
    : scene_(scene), coarse_(makeLevel(scene, scene.spacing, std::nullopt)), probes_(scene) {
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
    stats_.fine_fluid_max = fine_->particles().count(Kind::Fluid);
  }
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
  // Copied into buffers kept from step to step: no allocation (and no fresh pages) per step.
  backup_ = coarse_->particles();
  if (fine_) {
    fine_backup_ = fine_->particles();
    coupling_->keepStart();  // the values sampled at the end of the last step are the start's
  }
  const auto st = coarse_->step(dt);
  double umax = coarse_->maxFluidSpeed();
  bool ok = umax <= scene_.numerics.max_speed;
  if (ok && fine_) {
    coupling_->sampleCoarse(1);
    ok = stepFine(dt);
    if (ok) umax = std::max(umax, fine_->maxFluidSpeed());
  }
  if (!ok) {
    coarse_->particles() = backup_;
    coarse_->rebuildNeighbors();
    if (fine_) {
      fine_->particles() = fine_backup_;
      fine_->rebuildNeighbors();
    }
    stats_.max_speed = std::max(stats_.max_speed, std::isfinite(umax) ? umax : 1e300);
    return false;
  }
  time_ += dt;
  ++stats_.steps;
  stats_.ppe_iterations_last = st.ppe.iterations;
  stats_.ppe_iterations_max = std::max(stats_.ppe_iterations_max, st.ppe.iterations);
  stats_.ppe_iterations_sum += st.ppe.iterations;
  stats_.ppe_unconverged += !st.ppe.converged;
  stats_.dt_min = std::min(stats_.dt_min, dt);
  stats_.dt_max = std::max(stats_.dt_max, dt);
  stats_.max_speed = std::max(stats_.max_speed, umax);
  stats_.collisions += st.collisions;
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

std::size_t Simulation::penetrations() const {
  GeometrySpec g{scene_.tank, scene_.open_top, scene_.obstacles, {}, scene_.spacing, 0, {}};
  if (scene_.open_top) g.tank.max.z() = INFINITY;
  std::size_t n = 0;
  for (const Level* l : levels()) {
    const auto& p = l->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::Fluid && !inFluidDomain(g, p.pos[i])) ++n;
  }
  return n;
}

std::size_t Simulation::aboveRoof() const {
  const auto& p = coarse_->particles();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && p.pos[i].z() > scene_.tank.max.z()) ++n;
  return n;
}

nlohmann::ordered_json Simulation::summary(const std::string& status, double wall_s, double cpu_s,
                                           double end_time) const {
  const auto& p = coarse_->particles();
  const double l3 = std::pow(scene_.spacing, 3);
  const std::size_t fluid = p.count(Kind::Fluid);
  nlohmann::ordered_json j;
  j["status"] = status;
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
  j["max_speed"] = stats_.max_speed;
  j["collisions"] = stats_.collisions;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && scene_.tank.contains(p.pos[i])) ++inside;
  j["fluid_volume"] = {{"initial", initial_volume_},
                       {"final", double(inside) * l3},
                       {"final_all", double(fluid) * l3}};
  j["penetrations"] = {{"final", penetrations()}, {"max", stats_.max_penetrations}};
  j["above_roof"] = aboveRoof();
  const auto& t = coarse_->times();
  j["phase_times_s"] = {{"explicit", t.explicit_s},
                        {"neighbors", t.neighbors_s},
                        {"density_surface", t.density_surface_s},
                        {"ppe_assembly", t.ppe_assembly_s},
                        {"ppe_solve", t.ppe_solve_s},
                        {"correction", t.correction_s}};
  if (fine_) {
    const auto& f = fine_->particles();
    auto hist = nlohmann::ordered_json::array();
    for (const auto& h : stats_.history) hist.push_back({h[0], h[1], h[2], h[3], h[4]});
    j["overlap"] = {
        {"spacing", scene_.overlap->spacing},
        {"imaginary_cells", coupling_->cells()},
        {"inflow_cells", coupling_->inflowCells()},
        {"fine_particles", {{"fluid_max", stats_.fine_fluid_max},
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
                                  {"ppe_solve", ft.ppe_solve_s},       {"correction", ft.correction_s}};
  }
  j["scene"] = sceneToJson(scene_);
  return j;
}

int Simulation::run(const std::filesystem::path& out, double end_time,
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
  VtkSeries vtk(out);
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
      return kInterrupted;
    }
    double dt = std::min(nextDt(), end_time - time_);
    if (!step(dt)) {
      // The state is the last good one: write it, and say so.
      if (scene_.vtk_interval > 0) vtk.write(time_, particles());
      writeSummary("diverged");
      return 3;
    }
    stats_.max_penetrations = std::max(stats_.max_penetrations, penetrations());
    sample();
    if (scene_.vtk_interval > 0 && time_ >= next_output_ - eps) frame();
    if (progress)
      progress({time_, end_time, dt, wall(), stats_.steps, stats_.ppe_iterations_last, coarse_->particles().size()});
    if (checkpointDue()) checkpoint();
  }
  checkpoint();
  writeSummary("ok");
  return 0;
}

}  // namespace overmps
