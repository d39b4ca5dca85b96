#include "scene/SceneJson.hpp"

namespace overmps {
namespace {
nlohmann::ordered_json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::ordered_json box(const Box& b) { return {{"min", vec(b.min)}, {"max", vec(b.max)}}; }
}  // namespace

nlohmann::ordered_json sceneToJson(const Scene& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["file"] = s.file;
  j["physics"] = {{"density", s.density}, {"viscosity", s.viscosity}, {"gravity", vec(s.gravity)}};
  auto obs = nlohmann::ordered_json::array();
  for (const auto& o : s.obstacles) obs.push_back(box(o));
  auto tank = box(s.tank);
  tank["open_top"] = s.open_top;
  j["geometry"] = {{"tank", tank}, {"obstacles", obs}};
  auto fl = nlohmann::ordered_json::array();
  for (const auto& f : s.fluid) fl.push_back(box(f));
  j["fluid"] = fl;
  j["resolution"] = {{"spacing", s.spacing}};
  j["time"] = {{"end", s.end_time}, {"courant", s.courant}, {"max_dt", s.max_dt}};
  nlohmann::ordered_json pp = nlohmann::ordered_json::object(), hp = nlohmann::ordered_json::object();
  for (const auto& p : s.pressure_probes) pp[p.name] = vec(p.position);
  for (const auto& h : s.height_probes) hp[h.name] = {h.x, h.y};
  j["probes"] = {{"pressure", pp}, {"height", hp}};
  j["output"] = {{"vtk_interval", s.vtk_interval},
                 {"checkpoint_steps", s.checkpoint_steps},
                 {"checkpoint_wall_s", s.checkpoint_wall_s},
                 {"diagnostics_interval", s.diagnostics_interval}};
  const auto& n = s.numerics;
  j["numerics"] = {{"re_number_density", n.re_number_density},
                   {"re_laplacian", n.re_laplacian},
                   {"gamma", n.gamma},
                   {"surface_threshold", n.surface_threshold},
                   {"surface_density_ratio", n.surface_density_ratio},
                   {"ppe_tolerance", n.ppe_tolerance},
                   {"ppe_max_iterations", n.ppe_max_iterations},
                   {"ppe_coarse_cell", n.ppe_coarse_cell},
                   {"ppe_coarse_size", n.ppe_coarse_size},
                   {"compressibility", n.compressibility},
                   {"collision_distance", n.collision_distance},
                   {"restitution", n.restitution},
                   {"wall_layers", n.wall_layers},
                   {"clamp_negative_pressure", n.clamp_negative_pressure},
                   {"max_speed", n.max_speed},
                   {"max_lost_fraction", n.max_lost_fraction},
                   {"probe_radius", n.probe_radius},
                   {"sort_interval", n.sort_interval},
                   {"gradient", n.gradient},
                   {"gradient_correction", n.gradient_correction},
                   {"gradient_correction_threshold", n.gradient_correction_threshold},
                   {"source", n.source},
                   {"pressure_wave_speed", n.pressure_wave_speed},
                   {"ds_distance", n.ds_distance},
                   {"shifting", n.shifting},
                   {"shifting_coefficient", n.shifting_coefficient},
                   {"wall_pressure", n.wall_pressure},
                   {"wall_distance", n.wall_distance}};
  if (s.overlap)
    j["overlap"] = {{"spacing", s.overlap->spacing},      {"region", box(s.overlap->region)},
                    {"band_layers", s.overlap->band_layers}, {"chi0", s.overlap->chi0},
                    {"gradient", s.overlap->gradient}, {"birth_clearance", s.overlap->birth_clearance},
                    {"virtual_neighbour", s.overlap->virtual_neighbour},
                    {"hydrostatic_sampling", s.overlap->hydrostatic_sampling},
                    {"band", s.overlap->band}, {"max_dt", s.overlap->max_dt},
                    {"band_pressure_shift", s.overlap->band_pressure_shift}};
  return j;
}

}  // namespace overmps
