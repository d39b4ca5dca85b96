#include "scene/SceneLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace overmps {
namespace {

/// Edit distance, for "did you mean" suggestions on misspelt keys.
int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = int(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = int(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// Walks the YAML tree with the key path and the file name at hand, so that every error can
/// name file, line and key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& msg) const {
    int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw SceneError(line > 0 ? file_ : file_ + " (or a --set override)", line, key, msg);
  }

  /// Rejects keys of `map` that are not in `allowed`, suggesting the nearest allowed one.
  void checkKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const auto key = it->first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string best;
      int bestD = 3;
      for (const auto& a : allowed) {
        int d = editDistance(key, a);
        if (d < bestD) bestD = d, best = a;
      }
      std::string msg = "unknown key";
      if (!best.empty()) msg += " (did you mean '" + best + "'?)";
      else {
        msg += "; allowed here:";
        for (const auto& a : allowed) msg += " " + a;
      }
      throw SceneError(file_, it->first.Mark().line + 1, join(path, key), msg);
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "must be finite, got '" + n.Scalar() + "'");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    double v = number(n, key);
    if (!(v > 0)) fail(n, key, "must be positive, got " + n.Scalar());
    return v;
  }
  double nonNegative(const YAML::Node& n, const std::string& key) const {
    double v = number(n, key);
    if (v < 0) fail(n, key, "must not be negative, got " + n.Scalar());
    return v;
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    if (!n.IsScalar()) fail(n, key, "expected an integer");
    int v;
    try {
      v = n.as<int>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected an integer, got '" + n.Scalar() + "'");
    }
    if (v < lo || v > hi)
      fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false, got '" + n.Scalar() + "'");
    }
  }
  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, size_t count) const {
    if (!n.IsSequence() || n.size() != count)
      fail(n, key, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> v;
    for (size_t i = 0; i < count; ++i) v.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
    return v;
  }
  Vec3 vec3(const YAML::Node& n, const std::string& key) const {
    auto v = numbers(n, key, 3);
    return {v[0], v[1], v[2]};
  }
  Box box(const YAML::Node& n, const std::string& key) const {
    checkKeys(n, key, {"min", "max"});
    require(n, key, "min");
    require(n, key, "max");
    Box b{vec3(n["min"], key + ".min"), vec3(n["max"], key + ".max")};
    for (int a = 0; a < 3; ++a)
      if (!(b.max[a] > b.min[a])) fail(n, key, "max must exceed min on every axis");
    return b;
  }
  void require(const YAML::Node& map, const std::string& path, const std::string& key) const {
    if (!map[key]) fail(map, join(path, key), "missing required key");
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// Applies one `key.path=value` override to the tree; value is parsed as YAML.
void applyOverride(YAML::Node root, const std::string& spec) {
  auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set", 0, spec, "expected key.path=value");
  const std::string path = spec.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw SceneError("--set", 0, path, "value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const auto& p = parts[i];
    if (node.IsSequence()) {
      size_t idx;
      try {
        idx = std::stoul(p);
      } catch (...) {
        throw SceneError("--set", 0, path, "'" + p + "' indexes a list: use a number");
      }
      if (idx >= node.size()) throw SceneError("--set", 0, path, "index out of range");
      node.reset(node[idx]);
    } else {
      if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[p]);
    }
  }
  if (node.IsSequence()) {
    size_t idx = std::stoul(parts.back());
    if (idx >= node.size()) throw SceneError("--set", 0, path, "index out of range");
    node[idx] = value;
  } else {
    node[parts.back()] = value;
  }
}

void readNumerics(const Reader& r, const YAML::Node& n, Numerics& num) {
  const std::string k = "numerics";
  r.checkKeys(n, k,
              {"re_number_density", "re_laplacian", "gamma", "surface_threshold",
               "surface_density_ratio", "ppe_tolerance", "ppe_max_iterations", "compressibility",
               "collision_distance", "restitution", "wall_layers", "clamp_negative_pressure",
               "max_speed", "probe_radius", "sort_interval", "gradient", "ppe_coarse_cell",
               "ppe_coarse_size"});
  auto get = [&](const char* key, double& v, auto check) {
    if (n[key]) v = (r.*check)(n[key], k + "." + key);
  };
  get("re_number_density", num.re_number_density, &Reader::positive);
  get("re_laplacian", num.re_laplacian, &Reader::positive);
  get("gamma", num.gamma, &Reader::nonNegative);
  get("surface_threshold", num.surface_threshold, &Reader::positive);
  get("surface_density_ratio", num.surface_density_ratio, &Reader::nonNegative);
  get("ppe_tolerance", num.ppe_tolerance, &Reader::positive);
  get("ppe_coarse_cell", num.ppe_coarse_cell, &Reader::nonNegative);
  get("compressibility", num.compressibility, &Reader::nonNegative);
  get("collision_distance", num.collision_distance, &Reader::nonNegative);
  get("restitution", num.restitution, &Reader::nonNegative);
  get("max_speed", num.max_speed, &Reader::positive);
  get("probe_radius", num.probe_radius, &Reader::positive);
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
  if (num.gamma > 1) r.fail(n["gamma"], k + ".gamma", "must lie in [0, 1]");
  if (num.ppe_coarse_cell > 0 && num.ppe_coarse_cell < 1)
    r.fail(n["ppe_coarse_cell"], k + ".ppe_coarse_cell", "must be 0 (Jacobi alone) or at least 1 spacing");
  if (num.re_number_density < 1.0 || num.re_laplacian < 1.0)
    r.fail(n, k, "kernel radii below 1 spacing have no neighbours");
}

bool insideAnyObstacle(const Scene& s, const Vec3& p) {
  return std::any_of(s.obstacles.begin(), s.obstacles.end(),
                     [&](const Box& b) { return b.containsOpen(p); });
}

/// Checks the relations between keys: blocks inside the tank, probes in the water's reach.
void validate(const Reader& r, const YAML::Node& root, Scene& s) {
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
  // Memory guard: about 200 bytes per particle including neighbour lists.
  const double cells = (t.size() / s.spacing).array().ceil().prod();
  if (cells > 2.0e8)
    r.fail(root["resolution"]["spacing"], "resolution.spacing",
           "the tank would hold about " + std::to_string(long(cells)) +
               " particles, beyond this solver's limit of 2e8");
  if (s.overlap) {
    const auto& o = *s.overlap;
    const auto& on = root["overlap"];
    if (!(o.spacing < s.spacing))
      r.fail(on["spacing"], "overlap.spacing", "must be finer than resolution.spacing");
    if (!(t.contains(o.region.min) && t.contains(o.region.max)))
      r.fail(on["region"], "overlap.region", "region lies outside the tank");
    if ((o.region.size().array() < 4 * s.spacing).any())
      r.fail(on["region"], "overlap.region", "region is smaller than four coarse spacings across");
  }
}

Scene parse(YAML::Node root, const std::string& file, const std::vector<std::string>& overrides) {
  Reader r(file);
  if (!root.IsDefined() || root.IsNull()) throw SceneError(file, 0, "", "the scene is empty");
  if (!root.IsMap()) r.fail(root, "", "a scene is a mapping of keys");
  for (const auto& o : overrides) applyOverride(root, o);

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
      if (!names.insert(name).second) r.fail(key, path, "probe name used twice");
    };
    if (const auto& p = pr["pressure"]) {
      if (!p.IsMap()) r.fail(p, "probes.pressure", "expected a mapping of name: [x, y, z]");
      for (auto it = p.begin(); it != p.end(); ++it) {
        auto name = it->first.as<std::string>();
        unique(it->first, name, "probes.pressure." + name);
        s.pressure_probes.push_back({name, r.vec3(it->second, "probes.pressure." + name)});
      }
    }
    if (const auto& h = pr["height"]) {
      if (!h.IsMap()) r.fail(h, "probes.height", "expected a mapping of name: [x, y]");
      for (auto it = h.begin(); it != h.end(); ++it) {
        auto name = it->first.as<std::string>();
        unique(it->first, name, "probes.height." + name);
        auto v = r.numbers(it->second, "probes.height." + name, 2);
        s.height_probes.push_back({name, v[0], v[1]});
      }
    }
  }

  if (const auto& out = root["output"]) {
    r.checkKeys(out, "output", {"vtk_interval"});
    if (out["vtk_interval"]) s.vtk_interval = r.nonNegative(out["vtk_interval"], "output.vtk_interval");
  }
  if (const auto& num = root["numerics"]) readNumerics(r, num, s.numerics);

  if (const auto& ov = root["overlap"]) {
    r.checkKeys(ov, "overlap", {"spacing", "region", "band_layers", "chi0", "gradient", "birth_clearance", "virtual_neighbour", "hydrostatic_sampling"});
    r.require(ov, "overlap", "spacing");
    r.require(ov, "overlap", "region");
    Overlap o;
    o.spacing = r.positive(ov["spacing"], "overlap.spacing");
    o.region = r.box(ov["region"], "overlap.region");
    if (ov["band_layers"]) o.band_layers = r.integer(ov["band_layers"], "overlap.band_layers", 1, 10);
    if (ov["chi0"]) o.chi0 = r.positive(ov["chi0"], "overlap.chi0");
    if (ov["hydrostatic_sampling"])
      o.hydrostatic_sampling = r.boolean(ov["hydrostatic_sampling"], "overlap.hydrostatic_sampling");
    if (ov["virtual_neighbour"]) {
      o.virtual_neighbour = r.string(ov["virtual_neighbour"], "overlap.virtual_neighbour");
      if (o.virtual_neighbour != "cell" && o.virtual_neighbour != "centroid")
        r.fail(ov["virtual_neighbour"], "overlap.virtual_neighbour", "must be 'cell' or 'centroid'");
    }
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
  } catch (const YAML::ParserException& e) {
    throw SceneError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  try {
    return parse(root, file, overrides);
  } catch (const YAML::Exception& e) {
    throw SceneError(file, e.mark.line + 1, "", e.msg);
  }
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path, 0, "", "cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return loadSceneFromString(ss.str(), path, overrides);
}

}  // namespace overmps
