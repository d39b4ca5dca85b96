// overmps: the command line. See README.md for the contract (exit codes, outputs).
#include <CLI/CLI.hpp>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "scene/SceneJson.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"

namespace fs = std::filesystem;
using namespace overmps;

namespace {

constexpr int kOk = 0, kBadInput = 2;

/// Refuses a non-empty output directory without --force; checks it can be written.
/// With --force, removes only what an earlier run wrote there. Writes nothing on failure.
void prepareOutput(const fs::path& out, bool force) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out)) throw SceneError("--out", 0, "", out.string() + " exists and is not a directory");
    if (!fs::is_empty(out)) {
      if (!force)
        throw SceneError("--out", 0, "", out.string() + " is not empty (use --force to overwrite the results in it)");
      for (const char* f : {"probes.csv", "run.json", "particles.pvd", "vtk"}) fs::remove_all(out / f, ec);
    }
  }
  // Probe writability without leaving anything behind.
  fs::path probeDir = out;
  while (!probeDir.empty() && !fs::exists(probeDir, ec)) probeDir = probeDir.parent_path();
  if (probeDir.empty()) probeDir = ".";
  if (!fs::is_directory(probeDir, ec))
    throw SceneError("--out", 0, "", "cannot create " + out.string() + ": " + probeDir.string() + " is not a directory");
  if (access(probeDir.c_str(), W_OK | X_OK) != 0)
    throw SceneError("--out", 0, "", "cannot write into " + probeDir.string());
}

std::string eta(double s) {
  char b[32];
  if (!std::isfinite(s) || s < 0) return "?";
  std::snprintf(b, sizeof b, "%d:%02d:%02d", int(s) / 3600, int(s) / 60 % 60, int(s) % 60);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"overmps: 3-D free-surface flow by the (overlapping) MPS method"};
  app.require_subcommand(1);
  std::string scenePath, outDir;
  std::vector<std::string> sets;
  double endTime = -1;
  int threads = 0;
  bool force = false;

  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", scenePath, "scene file (YAML)")->required();
  run->add_option("--out", outDir, "output directory")->required();
  run->add_option("--end-time", endTime, "simulated end time, s (default: the scene's time.end)");
  run->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)");
  run->add_flag("--force", force, "overwrite the results of an earlier run in --out");

  auto* check = app.add_subcommand("check", "validate a scene and print it resolved");
  check->add_option("scene", scenePath, "scene file (YAML)")->required();
  check->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  }

  Scene scene;
  try {
    scene = loadScene(scenePath, sets);
    if (*run) {
      if (app.got_subcommand(run) && run->count("--end-time") && !(endTime > 0))
        throw SceneError("--end-time", 0, "", "must be positive");
      if (run->count("--threads") && threads < 1) throw SceneError("--threads", 0, "", "must be at least 1");
      prepareOutput(outDir, force);
    }
  } catch (const SceneError& e) {
    std::fprintf(stderr, "overmps: error: %s\n", e.what());
    return kBadInput;
  }

  if (*check) {
    std::cout << sceneToJson(scene).dump(2) << "\n";
    return kOk;
  }

  if (threads > 0) omp_set_num_threads(threads);
  const double end = endTime > 0 ? endTime : scene.end_time;
  const bool tty = isatty(fileno(stderr));
  spdlog::set_pattern("[%H:%M:%S] %v");
  spdlog::info("overmps: scene {} ({}), spacing {} m, to t = {} s, {} threads", scene.name, scene.file,
               scene.spacing, end, omp_get_max_threads());
  try {
    Simulation sim(scene);
    const auto& p = sim.coarse().particles();
    spdlog::info("particles: {} fluid, {} wall, {} dummy", p.count(Kind::Fluid), p.count(Kind::Wall),
                 p.count(Kind::Dummy));
    double lastLog = 0;
    auto progress = [&](const Progress& g) {
      const double left = g.time > 0 ? g.wall_s * (g.end_time - g.time) / g.time : NAN;
      if (tty) {
        std::fprintf(stderr, "\rt = %.4f / %.3f s  step %ld  dt %.2e  PPE %d it  %zu particles  ETA %s   ",
                     g.time, g.end_time, g.step, g.dt, g.ppe_iterations, g.particles, eta(left).c_str());
      } else if (g.wall_s - lastLog >= 10.0) {
        lastLog = g.wall_s;
        spdlog::info("t = {:.4f} / {:.3f} s, step {}, dt {:.2e}, PPE {} it, {} particles, ETA {}", g.time,
                     g.end_time, g.step, g.dt, g.ppe_iterations, g.particles, eta(left));
      }
    };
    const int rc = sim.run(outDir, end, progress);
    if (tty) std::fprintf(stderr, "\n");
    if (rc == 3) {
      const std::string& why = sim.divergence();
      const std::string reason =
          why == "nan"     ? std::string("a NaN or infinite speed")
          : why == "speed" ? fmt::format("a speed above numerics.max_speed = {} m/s", scene.numerics.max_speed)
                           : fmt::format("more than numerics.max_lost_fraction = {} of the water through walls",
                                         scene.numerics.max_lost_fraction);
      spdlog::error("the run diverged at t = {:.5f} s ({}); the last good state is in {}", sim.time(), reason, outDir);
    }
    else
      spdlog::info("done: t = {:.4f} s in {} steps; results in {}", sim.time(), sim.stats().steps, outDir);
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\novermps: error: %s\n", e.what());
    return 1;
  }
}
