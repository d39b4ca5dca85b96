#include "report_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace overmps::compare {

using nlohmann::json;

namespace {

const json& get(const json& j, std::initializer_list<const char*> path) {
  static const json null = nullptr;
  const json* c = &j;
  for (const char* k : path) {
    if (!c->is_object() || !c->contains(k)) return null;
    c = &(*c)[k];
  }
  return *c;
}

std::string f(const json& v, const char* fmt = "%.4g", double scale = 1.0) {
  if (!v.is_number()) return "–";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v.get<double>() * scale);
  return b;
}
std::string pct(const json& v) { return v.is_number() ? f(v, "%.1f %%", 100.0) : "–"; }

struct Source {
  std::string label;
  const json* j;
};

std::vector<Source> sources(const json& m, bool with_exp) {
  std::vector<Source> s;
  if (with_exp && m.contains("experiment")) s.push_back({"experiment", &m["experiment"]});
  if (m.contains("vof")) s.push_back({"VOF", &m["vof"]});
  if (m.contains("vof_runs"))
    for (auto it = m["vof_runs"].begin(); it != m["vof_runs"].end(); ++it) s.push_back({it.key(), &it.value()});
  if (m.contains("runs"))
    for (auto it = m["runs"].begin(); it != m["runs"].end(); ++it) s.push_back({it.key(), &it.value()});
  return s;
}

std::set<std::string> probeNames(const json& m, char c) {
  std::set<std::string> n;
  for (const auto& s : sources(m, true))
    for (auto it = s.j->begin(); it != s.j->end(); ++it)
      if (isPressureProbe(it.key()) && c == 'P')
        n.insert(it.key());
      else if (isHeightProbe(it.key()) && c == 'H')
        n.insert(it.key());
  return n;
}

void pressureTable(std::ostream& o, const json& m, const std::string& p) {
  o << "\n### " << p
    << "\n\n| source | peak [Pa] | 1 ms peak [Pa] | raw / 1 ms | peak time [s] | onset (1 kPa) [s] | "
       "impulse 50 ms [Pa s] | 1 ms peak err vs exp | impulse / exp | peak-time err vs exp [s] | "
       "window RMS vs exp | peak err vs VOF | peak-time err vs VOF [s] | window RMS vs VOF |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : sources(m, true)) {
    const json& x = get(*s.j, {p.c_str()});
    if (x.is_null()) continue;
    o << "| " << s.label << " | " << f(x["peak"], "%.0f") << " | " << f(get(x, {"peak_box"}), "%.0f") << " | "
      << f(get(x, {"raw_over_box"}), "%.2f") << " | " << f(x["peak_time"], "%.4f") << " | "
      << f(get(x, {"onset_time"}), "%.4f") << " | " << f(get(x, {"impulse"}), "%.0f") << " | "
      << pct(get(x, {"vs_exp", "peak_box_rel_error"})) << " | " << f(get(x, {"vs_exp", "impulse_ratio"}), "%.2f")
      << " | " << f(get(x, {"vs_exp", "peak_time_error"}), "%+.4f") << " | "
      << pct(get(x, {"vs_exp", "window_rms_error"})) << " | " << pct(get(x, {"vs_vof", "peak_rel_error"})) << " | "
      << f(get(x, {"vs_vof", "peak_time_error"}), "%+.4f") << " | " << pct(get(x, {"vs_vof", "window_rms_error"}))
      << " |\n";
  }
}

void heightTable(std::ostream& o, const json& m, const std::string& h) {
  o << "\n### " << h
    << "\n\n| source | arrival [s] | max [m] | max time [s] | NMAE vs exp | arrival err vs exp [s] | "
       "NMAE vs VOF | arrival err vs VOF [s] |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : sources(m, true)) {
    const json& x = get(*s.j, {h.c_str()});
    if (x.is_null()) continue;
    o << "| " << s.label << " | " << f(get(x, {"arrival_time"}), "%.4f") << " | " << f(x["max"], "%.4f") << " | "
      << f(x["max_time"], "%.3f") << " | " << pct(get(x, {"vs_exp", "nmae"})) << " | "
      << f(get(x, {"vs_exp", "arrival_time_error"}), "%+.4f") << " | " << pct(get(x, {"vs_vof", "nmae"})) << " | "
      << f(get(x, {"vs_vof", "arrival_time_error"}), "%+.4f") << " |\n";
  }
}

void images(std::ostream& o, const std::vector<PlotRef>& plots, const std::string& section,
            const std::string& prefix = "") {
  for (const auto& p : plots)
    if (p.section == section && p.title.rfind(prefix, 0) == 0) o << "\n![" << p.title << "](" << p.file << ")\n";
}

/// The free surface against the uniform fine run, inside the region (metrics `vs_reference`).
void referenceGapTable(std::ostream& o, const json& m) {
  std::ostringstream rows;
  if (m.contains("runs"))
    for (auto it = m["runs"].begin(); it != m["runs"].end(); ++it)
      for (auto st = it.value()["surface"].begin(); st != it.value()["surface"].end(); ++st) {
        if (!st.value().contains("vs_reference")) continue;
        const json& g = st.value()["vs_reference"];
        rows << "| " << it.key() << " | " << st.key() << " | " << g.value("reference", "") << " | "
             << f(get(g, {"both", "count"}), "%.0f") << " | " << f(get(g, {"both", "mean"})) << " | "
             << f(get(g, {"both", "p95"})) << " | " << f(get(g, {"both", "max"})) << " | "
             << f(get(g, {"run_to_reference", "mean"})) << " | " << f(get(g, {"reference_to_run", "mean"})) << " |";
        if (g.contains("note")) rows << " " << g["note"].get<std::string>();
        rows << "\n";
      }
  if (rows.str().empty()) return;
  o << "\nAgainst the uniform run at the region's fine spacing: the distance between the two free surfaces "
       "(each the 1/2 isosurface of its particles' colour function, the fine level's inside the region), "
       "counted inside the region less four fine spacings at each face in the water, both ways.\n\n"
       "| run | time [s] | reference | points | mean [m] | p95 [m] | max [m] | run to reference, mean [m] | "
       "reference to run, mean [m] |\n|---|---|---|---|---|---|---|---|---|\n"
    << rows.str();
}

/// The ParaView pictures of tools/paraview-views: MPS fluid by pressure and the VOF alpha = 0.5
/// surface, same camera, at each time.
void viewsSection(std::ostream& o, const json& m) {
  if (!m.contains("views")) return;
  const std::string dir = m["views"].value("dir", "views");
  o << "\n## ParaView views\n\nMPS fluid particles coloured by pressure and the VOF alpha = 0.5 isosurface, from the "
       "same camera (`tools/paraview-views`).\n\n| time [s] | MPS | VOF |\n|---|---|---|\n";
  for (const auto& v : m["views"]["views"]) {
    auto pic = [&](const char* png, const char* at, const char* what) {
      if (!v.contains(png)) return std::string("–");
      return "![" + std::string(what) + " at " + f(v.value(at, json()), "%.3f") + " s](" + dir + "/" +
             v[png].get<std::string>() + ")";
    };
    o << "| " << f(v.value("time", json()), "%g") << " | " << pic("mps_png", "mps_time", "MPS") << " | "
      << pic("vof_png", "vof_time", "VOF") << " |\n";
  }
}

/// What produced each input and this report: version, commit, build, compiler, host, date,
/// command (run.json and metrics.json `provenance`; "–" for a run written before they had it).
void provenanceTable(std::ostream& o, const json& m) {
  o << "\n## Provenance\n\n| what | version | commit | build | compiler | host | date (UTC) | command |\n"
       "|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const std::string& what, const json& p) {
    auto s = [&](const char* k) {
      const json& v = get(p, {k});
      return v.is_string() ? v.get<std::string>() : std::string("–");
    };
    std::string cmd = s("command");
    for (std::size_t at = 0; (at = cmd.find('|', at)) != std::string::npos; at += 2) cmd.replace(at, 1, "\\|");
    o << "| " << what << " | " << s("version") << " | " << s("commit") << " | " << s("build_type") << " | "
      << s("compiler") << " | " << s("host") << " | " << s("date") << " | `" << cmd << "` |\n";
  };
  row("this report (overmps-compare)", get(m, {"provenance"}));
  if (m.contains("runs"))
    for (auto it = m["runs"].begin(); it != m["runs"].end(); ++it)
      row("MPS run `" + it.key() + "`", get(it.value(), {"provenance"}));
}

}  // namespace

void writeReport(const std::filesystem::path& file, const json& m, const std::vector<PlotRef>& plots,
                 const std::vector<CriterionResult>& criteria, bool criteria_given) {
  std::ofstream o(file);
  o << "# overmps-compare report\n\nMARIN 3-D dam break with a box (SPHERIC Test 2, Kleefsman et al. 2005): "
       "MPS runs against the OpenFOAM VOF reference and the measurements. All figures are in `metrics.json`.\n\n";
  o << "## Inputs\n\n";
  const json& in = m["inputs"];
  const json& e = in["experiment"];
  if (e.value("available", false)) {
    o << "- experiment: `" << e.value("file", "") << "` (" << e.value("note", "") << "); ";
    if (e.value("sha256_matches", false))
      o << "sha256 `" << e.value("sha256", "") << "`, the published SPHERIC Test 2 series\n";
    else
      o << "**sha256 `" << e.value("sha256", "") << "` differs from the published SPHERIC Test 2 series** (`"
        << e.value("expected_sha256", "") << "`): the figures below are against another file\n";
  } else {
    o << "- experiment: **not available** (" << e.value("note", "")
      << (e.contains("file") ? ": `" + e["file"].get<std::string>() + "`" : "")
      << "); MPS is compared against VOF only. The measurements are " << e.value("source", "")
      << "; pass the file with `--exp FILE` or set `OVERMPS_EXP_DATA`\n";
  }
  const json& v = in["vof"];
  if (v.value("available", false)) {
    o << "- VOF case: `" << v.value("dir", "") << "`";
    if (!v["missing"].empty()) {
      o << "; missing:";
      for (const auto& x : v["missing"]) o << " `" << x.get<std::string>() << "`";
    }
    o << "\n";
  } else {
    o << "- VOF case: **not available** (" << v.value("note", "") << ")\n";
  }
  for (const auto& r : in["runs"]) {
    o << "- MPS run `" << r["label"].get<std::string>() << "`: `" << r["dir"].get<std::string>() << "`";
    const json& rj = get(m, {"runs"})[r["label"].get<std::string>()];
    o << ", status " << (rj.value("status", "").empty() ? "?" : rj.value("status", "")) << ", end time "
      << f(rj["end_time"]) << " s, " << f(rj["steps"], "%.0f") << " steps";
    if (!r["missing"].empty()) {
      o << "; missing:";
      for (const auto& x : r["missing"]) o << " `" << x.get<std::string>() << "`";
    }
    o << "\n";
  }
  o << "\nSignals are resampled to a common 1 kHz clock by linear interpolation; no time shift is applied. "
       "Peak errors are |peak - peak_ref| / peak_ref; window RMS is over [onset_ref - 0.02, onset_ref + 0.1] s, "
       "normalised by the reference peak; NMAE is mean |h - h_ref| / max h_ref over the common time range.\n";

  if (criteria_given) {
    o << "\n## Criteria\n\n| metric | result | detail |\n|---|---|---|\n";
    for (const auto& c : criteria)
      o << "| `" << c.name << "` | " << (c.pass ? "pass" : "**FAIL**") << " | " << c.message << " |\n";
    if (criteria.empty()) o << "| (none) | | |\n";
  }

  // A section per kind of probe: the headline probe first, then the others, each with its plots.
  auto section = [&](const char* title, char kind, const std::string& first, const std::string& what,
                     void (*table)(std::ostream&, const json&, const std::string&)) {
    o << "\n## " << title << "\n";
    const auto names = probeNames(m, kind);
    if (names.count(first)) table(o, m, first);
    images(o, plots, what, first + " ");
    for (const auto& n : names)
      if (n != first) {
        table(o, m, n);
        images(o, plots, what, n + " ");
      }
  };
  section("Pressure", 'P', "P1", "pressure", pressureTable);
  section("Water height", 'H', "H2", "height", heightTable);

  o << "\n## Free surface\n\nDistance from the MPS free-surface particles (fluid, `free_surface == 1`; "
       "fine level inside the overlap region) of the frame nearest each time to the VOF alpha = 0.5 isosurface "
       "(overlap: inside the region; a run without one, inside the first given run's); "
       "depth maps h(x, y) (MPS: particle volume per column / cell area; VOF: wet length of vertical lines "
       "through the isosurface).\n\n"
       "| run | time [s] | MPS frame [s] | VOF surface [s] | points | mean [m] | p95 [m] | max [m] | overlap points | "
       "overlap mean [m] | overlap p95 [m] | overlap max [m] | depth mean abs diff [m] |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  if (m.contains("runs"))
    for (auto it = m["runs"].begin(); it != m["runs"].end(); ++it)
      for (auto st = it.value()["surface"].begin(); st != it.value()["surface"].end(); ++st) {
        const json& s = st.value();
        o << "| " << it.key() << " | " << st.key() << " | " << f(get(s, {"frame_time"}), "%.4f") << " | "
          << f(get(s, {"vof_time"}), "%.4f") << " | " << f(get(s, {"whole", "count"}), "%.0f") << " | "
          << f(get(s, {"whole", "mean"})) << " | " << f(get(s, {"whole", "p95"})) << " | "
          << f(get(s, {"whole", "max"})) << " | " << f(get(s, {"overlap", "count"}), "%.0f") << " | "
          << f(get(s, {"overlap", "mean"})) << " | " << f(get(s, {"overlap", "p95"})) << " | "
          << f(get(s, {"overlap", "max"})) << " | " << f(get(s, {"depth", "mean_abs_diff"})) << " |";
        if (s.contains("note")) o << " " << s["note"].get<std::string>();
        o << "\n";
      }
  referenceGapTable(o, m);
  images(o, plots, "depth");

  o << "\n## Run time against error\n\n| source | wall time [s] | end time [s] | particles | P1 peak err vs exp | "
       "P1 window RMS vs exp | H2 NMAE vs exp |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : sources(m, false)) {
    o << "| " << s.label << " | " << f(get(*s.j, {"wall_time_s"}), "%.1f") << " | "
      << f(get(*s.j, {"end_time"}), "%.3f") << " | " << f(get(*s.j, {"particles", "total"}), "%.0f") << " | "
      << pct(get(*s.j, {"P1", "vs_exp", "peak_rel_error"})) << " | "
      << pct(get(*s.j, {"P1", "vs_exp", "window_rms_error"})) << " | " << pct(get(*s.j, {"H2", "vs_exp", "nmae"}))
      << " |\n";
  }
  images(o, plots, "runtime");
  viewsSection(o, m);
  provenanceTable(o, m);
  if (m.contains("plot_errors") && !m["plot_errors"].empty()) {
    o << "\n## Plot problems\n\n";
    for (const auto& x : m["plot_errors"]) o << "- " << x.get<std::string>() << "\n";
  }
}

}  // namespace overmps::compare
