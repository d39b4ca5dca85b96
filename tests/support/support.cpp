#include "support/support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace support {

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string slurpExisting(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& file, const std::string& text) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

nlohmann::json readJson(const fs::path& file) {
  if (!fs::exists(file)) return nullptr;
  return nlohmann::json::parse(slurp(file));
}

fs::path scratchDir(const std::string& suite, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("overmps_" + suite + "_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

TempDir::TempDir(const std::string& prefix) {
  std::random_device rd;
  dir_ = fs::temp_directory_path() / (prefix + "-" + std::to_string(rd()) + std::to_string(rd()));
  fs::create_directories(dir_);
}

TempDir::~TempDir() {
  std::error_code ec;
  if (!std::getenv("KEEP_TEST_DIRS")) fs::remove_all(dir_, ec);
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int runCommand(const std::string& command, const fs::path& log) {
  const int rc = std::system((command + " >" + shellQuote(log.string()) + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

int runCommand(const std::string& command, std::string& output) {
  TempDir dir("overmps-run");
  const int rc = runCommand(command, dir / "log");
  output = slurp(dir / "log");
  return rc;
}

ProbesCsv readProbesCsv(const fs::path& file) {
  ProbesCsv r;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return r;
  r.found = true;
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) names.push_back(c);
  while (std::getline(in, line)) {
    ++r.rows;
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string c; std::getline(row, c, ','); ++k) {
      if (k >= names.size()) continue;  // a cell past the header's: the row is ragged
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || *end != '\0') ++r.unparsable;
      r.columns[names[k]].push_back(v);
    }
    if (k != names.size()) ++r.ragged;
  }
  return r;
}

const std::vector<std::string>& plainMethodKeys() {
  static const std::vector<std::string> keys{"numerics.free_surface=dirichlet", "numerics.artificial_viscosity=0",
                                             "numerics.wall_distance=0",        "numerics.gradient_density_floor=1",
                                             "numerics.dummies_in_ppe=false",   "numerics.gradient_correction=false",
                                             "numerics.pressure_wave_speed=40", "numerics.space_potential_scale=2"};
  return keys;
}

std::string plainMethodSets() {
  std::string words;
  for (const auto& k : plainMethodKeys()) words += (words.empty() ? "--set " : " --set ") + k;
  return words;
}

}  // namespace support
