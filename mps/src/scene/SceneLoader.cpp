#include "scene/SceneLoader.hpp"

#include <yaml-cpp/yaml.h>
#if __has_include(<yaml-cpp/depthguard.h>)
#include <yaml-cpp/depthguard.h>  // yaml-cpp >= 0.7: a nesting limit instead of a stack overflow
#define OVERMPS_YAML_DEPTH_GUARD 1
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/MachineMemory.hpp"
#include "scene/Footprint.hpp"
#include "scene/SceneOverride.hpp"
#include "scene/SceneReader.hpp"
#include "scene/YamlQuotes.hpp"

namespace overmps {
namespace {

std::string fmt(double v, const char* f = "%.4g") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void readNumerics(const SceneReader& r, const YAML::Node& n, Numerics& num) {
  const std::string k = "numerics";
  r.checkKeys(n, k,
              {"re_number_density", "re_laplacian", "gamma", "surface_threshold",
               "surface_density_ratio", "ppe_tolerance", "ppe_max_iterations", "compressibility",
               "collision_distance", "restitution", "wall_layers", "clamp_negative_pressure",
               "max_speed", "max_lost_fraction", "probe_radius", "sort_interval", "gradient", "ppe_coarse_cell",
               "ppe_coarse_size", "gradient_correction", "gradient_correction_threshold", "source",
               "pressure_wave_speed", "ds_distance", "shifting", "shifting_coefficient", "wall_pressure", "wall_distance"});
  auto get = [&](const char* key, double& v, auto check) {
    if (n[key]) v = (r.*check)(n[key], k + "." + key);
  };
  // Radii in spacings: below 1 a kernel holds no neighbour; the cap keeps the lattice sums and
  // cell ranges bounded (8 spacings already means about 2100 neighbours).
  auto radius = [&](const char* key, double& v) {
    if (n[key]) v = r.inRange(n[key], k + "." + key, 1.0, 8.0);
  };
  radius("re_number_density", num.re_number_density);
  radius("re_laplacian", num.re_laplacian);
  get("gamma", num.gamma, &SceneReader::nonNegative);
  get("surface_threshold", num.surface_threshold, &SceneReader::positive);
  get("surface_density_ratio", num.surface_density_ratio, &SceneReader::nonNegative);
  get("ppe_tolerance", num.ppe_tolerance, &SceneReader::positive);
  get("ppe_coarse_cell", num.ppe_coarse_cell, &SceneReader::nonNegative);
  get("compressibility", num.compressibility, &SceneReader::nonNegative);
  get("collision_distance", num.collision_distance, &SceneReader::nonNegative);
  get("restitution", num.restitution, &SceneReader::nonNegative);
  get("max_speed", num.max_speed, &SceneReader::positive);
  get("max_lost_fraction", num.max_lost_fraction, &SceneReader::nonNegative);
  if (n["probe_radius"]) num.probe_radius = r.inRange(n["probe_radius"], k + ".probe_radius", 0.5, 8.0);
  if (n["ppe_max_iterations"])
    num.ppe_max_iterations = r.integer(n["ppe_max_iterations"], k + ".ppe_max_iterations", 1, 1000000);
  if (n["wall_layers"]) num.wall_layers = r.integer(n["wall_layers"], k + ".wall_layers", 2, 8);
  if (n["ppe_coarse_size"])
    num.ppe_coarse_size = r.integer(n["ppe_coarse_size"], k + ".ppe_coarse_size", 1, 1000000);
  if (n["sort_interval"]) num.sort_interval = r.integer(n["sort_interval"], k + ".sort_interval", 0, 1000000);
  if (n["clamp_negative_pressure"])
    num.clamp_negative_pressure = r.boolean(n["clamp_negative_pressure"], k + ".clamp_negative_pressure");
  if (n["gradient"]) {
    num.gradient = r.string(n["gradient"], k + ".gradient");
    if (num.gradient != "conservative" && num.gradient != "minimum" && num.gradient != "difference")
      r.fail(n["gradient"], k + ".gradient", "must be 'minimum', 'conservative' or 'difference'");
  }
  if (n["gradient_correction"])
    num.gradient_correction = r.boolean(n["gradient_correction"], k + ".gradient_correction");
  if (n["gradient_correction_threshold"])
    num.gradient_correction_threshold =
        r.inRange(n["gradient_correction_threshold"], k + ".gradient_correction_threshold", 1e-6, 1.0);
  if (n["source"]) {
    num.source = r.string(n["source"], k + ".source");
    if (num.source != "mixed" && num.source != "high_order" && num.source != "high_order_ecs")
      r.fail(n["source"], k + ".source", "must be 'mixed', 'high_order' or 'high_order_ecs'");
  }
  get("pressure_wave_speed", num.pressure_wave_speed, &SceneReader::nonNegative);
  if (n["ds_distance"]) num.ds_distance = r.inRange(n["ds_distance"], k + ".ds_distance", 0.0, 1.0);
  if (n["shifting"]) {
    num.shifting = r.string(n["shifting"], k + ".shifting");
    if (num.shifting != "none" && num.shifting != "fickian" && num.shifting != "optimised")
      r.fail(n["shifting"], k + ".shifting", "must be 'none', 'fickian' or 'optimised'");
  }
  get("shifting_coefficient", num.shifting_coefficient, &SceneReader::nonNegative);
  if (n["wall_distance"]) num.wall_distance = r.inRange(n["wall_distance"], k + ".wall_distance", 0.0, 0.5);
  if (n["wall_pressure"]) {
    num.wall_pressure = r.string(n["wall_pressure"], k + ".wall_pressure");
    if (num.wall_pressure != "ppe" && num.wall_pressure != "pushing" && num.wall_pressure != "neumann")
      r.fail(n["wall_pressure"], k + ".wall_pressure", "must be 'ppe', 'pushing' or 'neumann'");
  }
  if (num.gamma > 1) r.fail(n["gamma"], k + ".gamma", "must lie in [0, 1]");
  if (num.max_lost_fraction > 1) r.fail(n["max_lost_fraction"], k + ".max_lost_fraction", "must lie in [0, 1]");
  if (num.ppe_coarse_cell > 0 && num.ppe_coarse_cell < 1)
    r.fail(n["ppe_coarse_cell"], k + ".ppe_coarse_cell", "must be 0 (Jacobi alone) or at least 1 spacing");
}

bool insideAnyObstacle(const Scene& s, const Vec3& p) {
  return std::any_of(s.obstacles.begin(), s.obstacles.end(),
                     [&](const Box& b) { return b.containsOpen(p); });
}


/// Refuses a scene whose particles would not fit: the estimate (scene/Footprint.hpp) against
/// the machine's memory, and the particle count against the 32-bit particle indices. Blames the
/// spacing of the level that needs the most.
void checkFits(const SceneReader& r, const YAML::Node& root, const Scene& s) {
  const Footprint coarse = estimateFootprint(s, s.spacing, std::nullopt);
  Footprint fine;
  if (s.overlap) fine = estimateFootprint(s, s.overlap->spacing, s.overlap->region);
  const bool fineWorst = fine.bytes > coarse.bytes;
  const Footprint& worst = fineWorst ? fine : coarse;
  const std::string key = fineWorst ? "overlap.spacing" : "resolution.spacing";
  const YAML::Node node = fineWorst ? root["overlap"]["spacing"] : root["resolution"]["spacing"];
  const std::string what = "the " + std::string(fineWorst ? "fine" : "coarse") + " level needs about " +
                           fmt(worst.particles(), "%.3g") + " particles (" + fmt(worst.fluid, "%.3g") +
                           " fluid, " + fmt(worst.wall + worst.dummy, "%.3g") + " wall and dummy)";
  const double bytes = coarse.bytes + fine.bytes, have = machineMemoryBytes();
  if (bytes > have)
    r.fail(node, key,
           what + " at about " + fmt(worst.bytesPerParticle(), "%.0f") + " bytes each: " +
               fmt(bytes / 1e9, "%.3g") + " GB in all, more than the " + fmt(have / 1e9, "%.3g") +
               " GB of memory of this machine");
  constexpr double kMaxIndex = std::numeric_limits<std::int32_t>::max();
  if (worst.particles() > kMaxIndex || worst.lattice_points > kMaxIndex)
    r.fail(node, key, what + " on a lattice of " + fmt(worst.lattice_points, "%.3g") +
                          " points, beyond the 2^31 - 1 that 32-bit particle indices address");
}

/// Checks the relations between keys: blocks inside the tank, probes in the water's reach.
void validate(const SceneReader& r, const YAML::Node& root, Scene& s) {
  const auto& t = s.tank;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& o = s.obstacles[i];
    if (!(t.contains(o.min) && t.contains(o.max)))
      r.fail(root["geometry"]["obstacles"][i], "geometry.obstacles[" + std::to_string(i) + "]",
             "obstacle lies outside the tank");
  }
  for (size_t i = 0; i < s.fluid.size(); ++i) {
    const auto& f = s.fluid[i];
    const std::string key = "fluid[" + std::to_string(i) + "]";
    const double eps = 1e-9;
    if (!((f.min.array() >= t.min.array() - eps).all() && (f.max.array() <= t.max.array() + eps).all()))
      r.fail(root["fluid"][i], key, "fluid block lies (partly) outside the tank");
    for (size_t j = 0; j < s.obstacles.size(); ++j) {
      const auto& o = s.obstacles[j];
      bool overlaps = (f.min.array() < o.max.array()).all() && (f.max.array() > o.min.array()).all();
      if (overlaps)
        r.fail(root["fluid"][i], key,
               "fluid block overlaps obstacle " + std::to_string(j) + " (geometry.obstacles[" +
                   std::to_string(j) + "])");
    }
    // A block thinner than one spacing holds no particle.
    if ((f.size().array() < s.spacing).any())
      r.fail(root["fluid"][i], key, "fluid block is thinner than one particle spacing");
  }
  const auto& pp = root["probes"] ? root["probes"]["pressure"] : YAML::Node();
  for (const auto& p : s.pressure_probes) {
    const std::string key = "probes.pressure." + p.name;
    if (!t.contains(p.position)) r.fail(pp[p.name], key, "probe lies outside the tank");
    if (insideAnyObstacle(s, p.position)) r.fail(pp[p.name], key, "probe lies inside an obstacle");
  }
  const auto& hp = root["probes"] ? root["probes"]["height"] : YAML::Node();
  for (const auto& h : s.height_probes) {
    const std::string key = "probes.height." + h.name;
    if (h.x < t.min.x() || h.x > t.max.x() || h.y < t.min.y() || h.y > t.max.y())
      r.fail(hp[h.name], key, "probe lies outside the tank");
  }
  if (s.overlap) {
    const auto& o = *s.overlap;
    const auto& on = root["overlap"];
    if (!(o.spacing < s.spacing))
      r.fail(on["spacing"], "overlap.spacing", "must be finer than resolution.spacing");
    if (!(t.contains(o.region.min) && t.contains(o.region.max)))
      r.fail(on["region"], "overlap.region", "region lies outside the tank");
    // Imaginary cells line the region band_layers deep from each truncated face: a narrower
    // region would be all band and no interior.
    const int fineCells = 2 * o.band_layers + 2;
    for (int a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      const double w = o.region.size()[a];
      if (w < 4 * s.spacing)
        r.fail(on["region"], "overlap.region",
               "region is smaller than four coarse spacings across (" + fmt(w) + " m along " + axis + ")");
      if (w < fineCells * o.spacing)
        r.fail(on["region"], "overlap.region",
               "region is smaller than 2 band_layers + 2 = " + std::to_string(fineCells) +
                   " fine spacings across (" + fmt(w) + " m along " + axis + ")");
    }
  }
  checkFits(r, root, s);
}

Scene parse(YAML::Node root, const std::string& file, const std::vector<std::string>& overrides) {
  SceneReader r(file);
  if (!root.IsDefined() || root.IsNull()) throw SceneError(file, 0, "", "the scene is empty");
  if (!root.IsMap()) r.fail(root, "", "a scene is a mapping of keys");
  for (const auto& o : overrides) r.overridden(applyOverride(root, o, file), o);

  r.checkKeys(root, "",
              {"name", "physics", "geometry", "fluid", "resolution", "time", "probes", "output",
               "numerics", "overlap"});
  for (const char* k : {"name", "geometry", "fluid", "resolution", "time"}) r.require(root, "", k);

  Scene s;
  s.file = file;
  s.name = r.string(root["name"], "name");
  if (s.name.empty()) r.fail(root["name"], "name", "must not be empty");

  if (const auto& ph = root["physics"]) {
    r.checkKeys(ph, "physics", {"density", "viscosity", "gravity"});
    if (ph["density"]) s.density = r.positive(ph["density"], "physics.density");
    if (ph["viscosity"]) s.viscosity = r.nonNegative(ph["viscosity"], "physics.viscosity");
    if (ph["gravity"]) s.gravity = r.vec3(ph["gravity"], "physics.gravity");
  }

  const auto& g = root["geometry"];
  r.checkKeys(g, "geometry", {"tank", "obstacles"});
  r.require(g, "geometry", "tank");
  r.checkKeys(g["tank"], "geometry.tank", {"min", "max", "open_top"});
  {
    r.require(g["tank"], "geometry.tank", "min");
    r.require(g["tank"], "geometry.tank", "max");
    s.tank = {r.vec3(g["tank"]["min"], "geometry.tank.min"), r.vec3(g["tank"]["max"], "geometry.tank.max")};
    for (int a = 0; a < 3; ++a)
      if (!(s.tank.max[a] > s.tank.min[a])) r.fail(g["tank"], "geometry.tank", "max must exceed min on every axis");
    if (g["tank"]["open_top"]) s.open_top = r.boolean(g["tank"]["open_top"], "geometry.tank.open_top");
  }
  if (const auto& obs = g["obstacles"]) {
    if (!obs.IsSequence()) r.fail(obs, "geometry.obstacles", "expected a list of boxes");
    for (size_t i = 0; i < obs.size(); ++i)
      s.obstacles.push_back(r.box(obs[i], "geometry.obstacles[" + std::to_string(i) + "]"));
  }

  const auto& fl = root["fluid"];
  if (!fl.IsSequence() || fl.size() == 0) r.fail(fl, "fluid", "expected a non-empty list of boxes");
  for (size_t i = 0; i < fl.size(); ++i) s.fluid.push_back(r.box(fl[i], "fluid[" + std::to_string(i) + "]"));

  const auto& res = root["resolution"];
  r.checkKeys(res, "resolution", {"spacing"});
  r.require(res, "resolution", "spacing");
  s.spacing = r.positive(res["spacing"], "resolution.spacing");

  const auto& tm = root["time"];
  r.checkKeys(tm, "time", {"end", "courant", "max_dt"});
  r.require(tm, "time", "end");
  s.end_time = r.positive(tm["end"], "time.end");
  if (tm["courant"]) s.courant = r.positive(tm["courant"], "time.courant");
  if (tm["max_dt"]) s.max_dt = r.positive(tm["max_dt"], "time.max_dt");
  if (s.courant > 1.0) r.fail(tm["courant"], "time.courant", "must not exceed 1");

  if (const auto& pr = root["probes"]) {
    r.checkKeys(pr, "probes", {"pressure", "height"});
    std::set<std::string> names;
    auto unique = [&](const YAML::Node& key, const std::string& name, const std::string& path) {
      if (name == "time") r.fail(key, path, "'time' is reserved for the first column of probes.csv");
      if (name.empty() || name.find_first_of(",\"") != std::string::npos)
        r.fail(key, path, "a probe name is a column of probes.csv: not empty, no comma or quote");
      if (!names.insert(name).second) r.fail(key, path, "probe name used twice");
    };
    if (const auto& p = pr["pressure"]) {
      if (!p.IsMap()) r.fail(p, "probes.pressure", "expected a mapping of name: [x, y, z]");
      for (auto it = p.begin(); it != p.end(); ++it) {
        auto name = r.string(it->first, "probes.pressure");
        unique(it->first, name, "probes.pressure." + name);
        s.pressure_probes.push_back({name, r.vec3(it->second, "probes.pressure." + name)});
      }
    }
    if (const auto& h = pr["height"]) {
      if (!h.IsMap()) r.fail(h, "probes.height", "expected a mapping of name: [x, y]");
      for (auto it = h.begin(); it != h.end(); ++it) {
        auto name = r.string(it->first, "probes.height");
        unique(it->first, name, "probes.height." + name);
        auto v = r.numbers(it->second, "probes.height." + name, 2);
        s.height_probes.push_back({name, v[0], v[1]});
      }
    }
  }

  if (const auto& out = root["output"]) {
    r.checkKeys(out, "output", {"vtk_interval", "checkpoint_steps", "checkpoint_wall_s", "diagnostics_interval"});
    if (out["diagnostics_interval"])
      s.diagnostics_interval = r.nonNegative(out["diagnostics_interval"], "output.diagnostics_interval");
    if (out["vtk_interval"]) s.vtk_interval = r.nonNegative(out["vtk_interval"], "output.vtk_interval");
    if (out["checkpoint_steps"])
      s.checkpoint_steps = r.integer(out["checkpoint_steps"], "output.checkpoint_steps", 0, 1000000000);
    if (out["checkpoint_wall_s"])
      s.checkpoint_wall_s = r.nonNegative(out["checkpoint_wall_s"], "output.checkpoint_wall_s");
    constexpr double kMaxFrames = 1e5;
    if (s.vtk_interval > 0 && s.end_time / s.vtk_interval > kMaxFrames)
      r.fail(out["vtk_interval"], "output.vtk_interval",
             "would write " + fmt(s.end_time / s.vtk_interval, "%.3g") + " VTK frames up to time.end, more than " +
                 fmt(kMaxFrames, "%.0f"));
  }
  if (const auto& num = root["numerics"]) readNumerics(r, num, s.numerics);

  if (const auto& ov = root["overlap"]) {
    r.checkKeys(ov, "overlap", {"spacing", "region", "band_layers", "chi0", "gradient", "birth_clearance", "virtual_neighbour", "hydrostatic_sampling", "band", "max_dt", "band_pressure_shift"});
    r.require(ov, "overlap", "spacing");
    r.require(ov, "overlap", "region");
    Overlap o;
    o.spacing = r.positive(ov["spacing"], "overlap.spacing");
    o.region = r.box(ov["region"], "overlap.region");
    if (ov["band_layers"]) o.band_layers = r.integer(ov["band_layers"], "overlap.band_layers", 1, 10);
    if (ov["chi0"]) {
      o.chi0 = r.number(ov["chi0"], "overlap.chi0");
      if (!(o.chi0 > 0 && o.chi0 < 1)) r.fail(ov["chi0"], "overlap.chi0", "a covered fraction: must lie in (0, 1)");
    }
    if (ov["band_pressure_shift"])
      o.band_pressure_shift = r.inRange(ov["band_pressure_shift"], "overlap.band_pressure_shift", -1.0, 1.0);
    if (ov["hydrostatic_sampling"])
      o.hydrostatic_sampling = r.boolean(ov["hydrostatic_sampling"], "overlap.hydrostatic_sampling");
    if (ov["virtual_neighbour"]) {
      o.virtual_neighbour = r.string(ov["virtual_neighbour"], "overlap.virtual_neighbour");
      if (o.virtual_neighbour != "cell" && o.virtual_neighbour != "centroid")
        r.fail(ov["virtual_neighbour"], "overlap.virtual_neighbour", "must be 'cell' or 'centroid'");
    }
    if (ov["band"]) {
      o.band = r.string(ov["band"], "overlap.band");
      if (o.band != "buffer" && o.band != "paper")
        r.fail(ov["band"], "overlap.band", "must be 'buffer' or 'paper'");
    }
    if (ov["max_dt"]) o.max_dt = r.nonNegative(ov["max_dt"], "overlap.max_dt");
    if (ov["birth_clearance"]) o.birth_clearance = r.nonNegative(ov["birth_clearance"], "overlap.birth_clearance");
    if (ov["gradient"]) {
      o.gradient = r.string(ov["gradient"], "overlap.gradient");
      if (o.gradient != "conservative" && o.gradient != "difference")
        r.fail(ov["gradient"], "overlap.gradient", "must be 'conservative' or 'difference'");
    }
    s.overlap = o;
  }
  validate(r, root, s);
  return s;
}

}  // namespace

Scene loadSceneFromString(const std::string& yaml, const std::string& file,
                          const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
#ifdef OVERMPS_YAML_DEPTH_GUARD
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(file, e.mark.line + 1, "",
                     "YAML syntax error: nested more than " + std::to_string(e.depth() - 1) + " levels deep");
#endif
  } catch (const YAML::Exception& e) {
    throw SceneError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (const int line = unclosedQuoteLine(yaml, root))
    throw SceneError(file, line, "", "YAML syntax error: a quoted string is never closed");
  try {
    return parse(root, file, overrides);
  } catch (const YAML::Exception& e) {
    throw SceneError(file, e.mark.line + 1, "", e.msg);
  }
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SceneError(path, 0, "", "is a directory, not a scene file");
  std::ifstream in(path);
  if (!in) throw SceneError(path, 0, "", "cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadSceneFromString(ss.str(), path, overrides);
}

}  // namespace overmps
