// overmps: the command line. See README.md for the contract (exit codes, outputs).
#include <omp.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>
#include <sstream>

#include "BuildInfo.hpp"
#include "core/MachineMemory.hpp"
#include "output/AtomicFile.hpp"
#include "output/Checkpoint.hpp"
#include "scene/Footprint.hpp"
#include "scene/SceneDocs.hpp"
#include "scene/SceneJson.hpp"
#include "scene/SceneLoader.hpp"
#include "sim/Simulation.hpp"
#include "sim/StopSignals.hpp"

namespace fs = std::filesystem;
using namespace overmps;

namespace {

// The exit codes (README "The command line"): 0 done, 1 any other error, 2 bad input,
// 3 diverged, 128 + N stopped by signal N (as a shell reports it).
constexpr int kOk = 0, kError = 1, kBadInput = 2, kDiverged = 3;

/// Refuses a non-empty output directory without --force; with --force, removes only what an
/// earlier run wrote there. Creates the directory and writes (and removes) a probe file in it,
/// so that an unwritable --out is bad input and not a failure at the first output; on failure
/// removes what it created, so nothing is left behind.
void prepareOutput(const fs::path& out, bool force) {
  std::error_code ec;
  const std::string o = out.string();
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) throw SceneError("--out", 0, "", o + " exists and is not a directory");
    if (!fs::is_empty(out, ec)) {
      if (!force) throw SceneError("--out", 0, "", o + " is not empty (use --force to overwrite the results in it)");
      for (const char* f : {"probes.csv", "run.json", "particles.pvd", "vtk", "checkpoint.bin", "scene.yaml",
                            "restart.json", ".checkpoint.bin.tmp", ".run.json.tmp", ".particles.pvd.tmp"})
        fs::remove_all(out / f, ec);
    }
  }
  // The topmost directory this call creates, removed again on failure.
  fs::path created, up = out;
  while (!up.empty() && !fs::exists(up, ec)) {
    created = up;
    up = up.parent_path();
  }
  if (!up.empty() && !fs::is_directory(up, ec))
    throw SceneError("--out", 0, "", "cannot create " + o + ": " + up.string() + " is not a directory");
  auto undo = [&] {
    if (!created.empty()) fs::remove_all(created, ec);
  };
  if (!created.empty() && !fs::create_directories(out, ec)) {
    const std::string why = ec.message();
    undo();
    throw SceneError("--out", 0, "", "cannot create " + o + ": " + why);
  }
  const fs::path probe = out / (".overmps-write-test-" + std::to_string(::getpid()));
  if (FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    fs::remove(probe, ec);
  } else {
    const std::string why = std::strerror(errno);
    undo();
    throw SceneError("--out", 0, "", "cannot write into " + o + ": " + why);
  }
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string(), 0, "", "cannot read the file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// What a restart needs besides the checkpoint: DIR/scene.yaml (the scene's text as the run
/// read it) and DIR/restart.json (the scene's original path and the --set overrides).
void storeScene(const fs::path& out, const std::string& text, const std::string& source,
                const std::vector<std::string>& sets) {
  fs::create_directories(out);
  writeFileAtomically(out / "scene.yaml", text);
  writeFileAtomically(out / "restart.json", nlohmann::json{{"scene", source}, {"set", sets}}.dump(2) + "\n");
}

Scene loadStoredScene(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw SceneError("--restart", 0, "", dir.string() + " is not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) throw SceneError("--restart", 0, "", "cannot write into " + dir.string());
  if (!fs::exists(dir / "checkpoint.bin"))
    throw SceneError((dir / "checkpoint.bin").string(), 0, "",
                     "no checkpoint: not a directory overmps run wrote, or the run was killed before its first one");
  const auto args = dir / "restart.json";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readText(args));
    Scene s = loadSceneFromString(readText(dir / "scene.yaml"), (dir / "scene.yaml").string(),
                                  j.at("set").get<std::vector<std::string>>());
    s.file = j.at("scene").get<std::string>();  // as the first run named it (run.json, checkpoint)
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw SceneError(args.string(), 0, "", std::string("not what overmps run wrote: ") + e.what());
  }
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
  app.set_version_flag("--version", buildinfo::versionLine("overmps"));
  std::string scenePath, outDir;
  std::vector<std::string> sets;
  double endTime = -1;
  int threads = 0;
  bool force = false;
  std::string restartDir;
  app.footer(
      "Exit codes: 0 done; 2 bad input (the file, line and key are named; nothing is written) or an\n"
      "unusable checkpoint; 3 the run diverged (the last good state is written); 130 / 143 stopped\n"
      "by SIGINT / SIGTERM at the end of a step, after writing a checkpoint and run.json\n"
      "(\"status\": \"interrupted\"); 1 any other error (a file that cannot be written).\n"
      "Continue a stopped or killed run with: overmps run --restart DIR [--end-time T].");

  auto* run = app.add_subcommand("run", "run a scene");
  auto* sceneOpt = run->add_option("scene", scenePath, "scene file (YAML)");
  auto* outOpt = run->add_option("--out", outDir, "output directory")->type_name("DIR");
  run->add_option("--end-time", endTime,
                  "simulated end time, s (default: the scene's time.end; with --restart, the end time "
                  "the run was asked for)");
  auto* setOpt = run->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores; with --restart, as many as the run had)");
  auto* forceOpt = run->add_flag("--force", force, "overwrite the results of an earlier run in --out");
  run->add_option("--restart", restartDir,
                  "continue the run in DIR from its last checkpoint (DIR/checkpoint.bin, written every "
                  "output.checkpoint_steps steps and output.checkpoint_wall_s s of wall time, at the end "
                  "and on SIGINT/SIGTERM), with the scene stored in DIR; --end-time may extend it")
      ->type_name("DIR")
      ->excludes(sceneOpt)
      ->excludes(outOpt)
      ->excludes(setOpt)
      ->excludes(forceOpt);

  auto* check = app.add_subcommand("check", "validate a scene and print it resolved (JSON)");
  check->add_option("scene", scenePath, "scene file (YAML)")->required();
  check->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  bool explain = false;
  check->add_flag("--explain", explain, "print key, value, units and meaning, a line each, instead of JSON");

  auto* schema = app.add_subcommand("schema", "print the JSON Schema of a scene file (for editors)");
  bool markdown = false;
  schema->add_flag("--markdown", markdown, "print the table of scene keys (docs/scene-keys.md) instead");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kBadInput;
  }

  if (*schema) {
    std::cout << (markdown ? sceneKeysMarkdown() : sceneSchema().dump(2) + "\n");
    return kOk;
  }

  Scene scene;
  std::string sceneText;
  const bool restart = *run && !restartDir.empty();
  try {
    if (restart) {
      scene = loadStoredScene(restartDir);
      outDir = restartDir;
    } else {
      if (*run && (scenePath.empty() || outDir.empty()))
        throw SceneError("run", 0, "", "needs SCENE and --out DIR, or --restart DIR");
      sceneText = readText(scenePath);
      scene = loadSceneFromString(sceneText, scenePath, sets);
    }
    if (*run) {
      if (run->count("--end-time") && !(endTime > 0 && std::isfinite(endTime)))
        throw SceneError("--end-time", 0, "", "must be a positive, finite time");
      // More threads than this is no test of anything and may fail to start.
      constexpr int kMaxThreads = 1024;
      if (run->count("--threads") && (threads < 1 || threads > kMaxThreads))
        throw SceneError("--threads", 0, "", "must be in [1, " + std::to_string(kMaxThreads) + "]");
      if (!restart) prepareOutput(outDir, force);
    }
  } catch (const SceneError& e) {
    std::fprintf(stderr, "overmps: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {  // a fault of ours, not of the input: say so
    std::fprintf(stderr, "overmps: internal error while reading %s: %s\n", scenePath.c_str(), e.what());
    return kError;
  }

  if (*check) {
    const Footprint coarse = estimateFootprint(scene, scene.spacing, std::nullopt);
    if (explain) {
      std::cout << explainScene(scene);
      std::printf("footprint: about %.0f particles (%.0f fluid), %.0f MB", coarse.particles(), coarse.fluid,
                  coarse.bytes / 1e6);
      if (scene.overlap) {
        const Footprint fine = estimateFootprint(scene, scene.overlap->spacing, scene.overlap->region);
        std::printf("; a fine level of at most %.0f particles, %.0f MB", fine.particles(), fine.bytes / 1e6);
      }
      std::printf("; this machine has %.3g GB\n", machineMemoryBytes() / 1e9);
      return kOk;
    }
    // The resolved scene, and the estimate the memory guard judged it by.
    auto j = sceneToJson(scene);
    auto level = [](const Footprint& f) {
      return nlohmann::ordered_json{
          {"particles", f.particles()}, {"fluid", f.fluid}, {"wall", f.wall}, {"dummy", f.dummy}, {"bytes", f.bytes}};
    };
    j["footprint"]["coarse"] = level(coarse);
    if (scene.overlap)
      j["footprint"]["fine"] = level(estimateFootprint(scene, scene.overlap->spacing, scene.overlap->region));
    j["footprint"]["machine_memory_bytes"] = machineMemoryBytes();
    std::cout << j.dump(2) << "\n";
    return kOk;
  }

  if (threads > 0) omp_set_num_threads(threads);
  double end = endTime > 0 ? endTime : scene.end_time;
  const bool tty = isatty(fileno(stderr));
  spdlog::set_pattern("[%H:%M:%S] %v");
  installStopSignals();
  try {
    Simulation sim(scene);
    if (restart) {
      try {
        const OutputState& state = sim.restore(restartDir);
        if (endTime <= 0) end = state.end_time;
        if (end < sim.time() - 1e-9 * scene.max_dt)
          throw SceneError(
              "--end-time", 0, "",
              std::to_string(end) + " s is before the checkpoint's t = " + std::to_string(sim.time()) + " s");
        if (threads == 0 && state.threads > 0) omp_set_num_threads(state.threads);
        if (omp_get_max_threads() != state.threads)
          spdlog::warn("the run had {} threads, this one {}: it will not repeat the run to the last bit", state.threads,
                       omp_get_max_threads());
      } catch (const std::runtime_error& e) {  // CheckpointError, SceneError
        std::fprintf(stderr, "overmps: error: %s\n", e.what());
        return kBadInput;
      }
      spdlog::info("overmps: restart of {} from t = {} s (step {}), to t = {} s, {} threads", restartDir, sim.time(),
                   sim.stats().steps, end, omp_get_max_threads());
    } else {
      storeScene(outDir, sceneText, scenePath, sets);
      spdlog::info("overmps: scene {} ({}), spacing {} m, to t = {} s, {} threads", scene.name, scene.file,
                   scene.spacing, end, omp_get_max_threads());
    }
    sim.setStopRequest([] { return stopSignal() != 0; });
    sim.setProvenance(buildinfo::provenance(argc, argv));
    const auto& p = sim.coarse().particles();
    spdlog::info("particles: {} fluid, {} wall, {} dummy", p.count(Kind::Fluid), p.count(Kind::Wall),
                 p.count(Kind::Dummy));
    double lastLog = 0;
    auto progress = [&](const Progress& g) {
      const double left = g.time > 0 ? g.wall_s * (g.end_time - g.time) / g.time : NAN;
      if (tty) {
        std::fprintf(stderr, "\rt = %.4f / %.3f s  step %ld  dt %.2e  PPE %d it  %zu particles  ETA %s   ", g.time,
                     g.end_time, g.step, g.dt, g.ppe_iterations, g.particles, eta(left).c_str());
      } else if (g.wall_s - lastLog >= 10.0) {
        lastLog = g.wall_s;
        spdlog::info("t = {:.4f} / {:.3f} s, step {}, dt {:.2e}, PPE {} it, {} particles, ETA {}", g.time, g.end_time,
                     g.step, g.dt, g.ppe_iterations, g.particles, eta(left));
      }
    };
    const Simulation::Outcome outcome = sim.run(outDir, end, progress);
    if (tty) std::fprintf(stderr, "\n");
    switch (outcome) {
      case Simulation::Outcome::Diverged: {
        const std::string& why = sim.divergence();
        const std::string reason =
            why == "nan"     ? std::string("a NaN or infinite speed")
            : why == "speed" ? fmt::format("a speed above numerics.max_speed = {} m/s", scene.numerics.max_speed)
                             : fmt::format("more than numerics.max_lost_fraction = {} of the water through walls",
                                           scene.numerics.max_lost_fraction);
        spdlog::error("the run diverged at t = {:.5f} s ({}); the last good state is in {}", sim.time(), reason,
                      outDir);
        return kDiverged;
      }
      case Simulation::Outcome::Interrupted:
        spdlog::warn("stopped by signal {} at t = {:.5f} s; continue with: overmps run --restart {}", stopSignal(),
                     sim.time(), outDir);
        return 128 + stopSignal();
      case Simulation::Outcome::Done:
        break;
    }
    spdlog::info("done: t = {:.4f} s in {} steps; results in {}", sim.time(), sim.stats().steps, outDir);
    return kOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\novermps: error: %s\n", e.what());
    return kError;
  }
}
