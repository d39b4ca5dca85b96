#include "vof_case_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

#include "foam_table_reader.hpp"
#include "input_error.hpp"
#include "text_table.hpp"

namespace overmps::compare {

namespace fs = std::filesystem;

TimeSeries heightFromAlphaProbes(const FoamTable& t, const fs::path& file) {
  TimeSeries h;
  auto loc = probeLocations(t);
  std::size_t n = t.rows.empty() ? loc.size() : t.rows.front().size() - 1;
  if (n < 2) return h;
  double dz;
  if (loc.size() == n) {
    dz = (loc.back()[2] - loc.front()[2]) / static_cast<double>(n - 1);
  } else {
    throw InputError(file,
                     "probe coordinates (# Probe N (x y z)) missing or not matching the "
                     "number of columns; cannot derive dz");
  }
  dz = std::abs(dz);
  for (const auto& r : t.rows) {
    double s = 0;
    for (std::size_t i = 1; i < r.size(); ++i) s += r[i];
    h.push(r[0], s * dz);
  }
  normalise(h);
  return h;
}

void readInterfoamLog(const fs::path& file, VofCase& c) {
  std::regex exec(R"(ExecutionTime\s*=\s*([0-9.eE+-]+)\s*s\s+ClockTime\s*=\s*([0-9.eE+-]+)\s*s)");
  std::regex time(R"(^Time\s*=\s*([0-9.eE+-]+)\s*$)");
  for (const auto& l : readLines(file)) {
    std::smatch m;
    std::string s = trim(l);
    if (std::regex_search(s, m, exec)) {
      c.execution_time_s = std::atof(m[1].str().c_str());
      c.wall_time_s = std::atof(m[2].str().c_str());
    } else if (std::regex_match(s, m, time)) {
      c.end_time = std::atof(m[1].str().c_str());
    }
  }
}

std::vector<fs::path> readSolverInfo(const fs::path& dir, VofCase& c) {
  // One file per start time (a restart adds one); a later one overrides the times it covers.
  std::vector<std::pair<double, long>> rows;  // time, p_rgh iterations
  std::vector<fs::path> used;
  for (const auto& [t0, d] : timeDirectories(dir)) {
    const fs::path f = d / "solverInfo.dat";
    if (!fs::is_regular_file(f)) continue;
    used.push_back(f);
    while (!rows.empty() && rows.back().first >= t0) rows.pop_back();
    long col = -1, ln = 0;
    for (const auto& line : readLines(f)) {
      ++ln;
      const auto w = splitWs(trim(line));
      if (w.empty()) continue;
      if (w[0] == "#") {  // "# Time  p_rgh_solver  p_rgh_initial  p_rgh_final  p_rgh_iters ..."
        for (std::size_t k = 1; k < w.size(); ++k)
          if (w[k] == "p_rgh_iters") col = long(k) - 1;
        continue;
      }
      if (w[0][0] == '#') continue;
      if (col < 0) throw InputError(f, "no p_rgh_iters column in the header", ln);
      if (long(w.size()) <= col) throw InputError(f, "a row without its p_rgh_iters column", ln);
      rows.emplace_back(parseNumber(w[0], f, ln), long(parseNumber(w[col], f, ln)));
    }
  }
  if (rows.empty()) return used;
  long sum = 0, max = 0;
  for (const auto& r : rows) sum += r.second, max = std::max(max, r.second);
  c.steps = long(rows.size());
  c.end_time = rows.back().first;
  c.p_rgh_iterations_mean = double(sum) / double(rows.size());
  c.p_rgh_iterations_max = max;
  return used;
}

std::optional<long> readMeshCells(const fs::path& owner) {
  std::ifstream in(owner, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  std::smatch m;
  if (std::regex_search(head, m, std::regex(R"(note\s+"[^"]*nCells:\s*([0-9]+))"))) return std::stol(m[1].str());
  return std::nullopt;
}

VofCase readVofCase(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, "VOF case directory not found");
  VofCase c;
  c.dir = dir;
  fs::path pp = dir / "postProcessing";

  auto p = readMergedFoamTable(pp / "probes", "p", &c.files_read);
  if (p.rows.empty()) {
    c.missing.push_back("postProcessing/probes/<t0>/p");
  } else {
    std::size_t n = p.rows.front().size() - 1;
    for (std::size_t k = 0; k < n; ++k) {
      TimeSeries s;
      for (const auto& r : p.rows) s.push(r[0], r[k + 1]);
      normalise(s);
      c.pressure["P" + std::to_string(k + 1)] = std::move(s);
    }
  }

  for (int k = 1; k <= 4; ++k) {
    std::string name = "height" + std::string("H") + std::to_string(k);
    std::vector<fs::path> used;
    auto t = readMergedFoamTable(pp / name, "alpha.water", &used);
    if (t.rows.empty()) {
      c.missing.push_back("postProcessing/" + name + "/<t0>/alpha.water");
      continue;
    }
    c.files_read.insert(c.files_read.end(), used.begin(), used.end());
    c.height["H" + std::to_string(k)] = heightFromAlphaProbes(t, used.front());
  }

  for (const auto& [t, d] : timeDirectories(pp / "freeSurface")) {
    for (const auto& e : fs::directory_iterator(d)) {
      auto ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".vtk" || ext == ".vtp")) {
        c.surfaces.emplace_back(t, e.path());
        break;
      }
    }
  }
  if (c.surfaces.empty()) c.missing.push_back("postProcessing/freeSurface/<time>/*.vtk");

  auto wv = readMergedFoamTable(pp / "waterVolume", "volFieldValue.dat", &c.files_read);
  if (wv.rows.empty() || wv.rows.front().size() < 2) {
    c.missing.push_back("postProcessing/waterVolume/<t0>/volFieldValue.dat");
  } else {
    TimeSeries s;
    for (const auto& r : wv.rows) s.push(r[0], r[1]);
    normalise(s);
    c.water_volume = std::move(s);
  }

  auto info = readSolverInfo(pp / "solverInfo", c);
  if (info.empty()) c.missing.push_back("postProcessing/solverInfo/<t0>/solverInfo.dat");
  c.files_read.insert(c.files_read.end(), info.begin(), info.end());
  c.cells = readMeshCells(dir / "constant/polyMesh/owner");
  if (!c.cells) c.missing.push_back("constant/polyMesh/owner: the nCells note");

  if (fs::is_regular_file(dir / "log.interFoam")) {
    const auto end_time = c.end_time;
    readInterfoamLog(dir / "log.interFoam", c);
    if (end_time) c.end_time = end_time;  // solverInfo's, not the log's
    c.files_read.push_back(dir / "log.interFoam");
    if (!c.wall_time_s) c.missing.push_back("log.interFoam: ExecutionTime/ClockTime line");
  } else {
    c.missing.push_back("log.interFoam");
  }
  return c;
}

const std::pair<double, fs::path>* nearestSurface(const VofCase& c, double time) {
  const std::pair<double, fs::path>* best = nullptr;
  for (const auto& s : c.surfaces)
    if (!best || std::abs(s.first - time) < std::abs(best->first - time)) best = &s;
  return best;
}

}  // namespace overmps::compare
