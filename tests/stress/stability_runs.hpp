// Helpers of the stability suite: run the overmps binary on a scene, read what it wrote, and
// check the contract of a run under stress (it completes bounded, or stops with exit 3 and a
// "diverged" status, never with garbage in probes.csv).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/support.hpp"

namespace stress {

namespace fs = std::filesystem;
using Columns = std::map<std::string, std::vector<double>>;

inline const std::string kBin = OVERMPS_BIN;
inline const std::string kCases = OVERMPS_CASES;
inline const std::string kScenes = STRESS_SCENES;

/// What a run left behind.
struct Run {
  int rc = -1;
  fs::path dir;
  nlohmann::json info;  // run.json (null when missing)
  Columns probes;       // probes.csv by column name
  std::size_t ragged = 0, unparsable = 0;
  std::string log;
};

/// `overmps run SCENE --out <tmp>/NAME --threads 1 ARGS` (one thread: ctest -j2 runs two of
/// these side by side on the CI's two cores).
inline Run runScene(const std::string& name, const std::string& scene, const std::string& args) {
  Run r;
  r.dir = support::scratchDir("stress", name);
  const fs::path log = r.dir.string() + ".log";
  r.rc = support::runCommand(kBin + " run " + scene + " --out " + r.dir.string() + " --threads 1 " + args, log);
  r.log = support::slurp(log);
  r.info = support::readJson(r.dir / "run.json");
  auto csv = support::readProbesCsv(r.dir / "probes.csv");
  r.probes = std::move(csv.columns);
  r.ragged = csv.ragged;
  r.unparsable = csv.unparsable;
  return r;
}

/// Standard deviation of a column over the rows with time in [t0, t1].
inline double stddev(const Run& r, const std::string& col, double t0, double t1) {
  const auto& t = r.probes.at("time");
  const auto& v = r.probes.at(col);
  double s = 0, s2 = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) s += v[k], s2 += v[k] * v[k], ++n;
  return n > 1 ? std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1))) : NAN;
}

/// Mean of a column over the rows with time in [t0, t1].
inline double mean(const Run& r, const std::string& col, double t0, double t1) {
  const auto& t = r.probes.at("time");
  const auto& v = r.probes.at(col);
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 && t[k] <= t1) s += v[k], ++n;
  return n ? s / n : NAN;
}

/// Largest |value - ref| of a column.
inline double maxDeviation(const Run& r, const std::string& col, double ref) {
  double m = 0;
  for (double v : r.probes.at(col)) m = std::max(m, std::abs(v - ref));
  return m;
}

/// Largest value of a column.
inline double maxOf(const Run& r, const std::string& col) {
  double m = -INFINITY;
  for (double v : r.probes.at(col)) m = std::max(m, v);
  return m;
}

/// Physically possible ranges of the probes, beyond which a value is garbage.
struct Sane {
  double max_pressure;  // Pa, |p| at any pressure probe
  double max_height;    // m, a height gauge (0 <= h <= this)
};

/// The contract of every run under stress: it exits 0 ("ok", at the end time) or 3 ("diverged",
/// with a reason, before it); probes.csv is whole (no ragged or unparsable row), every value
/// finite and in its sane range, the time strictly increasing up to run.json's end_time; no
/// fluid particle is lost without being counted.
inline void expectCleanRun(const Run& r, double end_time, const Sane& sane) {
  ASSERT_TRUE(r.rc == 0 || r.rc == 3) << "exit " << r.rc << ":\n" << r.log;
  ASSERT_FALSE(r.info.is_null()) << "no run.json";
  if (r.rc == 0) {
    EXPECT_EQ(r.info["status"], "ok");
    EXPECT_NEAR(r.info["end_time"].get<double>(), end_time, 1e-9);
  } else {
    EXPECT_EQ(r.info["status"], "diverged");
    ASSERT_TRUE(r.info.contains("diverged")) << "no reason given";
    EXPECT_LT(r.info["end_time"].get<double>(), end_time);
  }
  EXPECT_EQ(r.ragged, 0u);
  EXPECT_EQ(r.unparsable, 0u);
  ASSERT_TRUE(r.probes.count("time"));
  const auto& t = r.probes.at("time");
  ASSERT_GE(t.size(), 2u);
  for (std::size_t k = 1; k < t.size(); ++k) ASSERT_GT(t[k], t[k - 1]) << "row " << k;
  EXPECT_NEAR(t.back(), r.info["end_time"].get<double>(), 1e-6);
  for (const auto& [name, v] : r.probes) {
    if (name == "time") continue;
    const bool pressure = r.info["scene"]["probes"]["pressure"].contains(name);
    for (std::size_t k = 0; k < v.size(); ++k) {
      ASSERT_TRUE(std::isfinite(v[k])) << name << " at t = " << t[k];
      if (pressure)
        ASSERT_LE(std::abs(v[k]), sane.max_pressure) << name << " at t = " << t[k];
      else
        ASSERT_TRUE(v[k] >= 0 && v[k] <= sane.max_height) << name << " = " << v[k] << " at t = " << t[k];
    }
  }
  // Every fluid particle accounted for: the coarse level lost only those counted as gone over
  // the rim or through a wall, and no more through walls than numerics.max_lost_fraction
  // unless the run stopped for it.
  const auto& lost = r.info["lost"];
  const long through = lost["through_walls"].get<long>(), initial = lost["fluid"]["initial"].get<long>();
  EXPECT_EQ(lost["fluid"]["final"].get<long>() + lost["over_rim"].get<long>() + through, initial);
  const double allowed = r.info["scene"]["numerics"]["max_lost_fraction"].get<double>() * double(initial);
  EXPECT_LE(double(through), allowed);
  if (through > 0) {
    EXPECT_TRUE(lost.contains("first_through_wall"));
  }
}

}  // namespace stress
