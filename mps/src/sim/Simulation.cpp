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
  const Particles backup = coarse_->particles();
  const auto st = coarse_->step(dt);
  const double umax = coarse_->maxFluidSpeed();
  if (!(umax <= scene_.numerics.max_speed)) {
    coarse_->particles() = backup;
    coarse_->rebuildNeighbors();
    stats_.max_speed = std::max(stats_.max_speed, std::isfinite(umax) ? umax : 1e300);
    return false;
  }
  time_ += dt;
  ++stats_.steps;
  stats_.ppe_iterations_sum += st.ppe.iterations;
  stats_.ppe_iterations_last = st.ppe.iterations;
  stats_.ppe_iterations_max = std::max(stats_.ppe_iterations_max, st.ppe.iterations);
  stats_.ppe_unconverged += !st.ppe.converged;
  stats_.dt_min = std::min(stats_.dt_min, dt);
  stats_.dt_max = std::max(stats_.dt_max, dt);
  stats_.max_speed = std::max(stats_.max_speed, umax);
  stats_.collisions += st.collisions;
  stats_.particle_steps += double(coarse_->particles().size());
  return true;
}

std::size_t Simulation::penetrations() const {
  GeometrySpec g{scene_.tank, scene_.open_top, scene_.obstacles, {}, scene_.spacing, 0, {}};
  if (scene_.open_top) g.tank.max.z() = INFINITY;
  const auto& p = coarse_->particles();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && !inFluidDomain(g, p.pos[i])) ++n;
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
  j["scene"] = sceneToJson(scene_);
  return j;
}

int Simulation::run(const std::filesystem::path& out, double end_time,
                    const std::function<void(const Progress&)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  auto wall = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto cpu = [&] { return double(std::clock() - c0) / CLOCKS_PER_SEC; };

  std::filesystem::create_directories(out);
  ProbeCsv csv(out / "probes.csv", probes_.names(), false);
  VtkSeries vtk(out);
  std::vector<double> values;
  auto sample = [&] {
    if (probes_.size() == 0) return;
    probes_.sample({coarse_.get()}, values);
    csv.row(time_, values);
  };
  auto frame = [&] {
    vtk.write(time_, {&coarse_->particles()});
    next_output_ += scene_.vtk_interval;
  };
  auto writeSummary = [&](const std::string& status) {
    csv.flush();
    writeFileAtomically(out / "run.json", summary(status, wall(), cpu(), end_time).dump(2) + "\n");
  };
  sample();
  if (scene_.vtk_interval > 0) frame();
  const double eps = 1e-9 * scene_.max_dt;
  while (time_ < end_time - eps) {
    double dt = std::min(nextDt(), end_time - time_);
    if (!step(dt)) {
      // The state is the last good one: write it, and say so.
      if (scene_.vtk_interval > 0) vtk.write(time_, {&coarse_->particles()});
      writeSummary("diverged");
      return 3;
    }
    stats_.max_penetrations = std::max(stats_.max_penetrations, penetrations());
    sample();
    if (scene_.vtk_interval > 0 && time_ >= next_output_ - eps) frame();
    if (progress)
      progress({time_, end_time, dt, wall(), stats_.steps, stats_.ppe_iterations_last, coarse_->particles().size()});
  }
  writeSummary("ok");
  return 0;
}

}  // namespace overmps
