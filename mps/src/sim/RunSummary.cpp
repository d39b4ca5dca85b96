#include "sim/RunSummary.hpp"

#include <omp.h>

#include <cmath>

#include "scene/SceneJson.hpp"
#include "sim/Simulation.hpp"

namespace overmps {
namespace {

/// run.json phase_times_s of one level (seconds per phase of the step, summed over the run).
nlohmann::ordered_json phaseTimes(const PhaseTimes& t) {
  return {
      {"explicit", t.explicit_s},     {"neighbors", t.neighbors_s},          {"density_surface", t.density_surface_s},
      {"ppe_setup", t.ppe_setup_s},   {"ppe_assembly", t.ppe_assembly_s},    {"ppe_solve", t.ppe_solve_s},
      {"correction", t.correction_s}, {"regularisation", t.regularisation_s}};
}

/// run.json "overlap" (coarseVolume: l_c^3); the fine level's phase times go into
/// phase_times_s.fine.
nlohmann::ordered_json overlapSummary(const OverlapStepper& o, double coarseVolume,
                                      nlohmann::ordered_json& phase_times) {
  const auto& st = o.stats();
  const auto& f = o.fine().particles();
  auto hist = nlohmann::ordered_json::array();
  for (const auto& h : st.history) hist.push_back({h[0], h[1], h[2], h[3], h[4]});
  const auto& ft = o.fine().times();
  phase_times["fine"] = phaseTimes(ft);
  phase_times["overlap"] = {{"sample", st.times.sample_s},
                            {"births", st.times.births_s},
                            {"removals", st.times.removals_s},
                            {"record", st.times.record_s}};
  // What crossed each side of the region, in all and per history row (m3).
  const auto& faces = o.cells().faces();
  const auto& ex = o.exchange();
  const double vf = std::pow(o.cells().spacing(), 3);
  auto sides = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < ex.sides(); ++k) {
    nlohmann::ordered_json side;
    if (k < faces.size()) {
      const char axis = "xyz"[faces[k].axis];
      side["name"] =
          std::string(1, axis) + " = " + nlohmann::json(faces[k].at).dump() + (faces[k].side > 0 ? " (max)" : " (min)");
      Vec3 n = Vec3::Zero();
      n[faces[k].axis] = faces[k].side;
      side["normal"] = {n.x(), n.y(), n.z()};
    } else {
      side["name"] = "tank walls";
    }
    const auto& t = ex.total()[k];
    side["coarse_in"] = double(t.coarse_in) * coarseVolume;
    side["coarse_out"] = double(t.coarse_out) * coarseVolume;
    side["fine_in"] = double(t.fine_in) * vf;
    side["fine_out"] = double(t.fine_out) * vf;
    side["owed"] = ex.owed()[k] * vf;
    auto rows = nlohmann::ordered_json::array();
    for (const auto& r : st.sides)
      if (std::size_t(r[1]) == k) rows.push_back({r[0], r[2], r[3], r[4], r[5], r[6]});
    side["rows"] = std::move(rows);
    sides.push_back(std::move(side));
  }
  return {{"spacing", o.cells().spacing()},
          {"imaginary_cells", o.cells().size()},
          {"inflow_cells", o.cells().inflowCells()},
          {"fine_particles",
           {{"fluid_initial", st.fluid_initial},
            {"fluid_max", st.fluid_max},
            {"fluid_final", f.count(Kind::Fluid)},
            {"wall", f.count(Kind::Wall)},
            {"dummy", f.count(Kind::Dummy)}}},
          {"births", st.births},
          {"removals", st.removals},
          {"fine_substeps", st.substeps},
          {"volume_drift", {{"final", o.volumeDrift()}, {"max_abs", st.drift_max}}},
          {"history_columns", {"time", "fine_fluid", "births", "removals", "volume_drift"}},
          {"history", hist},
          {"side_columns", {"time", "coarse_in", "coarse_out", "fine_in", "fine_out", "owed"}},
          {"sides", std::move(sides)},
          {"coarse_unattributed", ex.unattributed()}};
}

}  // namespace

nlohmann::ordered_json runSummary(const Simulation& sim, const std::string& status, double wall_s, double cpu_s,
                                  double end_time) {
  const Scene& scene = sim.scene();
  const RunStats& stats = sim.stats();
  const auto& failure = sim.failure();
  const auto& p = sim.coarse().particles();
  const double l3 = std::pow(scene.spacing, 3);
  const std::size_t fluid = p.count(Kind::Fluid);
  nlohmann::ordered_json j;
  j["status"] = status;
  if (!sim.provenance().is_null()) j["provenance"] = sim.provenance();
  j["end_time"] = sim.time();
  j["requested_end_time"] = end_time;
  j["steps"] = stats.steps;
  j["wall_time_s"] = wall_s;
  j["cpu_time_s"] = cpu_s;
  j["threads"] = omp_get_max_threads();
  j["particles"] = {
      {"fluid", fluid}, {"wall", p.count(Kind::Wall)}, {"dummy", p.count(Kind::Dummy)}, {"total", p.size()}};
  j["particle_steps_per_s"] = wall_s > 0 ? stats.particle_steps / wall_s : 0.0;
  j["ppe_iterations"] = {{"mean", stats.steps ? double(stats.ppe_iterations_sum) / stats.steps : 0.0},
                         {"max", stats.ppe_iterations_max},
                         {"unconverged_steps", stats.ppe_unconverged}};
  j["dt"] = {{"min", stats.steps ? stats.dt_min : 0.0}, {"max", stats.dt_max}};
  // in still water: the largest spurious speed; a diverged run's includes the step undone
  j["max_speed"] = std::max(stats.max_speed, failure.max_speed);
  j["max_speed_time"] = stats.max_speed_time;
  j["max_pressure"] = stats.max_pressure;  // of any fluid particle
  j["max_pressure_time"] = stats.max_pressure_time;
  j["collisions"] = stats.collisions;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && scene.tank.contains(p.pos[i])) ++inside;
  j["fluid_volume"] = {
      {"initial", sim.initialVolume()}, {"final", double(inside) * l3}, {"final_all", double(fluid) * l3}};
  if (!failure.reason.empty()) j["diverged"] = {{"reason", failure.reason}, {"time", sim.time()}};
  const Strays s = sim.strays();
  j["penetrations"] = {{"final", s.in_walls + s.through_walls},
                       {"max", stats.max_penetrations},
                       {"max_depth", stats.max_penetration_depth}};
  j["above_roof"] = s.above_roof;
  // Where the water is: coarse particles beyond the wall layers are removed and counted
  // (fluid.final == fluid.initial - over_rim - through_walls); fine particles that leave the
  // region are removed, the coarse level holding that water.
  j["lost"] = {{"fluid", {{"initial", sim.initialFluid()}, {"final", fluid}}},
               {"over_rim", stats.over_rim},
               {"through_walls", stats.through_walls},
               {"in_walls", {{"final", s.in_walls}, {"max", stats.max_penetrations}}},
               {"above_roof", {{"final", s.above_roof}, {"max", stats.max_above_roof}}},
               {"fine_removed", sim.overlap() ? sim.overlap()->stats().removals : 0L}};
  // The first particle through a wall; in a run that stopped for it, maybe in the step undone.
  const bool before = stats.first_through_time >= 0;
  if (before || failure.through_time >= 0) {
    const Vec3& x = before ? stats.first_through_at : failure.through_at;
    j["lost"]["first_through_wall"] = {{"time", before ? stats.first_through_time : failure.through_time},
                                       {"where", {x.x(), x.y(), x.z()}}};
  }
  const auto& t = sim.coarse().times();
  j["phase_times_s"] = phaseTimes(t);
  {
    const auto& e = stats.energy;
    j["energy"] = {{"viscous", e.viscous},
                   {"collisions", e.collisions},
                   {"pressure", e.pressure},
                   {"regularisation", e.regularisation}};
    auto cols = nlohmann::ordered_json::array();
    for (const char* c : kDiagnosticsNames) cols.push_back(c);
    auto rows = nlohmann::ordered_json::array();
    for (const auto& d : stats.diagnostics) rows.push_back(d);
    j["diagnostics"] = {{"interval", scene.diagnostics_interval}, {"columns", cols}, {"rows", rows}};
  }
  if (const OverlapStepper* o = sim.overlap()) {
    auto overlap = overlapSummary(*o, l3, j["phase_times_s"]);
    j["overlap"] = std::move(overlap);
  }
  j["phase_times_s"]["run"] = {{"rollback", stats.times.rollback_s},
                               {"checks", stats.times.checks_s},
                               {"diagnostics", stats.times.diagnostics_s},
                               {"probes", stats.times.probes_s}};
  j["scene"] = sceneToJson(scene);
  return j;
}

}  // namespace overmps
