#include "comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <spdlog/spdlog.h>

#include "depth_map.hpp"
#include "experiment_reader.hpp"
#include "gnuplot_plotter.hpp"
#include "input_error.hpp"
#include "particle_surface.hpp"
#include "probes_csv_reader.hpp"
#include "sha256.hpp"
#include "surface_distance.hpp"

namespace overmps::compare {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json optNum(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); }
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

bool probeName(const std::string& n, char c) {
  return n.size() >= 2 && n[0] == c &&
         std::all_of(n.begin() + 1, n.end(), [](char d) { return std::isdigit(static_cast<unsigned char>(d)); });
}

json pressureJson(const TimeSeries& s, const MetricParams& mp) {
  auto st = pressureStats(s, mp);
  return {{"peak", num(st.peak)},
          {"peak_time", num(st.peak_time)},
          {"onset_time", optNum(st.onset_time)},
          {"peak_box", num(st.peak_box)},
          {"peak_box_time", num(st.peak_box_time)},
          {"raw_over_box", optNum(st.raw_over_box)},
          {"impulse", optNum(st.impulse)},
          {"t_begin", num(s.tBegin())},
          {"t_end", num(s.tEnd())}};
}
json pressureCmpJson(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp) {
  auto c = comparePressure(s, r, mp);
  return {{"peak_rel_error", num(c.peak_rel_error)},
          {"peak_ratio", num(c.peak_ratio)},
          {"peak_time_error", num(c.peak_time_error)},
          {"onset_time_error", optNum(c.onset_time_error)},
          {"peak_box_rel_error", num(c.peak_box_rel_error)},
          {"peak_box_ratio", num(c.peak_box_ratio)},
          {"impulse_ratio", optNum(c.impulse_ratio)},
          {"window_rms_error", optNum(c.window_rms_error)},
          {"window_mae", optNum(c.window_mae)},
          {"window_begin", optNum(c.window_begin)},
          {"window_end", optNum(c.window_end)},
          {"window_samples", c.window_samples}};
}
json heightJson(const TimeSeries& s, const MetricParams& mp) {
  auto st = heightStats(s, mp);
  return {{"initial", num(st.initial)},   {"max", num(st.max)},
          {"max_time", num(st.max_time)}, {"arrival_time", optNum(st.arrival_time)},
          {"t_begin", num(s.tBegin())},   {"t_end", num(s.tEnd())}};
}
json heightCmpJson(const TimeSeries& s, const TimeSeries& r, const MetricParams& mp) {
  auto c = compareHeight(s, r, mp);
  return {{"nmae", optNum(c.nmae)},
          {"arrival_time_error", optNum(c.arrival_time_error)},
          {"max_rel_error", num(c.max_rel_error)},
          {"max_time_error", num(c.max_time_error)},
          {"t_begin", num(c.t_begin)},
          {"t_end", num(c.t_end)},
          {"samples", c.samples}};
}
json distJson(const DistanceStats& d) {
  if (d.count == 0) return {{"count", 0}, {"mean", nullptr}, {"p95", nullptr}, {"max", nullptr}};
  return {{"count", d.count}, {"mean", d.mean}, {"p95", d.p95}, {"max", d.max}};
}
json volumeJson(const json& j) {
  if (!j.is_object() || !j.contains("initial") || !j.contains("final") || !j["initial"].is_number() ||
      !j["final"].is_number())
    return nullptr;
  double a = j["initial"].get<double>(), b = j["final"].get<double>();
  return {{"initial", a}, {"final", b}, {"rel_change", a != 0 ? json((b - a) / a) : json(nullptr)}};
}

/// Probe signals of one source compared to the references that have the same probe.
json probeBlock(const std::map<std::string, TimeSeries>& sig, const std::map<std::string, TimeSeries>* exp,
                const std::map<std::string, TimeSeries>* vof, const MetricParams& mp) {
  json out = json::object();
  for (const auto& [name, s] : sig) {
    if (s.empty()) continue;
    bool p = isPressureProbe(name), h = isHeightProbe(name);
    if (!p && !h) continue;
    json j = p ? pressureJson(s, mp) : heightJson(s, mp);
    auto ref = [&](const std::map<std::string, TimeSeries>* m, const char* key) {
      if (!m) return;
      auto it = m->find(name);
      if (it == m->end() || it->second.empty()) return;
      j[key] = p ? pressureCmpJson(s, it->second, mp) : heightCmpJson(s, it->second, mp);
    };
    ref(exp, "vs_exp");
    ref(vof, "vs_vof");
    out[name] = j;
  }
  return out;
}

std::optional<Box> tankOf(const RunInfo& info) {
  const auto& j = info.raw;
  if (j.contains("scene") && j["scene"].is_object() && j["scene"].contains("geometry") &&
      j["scene"]["geometry"].is_object() && j["scene"]["geometry"].contains("tank"))
    return boxFromJson(j["scene"]["geometry"]["tank"]);
  return std::nullopt;
}

DepthGrid gridFor(const RunInfo& info, double cell) {
  DepthGrid g;
  g.cell = cell;
  if (auto b = tankOf(info)) {
    g.x0 = b->min[0];
    g.y0 = b->min[1];
    g.x1 = b->max[0];
    g.y1 = b->max[1];
  }
  return g;
}

/// A VOF case's block of metrics.json: its probes against the experiment, its run figures.
json vofJson(const VofCase& c, const std::map<std::string, TimeSeries>* exp, const MetricParams& mp) {
  std::map<std::string, TimeSeries> sig = c.pressure;
  for (const auto& [k, v] : c.height) sig[k] = v;
  json v = probeBlock(sig, exp, nullptr, mp);
  v["dir"] = c.dir.string();
  v["wall_time_s"] = optNum(c.wall_time_s);
  v["execution_time_s"] = optNum(c.execution_time_s);
  v["end_time"] = optNum(c.end_time);
  v["steps"] = c.steps ? json(*c.steps) : json(nullptr);
  v["cells"] = c.cells ? json(*c.cells) : json(nullptr);
  v["ppe_iterations"] = {{"mean", optNum(c.p_rgh_iterations_mean)},
                         {"max", c.p_rgh_iterations_max ? json(*c.p_rgh_iterations_max) : json(nullptr)},
                         {"what", "iterations of the first p_rgh solve of each time step (solverInfo)"}};
  if (c.water_volume && !c.water_volume->empty()) {
    double a = c.water_volume->v.front(), b = c.water_volume->v.back();
    v["water_volume"] = {{"initial", a}, {"final", b}, {"rel_change", a != 0 ? json((b - a) / a) : json(nullptr)}};
  } else {
    v["water_volume"] = nullptr;
  }
  v["surface_times"] = json::array();
  for (const auto& s : c.surfaces) v["surface_times"].push_back(s.first);
  return v;
}

}  // namespace

bool isPressureProbe(const std::string& n) { return probeName(n, 'P'); }
bool isHeightProbe(const std::string& n) { return probeName(n, 'H'); }

std::string timeKey(double t) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", t);
  return b;
}

MpsRunSpec parseMpsSpec(const std::string& arg) {
  auto pos = arg.rfind(':');
  if (pos != std::string::npos && pos > 0 && arg.find('/', pos) == std::string::npos)
    return {arg.substr(0, pos), arg.substr(pos + 1)};
  return {arg, ""};
}

Comparison::Comparison(CompareOptions opt) : opt_(std::move(opt)) {}

void Comparison::load() {
  std::set<std::string> labels;
  for (const auto& spec : opt_.mps) {
    if (!fs::is_directory(spec.dir)) throw InputError(spec.dir, "MPS run directory not found");
    MpsRun r;
    r.dir = spec.dir;
    r.info = readRunInfo(spec.dir / "run.json");
    r.probes = readProbesCsv(spec.dir / "probes.csv");
    if (fs::is_regular_file(spec.dir / "particles.pvd"))
      r.frames = readPvd(spec.dir / "particles.pvd");
    else
      r.missing.push_back("particles.pvd");
    r.label = spec.label;
    if (r.label.empty()) r.label = r.info.scene_name;
    if (r.label.empty()) r.label = fs::absolute(spec.dir).lexically_normal().filename().string();
    if (r.label.empty()) r.label = "run";
    std::string base = r.label;
    for (int k = 2; labels.count(r.label); ++k) r.label = base + "-" + std::to_string(k);
    labels.insert(r.label);
    runs_.push_back(std::move(r));
  }
  if (opt_.vof) vof_ = readVofCase(*opt_.vof);
  for (const auto& spec : opt_.more_vof) {
    std::string label =
        spec.label.empty() ? "VOF-" + fs::absolute(spec.dir).lexically_normal().filename().string() : spec.label;
    std::string base = label;
    for (int k = 2; vof_more_.count(label) || label == "VOF"; ++k) label = base + "-" + std::to_string(k);
    vof_more_.emplace(label, readVofCase(spec.dir));
  }
  if (opt_.exp) {
    if (fs::is_regular_file(*opt_.exp)) {
      exp_ = readExperiment(*opt_.exp);
      exp_sha256_ = sha256File(*opt_.exp);
      if (exp_sha256_ != kExperimentSha256)
        spdlog::warn(
            "experiment file {}: sha256 {} differs from the SPHERIC Test 2 series this tool was validated "
            "with ({}); it is compared all the same",
            opt_.exp->string(), exp_sha256_, kExperimentSha256);
    } else {
      spdlog::warn("experiment file {} not found: comparing against VOF only", opt_.exp->string());
    }
  }
}

const json& Comparison::compute() {
  const auto& mp = opt_.params;
  json m;
  m["tool"] = "overmps-compare";
  if (!opt_.provenance.is_null()) m["provenance"] = opt_.provenance;
  m["params"] = {{"clock_dt", mp.clock_dt},
                 {"onset_level", mp.onset_level},
                 {"window_before", mp.window_before},
                 {"window_after", mp.window_after},
                 {"arrival_rise", mp.arrival_rise},
                 {"box_width", mp.box_width},
                 {"impulse_window", mp.impulse_window},
                 {"depth_cell", opt_.depth_cell},
                 {"surface_times", opt_.surface_times}};
  json in;
  if (!opt_.exp)
    in["experiment"] = {{"available", false}, {"note", "--exp not given and OVERMPS_EXP_DATA not set"}};
  else if (!exp_)
    in["experiment"] = {{"available", false}, {"file", opt_.exp->string()}, {"note", "file not found"}};
  else
    in["experiment"] = {{"available", true},
                        {"file", opt_.exp->string()},
                        {"sha256", exp_sha256_},
                        {"expected_sha256", kExperimentSha256},
                        {"sha256_matches", exp_sha256_ == kExperimentSha256},
                        {"note", "columns labelled H1 and H3 swapped on reading (true H1 at x=0.496)"}};
  in["experiment"]["source"] = kExperimentSource;
  if (!opt_.vof)
    in["vof"] = {{"available", false}, {"note", "--vof not given"}};
  else
    in["vof"] = {{"available", true}, {"dir", vof_->dir.string()}, {"missing", vof_->missing}};
  for (const auto& [label, c] : vof_more_) in["vof_runs"][label] = {{"dir", c.dir.string()}, {"missing", c.missing}};
  in["runs"] = json::array();
  for (const auto& r : runs_)
    in["runs"].push_back({{"label", r.label}, {"dir", r.dir.string()}, {"missing", r.missing}});
  m["inputs"] = in;

  const std::map<std::string, TimeSeries>* exp = exp_ ? &*exp_ : nullptr;
  const std::map<std::string, TimeSeries>* vofp = nullptr;
  std::map<std::string, TimeSeries> vof_sig;
  if (vof_) {
    vof_sig = vof_->pressure;
    for (const auto& [k, v] : vof_->height) vof_sig[k] = v;
    vofp = &vof_sig;
  }
  if (exp) {
    json e = json::object();
    for (const auto& [name, s] : *exp) e[name] = isPressureProbe(name) ? pressureJson(s, mp) : heightJson(s, mp);
    m["experiment"] = e;
  }
  if (vof_) m["vof"] = vofJson(*vof_, exp, mp);
  // Further VOF cases (other cell sizes): against the experiment, in the run-time table.
  for (const auto& [label, c] : vof_more_) m["vof_runs"][label] = vofJson(c, exp, mp);
  m["runs"] = json::object();
  for (auto& r : runs_) {
    json j = probeBlock(r.probes, exp, vofp, mp);
    const auto& raw = r.info.raw;
    j["dir"] = r.dir.string();
    j["status"] = r.info.status;
    j["end_time"] = optNum(r.info.end_time);
    j["steps"] = r.info.steps ? json(*r.info.steps) : json(nullptr);
    j["wall_time_s"] = optNum(r.info.wall_time_s);
    j["spacing"] = optNum(r.info.spacing);
    j["overlap_spacing"] = optNum(r.info.overlap_spacing);
    j["particles"] = raw.contains("particles") ? raw["particles"] : json(nullptr);
    j["ppe_iterations"] = raw.contains("ppe_iterations") ? raw["ppe_iterations"] : json(nullptr);
    j["fluid_volume"] = raw.contains("fluid_volume") ? volumeJson(raw["fluid_volume"]) : json(nullptr);
    j["provenance"] = raw.contains("provenance") ? raw["provenance"] : json(nullptr);
    json surf = json::object();
    surfaceMetrics(r, surf);
    j["surface"] = surf;
    m["runs"][r.label] = j;
  }
  metrics_ = std::move(m);
  return metrics_;
}

ParticleFrame Comparison::readRunFrame(const MpsRun& run, const PvdEntry& frame) const {
  // A run that wrote fluid only (scene output.vtk_types) may have left out the type array.
  const json& types = run.info.raw.contains("scene")
                          ? run.info.raw["scene"].value("output", json::object()).value("vtk_types", json())
                          : json();
  return readVtu(frame.file, types == json::array({"fluid"}));
}

json Comparison::referenceGap(const MpsRun& run, const ParticleFrame& f, const Box& region, const MpsRun& owner,
                              double t) {
  // The reference: the first run without a region whose spacing is the region's fine spacing.
  const auto fine = owner.info.overlap_spacing;
  if (!fine) return nullptr;
  const MpsRun* ref = nullptr;
  for (const auto& o : runs_)
    if (!ref && !o.info.overlap_region && o.info.spacing && std::abs(*o.info.spacing - *fine) < 1e-9 * *fine) ref = &o;
  if (!ref || ref == &run) return nullptr;
  json j;
  j["reference"] = ref->label;
  if (ref->frames.empty()) {
    j["note"] = "the reference run has no particles.pvd";
    return j;
  }
  const auto& rf = nearestFrame(ref->frames, t);
  j["reference_frame_time"] = rf.time;
  auto& cached = ref_frames_[rf.file.string()];
  if (!cached) cached = std::make_shared<ParticleFrame>(readRunFrame(*ref, rf));
  // This run's side: its fine level where it has one, else all its fluid.
  const bool fine_here = &owner == &run && std::any_of(f.level.begin(), f.level.end(), [](int l) { return l == 1; });
  ParticleSurfaceInput a, b;
  a.spacing = fine_here ? *fine : run.info.spacing.value_or(*fine);
  b.spacing = *fine;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.type[i] != 0 || (fine_here && f.level[i] != 1)) continue;
    a.fluid.push_back(f.position[i]);
    if (f.free_surface[i] == 1) a.free_surface.push_back(f.position[i]);
  }
  for (std::size_t i = 0; i < cached->size(); ++i) {
    if (cached->type[i] != 0) continue;
    b.fluid.push_back(cached->position[i]);
    if (cached->free_surface[i] == 1) b.free_surface.push_back(cached->position[i]);
  }
  // Counted inside the region less four fine spacings (two kernel radii, deeper than the
  // band) on each face that is not a tank wall: there the fine water is cut, not free.
  Box keep = region;
  const auto tank = tankOf(owner.info);
  const double m = 4 * *fine;
  for (int ax = 0; ax < 3; ++ax) {
    if (!tank || region.min[ax] > tank->min[ax] + 1e-9) keep.min[ax] += m;
    if (!tank || region.max[ax] < tank->max[ax] - 1e-9) keep.max[ax] -= m;
  }
  j["counted_in"] = {{"min", keep.min}, {"max", keep.max}};
  j["spacing"] = a.spacing;
  j["reference_spacing"] = b.spacing;
  if (keep.min[0] >= keep.max[0] || keep.min[1] >= keep.max[1] || keep.min[2] >= keep.max[2]) {
    j["note"] = "the region is too small to count in";
    return j;
  }
  const SurfaceGap g = surfaceGap(a, b, keep, Solids{tank, owner.info.obstacles});
  j["run_to_reference"] = distJson(g.a_to_b);
  j["reference_to_run"] = distJson(g.b_to_a);
  j["both"] = distJson(g.both);
  return j;
}

void Comparison::surfaceMetrics(MpsRun& run, json& out) {
  for (double t : opt_.surface_times) {
    json j;
    j["requested_time"] = t;
    if (run.frames.empty()) {
      j["note"] = "no particles.pvd";
      out[timeKey(t)] = j;
      continue;
    }
    const auto& fr = nearestFrame(run.frames, t);
    j["frame_time"] = fr.time;
    j["frame_file"] = fs::relative(fr.file, run.dir).string();
    ParticleFrame f = readRunFrame(run, fr);
    const Box* own = run.info.overlap_region ? &*run.info.overlap_region : nullptr;
    // A run without a region (a uniform run beside an overlapping one) is read over the first
    // other run's region too, so that the two can be compared on the same part of the surface.
    const Box* ov = own;
    const MpsRun* owner = own ? &run : nullptr;
    std::string region_of;
    for (const auto& o : runs_)
      if (!ov && o.info.overlap_region) ov = &*o.info.overlap_region, region_of = o.label, owner = &o;
    auto mask = compositeFluidMask(f, own);
    std::size_t nfs = 0;
    for (std::size_t i = 0; i < f.size(); ++i) nfs += mask[i] && f.free_surface[i] == 1;
    j["free_surface_particles"] = nfs;
    if (ov) {
      json g = referenceGap(run, f, *ov, *owner, t);
      if (!g.is_null()) j["vs_reference"] = g;
    }

    const std::pair<double, fs::path>* vs = vof_ ? nearestSurface(*vof_, t) : nullptr;
    if (!vs) {
      j["note"] = vof_ ? "no VOF isosurface" : "no VOF case";
      out[timeKey(t)] = j;
      continue;
    }
    j["vof_time"] = vs->first;
    j["vof_file"] = vs->second.string();
    auto& c = surf_cache_[vs->second.string()];
    if (!c.pd) {
      c.pd = readSurface(vs->second);
      c.dist = std::make_shared<SurfaceDistance>(c.pd);
    }
    std::vector<double> whole, inside;
    bool any_fine = std::any_of(f.level.begin(), f.level.end(), [](int l) { return l == 1; });
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (f.type[i] != 0 || f.free_surface[i] != 1) continue;
      bool in_ov = ov && ov->contains(f.position[i]);
      if (mask[i]) whole.push_back(c.dist->distance(f.position[i]));
      if (in_ov && (!any_fine || f.level[i] == 1))
        inside.push_back(mask[i] ? whole.back() : c.dist->distance(f.position[i]));
    }
    j["whole"] = distJson(distanceStats(whole));
    if (ov) j["overlap"] = distJson(distanceStats(inside));
    if (!region_of.empty()) j["overlap_region_of"] = region_of;

    // depth maps
    DepthGrid g = gridFor(run.info, opt_.depth_cell);
    if (!run.info.spacing) {
      j["depth"] = {{"note", "scene.resolution.spacing missing in run.json"}};
    } else {
      std::vector<Vec3> pos;
      std::vector<double> spc;
      double sc = *run.info.spacing, sf = run.info.overlap_spacing.value_or(sc);
      for (std::size_t i = 0; i < f.size(); ++i)
        if (mask[i]) {
          pos.push_back(f.position[i]);
          spc.push_back(f.level[i] == 1 ? sf : sc);
        }
      DepthSet d{
          timeKey(t), run.label, depthFromParticles(g, pos, spc), depthFromSurface(g, c.pd, run.info.obstacles), {}};
      d.diff = difference(d.mps, d.vof);
      auto ds = diffStats(d.diff);
      j["depth"] = {{"cell", g.cell},    {"mean_abs_diff", ds.mean_abs}, {"max_abs_diff", ds.max_abs},
                    {"cells", ds.cells}, {"mps_volume", volume(d.mps)},  {"vof_volume", volume(d.vof)}};
      depth_.push_back(std::move(d));
    }
    out[timeKey(t)] = j;
  }
}

void Comparison::plot() {
  GnuplotPlotter gp(opt_.out / "plots");
  auto collect = [&](const std::string& name) {
    std::vector<std::pair<std::string, const TimeSeries*>> s;
    if (exp_ && exp_->count(name)) s.emplace_back("experiment", &exp_->at(name));
    if (vof_) {
      auto& src = isPressureProbe(name) ? vof_->pressure : vof_->height;
      if (src.count(name)) s.emplace_back("VOF", &src.at(name));
    }
    for (const auto& r : runs_)
      if (r.probes.count(name)) s.emplace_back(r.label, &r.probes.at(name));
    return s;
  };
  std::set<std::string> names;
  for (const auto& r : runs_)
    for (const auto& [n, s] : r.probes) names.insert(n);
  if (vof_) {
    for (const auto& [n, s] : vof_->pressure) names.insert(n);
    for (const auto& [n, s] : vof_->height) names.insert(n);
  }
  if (exp_)
    for (const auto& [n, s] : *exp_) names.insert(n);
  double tmax = 0;
  for (const auto& r : runs_)
    for (const auto& [n, s] : r.probes)
      if (!s.empty()) tmax = std::max(tmax, s.tEnd());
  if (tmax <= 0 && vof_)
    for (const auto& [n, s] : vof_->pressure)
      if (!s.empty()) tmax = std::max(tmax, s.tEnd());
  if (tmax <= 0) tmax = 8;
  for (const std::string name : {"P1", "H2"}) {
    auto s = collect(name);
    bool p = name[0] == 'P';
    plots_.push_back({p ? "pressure" : "height", name + " time history",
                      "plots/" + gp.timeHistory(name, name + (p ? " pressure" : " water height"),
                                                p ? "p [Pa]" : "h [m]", s, std::make_pair(0.0, tmax))});
    if (p)
      plots_.push_back({"pressure", "P1 impact (0.3-0.7 s)",
                        "plots/" + gp.timeHistory("P1_impact", "P1 impact", "p [Pa]", s, std::make_pair(0.3, 0.7))});
  }
  for (const auto& n : names) {
    if (n == "P1" || n == "H2" || (!isPressureProbe(n) && !isHeightProbe(n))) continue;
    bool p = isPressureProbe(n);
    plots_.push_back({p ? "pressure" : "height", n + " time history",
                      "plots/" + gp.timeHistory(n, n + (p ? " pressure" : " water height"), p ? "p [Pa]" : "h [m]",
                                                collect(n), std::make_pair(0.0, tmax))});
  }
  for (const auto& d : depth_) {
    std::string base = "depth_" + GnuplotPlotter::safe(d.label) + "_t" + d.key;
    plots_.push_back(
        {"depth", d.label + " depth t=" + d.key,
         "plots/" + gp.depthMap(base + "_mps", d.label + ": MPS depth h(x,y), t = " + d.key + " s", d.mps, false)});
    plots_.push_back({"depth", "VOF depth t=" + d.key,
                      "plots/" + gp.depthMap(base + "_vof", "VOF depth h(x,y), t = " + d.key + " s", d.vof, false)});
    plots_.push_back({"depth", d.label + " - VOF t=" + d.key,
                      "plots/" + gp.depthMap(base + "_diff", d.label + " - VOF depth difference, t = " + d.key + " s",
                                             d.diff, true)});
  }
  auto pts = [&](const char* probe, const char* metric) {
    std::vector<GnuplotPlotter::Point> v;
    auto add = [&](const std::string& label, const json& src) {
      if (!src.contains("wall_time_s") || !src["wall_time_s"].is_number()) return;
      if (!src.contains(probe) || !src[probe].contains("vs_exp")) return;
      const auto& e = src[probe]["vs_exp"][metric];
      if (e.is_number()) v.push_back({label, src["wall_time_s"].get<double>(), e.get<double>()});
    };
    if (metrics_.contains("vof")) add("VOF", metrics_["vof"]);
    if (metrics_.contains("vof_runs"))
      for (auto it = metrics_["vof_runs"].begin(); it != metrics_["vof_runs"].end(); ++it) add(it.key(), it.value());
    for (auto it = metrics_["runs"].begin(); it != metrics_["runs"].end(); ++it) add(it.key(), it.value());
    return v;
  };
  plots_.push_back({"runtime", "run time vs P1 peak error",
                    "plots/" + gp.scatter("runtime_P1", "wall time vs P1 peak error (vs experiment)", "wall time [s]",
                                          "|peak - peak_exp| / peak_exp", pts("P1", "peak_rel_error"), true)});
  plots_.push_back({"runtime", "run time vs H2 NMAE",
                    "plots/" + gp.scatter("runtime_H2", "wall time vs H2 NMAE (vs experiment)", "wall time [s]",
                                          "H2 NMAE", pts("H2", "nmae"), true)});
  if (!gp.render())
    for (const auto& e : gp.errors()) spdlog::warn("{}", e);
  metrics_["plot_errors"] = gp.errors();
}

}  // namespace overmps::compare
