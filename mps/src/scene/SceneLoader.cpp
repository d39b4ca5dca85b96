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
#include <type_traits>
#include <variant>

#include "core/MachineMemory.hpp"
#include "scene/Footprint.hpp"
#include "scene/SceneKeys.hpp"
#include "scene/SceneOverride.hpp"
#include "scene/SceneReader.hpp"
#include "scene/YamlQuotes.hpp"

namespace overmps {
namespace {

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

std::string fmt(double v, const char* f = "%.4g") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

/// Reads the keys of the table (scene/SceneKeys.cpp) into a Scene: each with its type and
/// range, in the table's order; sections reject keys the table does not list.
class TableReader {
 public:
  TableReader(const SceneReader& r, Scene& s) : r_(r), s_(s) {}

  /// The keys of section `path` ("" for the top level) from its mapping `node`.
  void section(const YAML::Node& node, const std::string& path) {
    const auto kids = children(path);
    std::vector<std::string> names;
    for (const auto* k : kids) names.push_back(k->name());
    r_.checkKeys(node, path, names);
    for (const auto* k : kids)
      if (k->required) r_.require(node, path, k->name());
    readChildren(node, kids);
  }

 private:
  static std::vector<const SceneKey*> children(const std::string& path) {
    std::vector<const SceneKey*> v;
    for (const auto& k : sceneKeys())
      if (k.parent() == path) v.push_back(&k);
    return v;
  }

  void readChildren(const YAML::Node& node, const std::vector<const SceneKey*>& kids) {
    for (const auto* k : kids)
      if (const YAML::Node n = node[k->name()]) read(*k, n);
  }

  void read(const SceneKey& k, const YAML::Node& n) {
    const std::string& key = k.path;
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, Section>) {
            if (v.engage) v.engage(s_);
            section(n, key);
          } else if constexpr (std::is_same_v<V, Field<double>>) {
            const double x = r_.number(n, key);
            if (auto why = k.range.violation(x, n.Scalar()); !why.empty()) r_.fail(n, key, why);
            v(s_) = x;
          } else if constexpr (std::is_same_v<V, Field<int>>) {
            const bool bounded = k.range.kind == Range::Kind::Closed;
            v(s_) = r_.integer(n, key, bounded ? int(k.range.lo) : std::numeric_limits<int>::min(),
                               bounded ? int(k.range.hi) : std::numeric_limits<int>::max());
          } else if constexpr (std::is_same_v<V, Field<bool>>) {
            v(s_) = r_.boolean(n, key);
          } else if constexpr (std::is_same_v<V, Field<std::string>>) {
            v(s_) = r_.string(n, key);
            if (k.range.kind == Range::Kind::NonEmpty && v(s_).empty()) r_.fail(n, key, "must not be empty");
          } else if constexpr (std::is_same_v<V, Choice>) {
            const std::string w = r_.string(n, key);
            for (std::size_t i = 0; i < v.choices.size(); ++i)
              if (w == v.choices[i]) return v.set(s_, int(i));
            std::string msg = "must be";
            for (std::size_t i = 0; i < v.choices.size(); ++i)
              msg += (i == 0 ? " '" : i + 1 == v.choices.size() ? " or '" : ", '") + v.choices[i] + "'";
            r_.fail(n, key, msg);
          } else if constexpr (std::is_same_v<V, ChoiceSet>) {
            if (!n.IsSequence()) r_.fail(n, key, "expected a list of words: [" + join(v.choices, ", ") + "]");
            unsigned bits = 0;
            for (std::size_t i = 0; i < n.size(); ++i) {
              const std::string item = key + "[" + std::to_string(i) + "]";
              const std::string w = r_.string(n[i], item);
              const auto at = std::find(v.choices.begin(), v.choices.end(), w);
              if (at == v.choices.end()) r_.fail(n[i], item, "'" + w + "' is none of: " + join(v.choices, ", "));
              const unsigned bit = 1u << unsigned(at - v.choices.begin());
              if (bits & bit) r_.fail(n[i], item, "'" + w + "' given twice");
              bits |= bit;
            }
            if (k.range.kind == Range::Kind::NonEmpty && bits == 0) r_.fail(n, key, "must not be empty");
            v.field(s_) = bits;
          } else if constexpr (std::is_same_v<V, Field<Vec3>>) {
            v(s_) = r_.vec3(n, key);
          } else if constexpr (std::is_same_v<V, Field<Box>>) {
            // A box's own keys (min, max) and those the table lists below it (tank.open_top).
            const auto kids = children(key);
            std::vector<std::string> extra;
            for (const auto* c : kids) extra.push_back(c->name());
            v(s_) = r_.box(n, key, extra);
            readChildren(n, kids);
          } else if constexpr (std::is_same_v<V, Field<std::vector<std::string>>>) {
            if (!n.IsSequence()) r_.fail(n, key, "expected a list of names");
            v(s_).clear();
            for (std::size_t i = 0; i < n.size(); ++i)
              v(s_).push_back(r_.string(n[i], key + "[" + std::to_string(i) + "]"));
          } else if constexpr (std::is_same_v<V, Field<std::vector<Box>>>) {
            const bool nonEmpty = k.range.kind == Range::Kind::NonEmpty;
            if (!n.IsSequence() || (nonEmpty && n.size() == 0))
              r_.fail(n, key, nonEmpty ? "expected a non-empty list of boxes" : "expected a list of boxes");
            for (std::size_t i = 0; i < n.size(); ++i)
              v(s_).push_back(r_.box(n[i], key + "[" + std::to_string(i) + "]"));
          } else if constexpr (std::is_same_v<V, Field<std::vector<PressureProbe>>>) {
            if (!n.IsMap()) r_.fail(n, key, "expected a mapping of name: [x, y, z]");
            for (auto it = n.begin(); it != n.end(); ++it) {
              const auto name = probeName(it->first, key);
              v(s_).push_back({name, r_.vec3(it->second, key + "." + name)});
            }
          } else if constexpr (std::is_same_v<V, Field<std::vector<HeightProbe>>>) {
            if (!n.IsMap()) r_.fail(n, key, "expected a mapping of name: [x, y]");
            for (auto it = n.begin(); it != n.end(); ++it) {
              const auto name = probeName(it->first, key);
              const auto xy = r_.numbers(it->second, key + "." + name, 2);
              v(s_).push_back({name, xy[0], xy[1]});
            }
          }
        },
        k.value);
  }

  /// A probe's name is a column of probes.csv: one line, not "time", no comma or quote, unique
  /// over both kinds of probe.
  std::string probeName(const YAML::Node& keyNode, const std::string& kind) {
    const auto name = r_.string(keyNode, kind);
    const std::string path = kind + "." + name;
    if (name == "time") r_.fail(keyNode, path, "'time' is reserved for the first column of probes.csv");
    if (name.empty() || name.find_first_of(",\"") != std::string::npos)
      r_.fail(keyNode, path, "a probe name is a column of probes.csv: not empty, no comma or quote");
    if (!probeNames_.insert(name).second) r_.fail(keyNode, path, "probe name used twice");
    return name;
  }

  const SceneReader& r_;
  Scene& s_;
  std::set<std::string> probeNames_;
};

bool insideAnyObstacle(const Scene& s, const Vec3& p) {
  return std::any_of(s.obstacles.begin(), s.obstacles.end(), [&](const Box& b) { return b.containsOpen(p); });
}

/// "[x, y, z] to [x, y, z]", for messages.
std::string fmtBox(const Box& b) {
  auto v = [](const Vec3& p) { return "[" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) + "]"; };
  return v(b.min) + " to " + v(b.max);
}

/// The region grown outward to the fine lattice (origin tank.min, edge overlap.spacing), then
/// clipped to the tank: the imaginary cells are the lattice's cells, and a face between two
/// lattice planes would leave a slab along it with no cell and its face without inflow cells
/// (overlap/ImaginaryCells.cpp: a face at 1.232 m, cells to 1.22 m, bore nothing). A coordinate
/// already on a plane is kept as written. The checks of validate() read the region as given.
Box onFineLattice(const Box& b, const Scene& s) {
  const double l = s.overlap->spacing, eps = 1e-9;
  Box g = b;
  for (int a = 0; a < 3; ++a) {
    const double o = s.tank.min[a], lo = (b.min[a] - o) / l, hi = (b.max[a] - o) / l;
    if (std::abs(lo - std::round(lo)) > eps) g.min[a] = o + std::floor(lo) * l;
    if (std::abs(hi - std::round(hi)) > eps) g.max[a] = o + std::ceil(hi) * l;
  }
  g.min = g.min.cwiseMax(s.tank.min);
  g.max = g.max.cwiseMin(s.tank.max);
  return g;
}

/// overlap.around: the bounding box of the named probes (a height probe is its column, from
/// the tank's floor to the highest initial water, which is as high as the water it measures can
/// stand), grown by margin coarse spacings and clipped to the tank.
Box regionAround(const SceneReader& r, const YAML::Node& on, const Scene& s) {
  const auto& o = *s.overlap;
  const auto& list = on["around"];
  if (o.around.empty()) r.fail(list, "overlap.around", "must name at least one probe");
  double top = s.tank.min.z();
  for (const auto& f : s.fluid) top = std::max(top, f.max.z());
  Box b{Vec3::Constant(std::numeric_limits<double>::infinity()),
        Vec3::Constant(-std::numeric_limits<double>::infinity())};
  auto add = [&](const Vec3& p) {
    b.min = b.min.cwiseMin(p);
    b.max = b.max.cwiseMax(p);
  };
  for (std::size_t i = 0; i < o.around.size(); ++i) {
    const std::string& name = o.around[i];
    const auto pp = std::find_if(s.pressure_probes.begin(), s.pressure_probes.end(),
                                 [&](const PressureProbe& q) { return q.name == name; });
    const auto hp = std::find_if(s.height_probes.begin(), s.height_probes.end(),
                                 [&](const HeightProbe& q) { return q.name == name; });
    if (pp != s.pressure_probes.end()) {
      add(pp->position);
    } else if (hp != s.height_probes.end()) {
      add(Vec3(hp->x, hp->y, s.tank.min.z()));
      add(Vec3(hp->x, hp->y, top));
    } else {
      std::string names;
      for (const auto& q : s.pressure_probes) names += (names.empty() ? "" : ", ") + q.name;
      for (const auto& q : s.height_probes) names += (names.empty() ? "" : ", ") + q.name;
      r.fail(
          list[i], "overlap.around[" + std::to_string(i) + "]",
          "'" + name + "' is not a probe of this scene (" + (names.empty() ? "it has none" : "probes: " + names) + ")");
    }
  }
  const Vec3 grow = Vec3::Constant(o.margin * s.spacing);
  b.min = (b.min - grow).cwiseMax(s.tank.min);
  b.max = (b.max + grow).cwiseMin(s.tank.max);
  return b;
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
                           fmt(worst.particles(), "%.3g") + " particles (" + fmt(worst.fluid, "%.3g") + " fluid, " +
                           fmt(worst.wall + worst.dummy, "%.3g") + " wall and dummy)";
  const double bytes = coarse.bytes + fine.bytes, have = machineMemoryBytes();
  if (bytes > have)
    r.fail(node, key,
           what + " at about " + fmt(worst.bytesPerParticle(), "%.0f") + " bytes each: " + fmt(bytes / 1e9, "%.3g") +
               " GB in all, more than the " + fmt(have / 1e9, "%.3g") + " GB of memory of this machine");
  constexpr double kMaxIndex = std::numeric_limits<std::int32_t>::max();
  if (worst.particles() > kMaxIndex || worst.lattice_points > kMaxIndex)
    r.fail(node, key,
           what + " on a lattice of " + fmt(worst.lattice_points, "%.3g") +
               " points, beyond the 2^31 - 1 that 32-bit particle indices address");
}

/// Checks the relations between keys: blocks inside the tank, probes in the water's reach.
void validate(const SceneReader& r, const YAML::Node& root, Scene& s) {
  constexpr double kMaxFrames = 1e5;
  if (s.vtk_interval > 0 && s.end_time / s.vtk_interval > kMaxFrames)
    r.fail(root["output"]["vtk_interval"], "output.vtk_interval",
           "would write " + fmt(s.end_time / s.vtk_interval, "%.3g") + " VTK frames up to time.end, more than " +
               fmt(kMaxFrames, "%.0f"));
  const auto& t = s.tank;
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& o = s.obstacles[i];
    if (!(t.contains(o.min) && t.contains(o.max)))
      r.fail(root["geometry"]["obstacles"][i], "geometry.obstacles[" + std::to_string(i) + "]",
             "obstacle lies outside the tank");
    // Each box has a lattice of its own under numerics.obstacle_walls: faces: two boxes that
    // meet would put their layers on top of each other and count a shared face as wet.
    for (size_t j = 0; j < i && s.numerics.obstacle_walls == ObstacleWalls::Faces; ++j) {
      const auto& q = s.obstacles[j];
      if ((o.min.array() <= q.max.array()).all() && (o.max.array() >= q.min.array()).all())
        r.fail(root["geometry"]["obstacles"][i], "geometry.obstacles[" + std::to_string(i) + "]",
               "touches or overlaps obstacle " + std::to_string(j) +
                   ", which numerics.obstacle_walls: faces cannot build (each box is a lattice of its own)");
    }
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
        r.fail(
            root["fluid"][i], key,
            "fluid block overlaps obstacle " + std::to_string(j) + " (geometry.obstacles[" + std::to_string(j) + "])");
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
    const auto& on = root["overlap"];
    // An empty around beside a region is the resolved scene's (run.json) way of saying "not
    // used"; a region beside a non-empty around must be the one it builds (the resolved scene
    // again, loaded back).
    const bool region = on["region"].IsDefined();
    const bool around = !s.overlap->around.empty() || (on["around"].IsDefined() && !region);
    if (!region && !around) r.fail(on, "overlap", "needs a region: overlap.region, or overlap.around with probe names");
    if (around) {
      const Box built = regionAround(r, on, s), used = onFineLattice(built, s);
      const Box& given = s.overlap->region;
      if (region && (used.min != given.min || used.max != given.max))
        r.fail(on["around"], "overlap.around",
               "give overlap.region or overlap.around, not both (around builds " + fmtBox(used) + ")");
      s.overlap->region = built;
    }
    const auto& o = *s.overlap;
    const YAML::Node rn = on[around ? "around" : "region"];
    const std::string rk = around ? "overlap.around" : "overlap.region";
    const std::string built = around ? " (built: " + fmtBox(o.region) + ")" : "";
    if (!(o.spacing < s.spacing)) r.fail(on["spacing"], "overlap.spacing", "must be finer than resolution.spacing");
    if (!(t.contains(o.region.min) && t.contains(o.region.max))) r.fail(rn, rk, "region lies outside the tank" + built);
    // Imaginary cells line the region band_layers deep from each truncated face: a narrower
    // region would be all band and no interior.
    const int fineCells = 2 * o.band_layers + 2;
    for (int a = 0; a < 3; ++a) {
      const std::string axis(1, "xyz"[a]);
      const double w = o.region.size()[a];
      if (w < 4 * s.spacing)
        r.fail(rn, rk,
               "region is smaller than four coarse spacings across (" + fmt(w) + " m along " + axis + ")" + built);
      if (w < fineCells * o.spacing)
        r.fail(rn, rk,
               "region is smaller than 2 band_layers + 2 = " + std::to_string(fineCells) + " fine spacings across (" +
                   fmt(w) + " m along " + axis + ")" + built);
    }
    // Checked as given (or built), used as grown to the lattice.
    s.overlap->region = onFineLattice(o.region, s);
  }
  checkFits(r, root, s);
}

Scene parse(YAML::Node root, const std::string& file, const std::vector<std::string>& overrides) {
  SceneReader r(file);
  if (!root.IsDefined() || root.IsNull()) throw SceneError(file, 0, "", "the scene is empty");
  if (!root.IsMap()) r.fail(root, "", "a scene is a mapping of keys");
  for (const auto& o : overrides) r.overridden(applyOverride(root, o, file), o);

  Scene s;
  s.file = file;
  TableReader(r, s).section(root, "");
  validate(r, root, s);
  return s;
}

}  // namespace

Scene loadSceneFromString(const std::string& yaml, const std::string& file, const std::vector<std::string>& overrides) {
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
