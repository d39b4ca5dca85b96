// Simulation and RunStats: saving and restoring a checkpoint (the run loop is in Simulation.cpp).
#include <fstream>

#include "output/Checkpoint.hpp"
#include "scene/SceneJson.hpp"
#include "sim/Simulation.hpp"

namespace overmps {

// A field added to RunStats must be saved and loaded below (and checkpoint::kVersion raised).
static_assert(sizeof(RunStats) == 264, "RunStats changed: update RunStats::save/load");

void RunStats::save(CheckpointWriter& w) const {
  w.tag("STAT");
  w.put(steps);
  w.put(ppe_iterations_sum);
  w.put(ppe_iterations_max);
  w.put(ppe_iterations_last);
  w.put(ppe_unconverged);
  w.put(dt_min);
  w.put(dt_max);
  w.put(max_speed);
  w.put(collisions);
  w.put(max_penetrations);
  w.put(max_penetration_depth);
  w.put(max_above_roof);
  w.put(over_rim);
  w.put(through_walls);
  w.put(first_through_time);
  w.put(first_through_at);
  w.put(max_speed_time);
  w.put(max_pressure);
  w.put(max_pressure_time);
  w.put(particle_steps);
  w.put(energy);
  w.put(next_diagnostics);
  w.put(diagnostics);
  w.put(times);
}

void RunStats::load(CheckpointReader& r) {
  r.tag("STAT");
  r.get(steps);
  r.get(ppe_iterations_sum);
  r.get(ppe_iterations_max);
  r.get(ppe_iterations_last);
  r.get(ppe_unconverged);
  r.get(dt_min);
  r.get(dt_max);
  r.get(max_speed);
  r.get(collisions);
  r.get(max_penetrations);
  r.get(max_penetration_depth);
  r.get(max_above_roof);
  r.get(over_rim);
  r.get(through_walls);
  r.get(first_through_time);
  r.get(first_through_at);
  r.get(max_speed_time);
  r.get(max_pressure);
  r.get(max_pressure_time);
  r.get(particle_steps);
  r.get(energy);
  r.get(next_diagnostics);
  r.get(diagnostics);
  r.get(times);
}

void Simulation::save(CheckpointWriter& w) const {
  w.tag("SIMU");
  w.put(sceneToJson(scene_).dump());
  w.put(time_);
  w.put(next_output_);
  w.put(initial_volume_);
  w.put(initial_fluid_);
  saveStepState(w);
}

void Simulation::saveStepState(CheckpointWriter& w) const {
  stats_.save(w);
  coarse_->save(w);
  w.put(std::uint8_t(overlap_ != nullptr));
  if (overlap_) overlap_->save(w);
}

void Simulation::loadStepState(CheckpointReader& r) {
  stats_.load(r);
  coarse_->load(r);
  std::uint8_t fine;
  r.get(fine);
  r.require(bool(fine) == bool(overlap_), "overlap levels differ");
  if (overlap_) overlap_->load(r);
}

void Simulation::load(CheckpointReader& r) {
  r.tag("SIMU");
  std::string scene;
  r.get(scene);
  r.require(scene == sceneToJson(scene_).dump(), "it was written for another scene (or other --set values)");
  r.get(time_);
  r.get(next_output_);
  r.get(initial_volume_);
  r.get(initial_fluid_);
  loadStepState(r);
}

void Simulation::saveCheckpoint(const std::filesystem::path& file, const OutputState& out) const {
  CheckpointWriter w;
  save(w);
  w.tag("OUTP");
  w.put(out.csv_bytes);
  w.put(std::uint64_t(out.frames.size()));
  for (const auto& [t, name] : out.frames) {
    w.put(t);
    w.put(name);
  }
  w.put(out.end_time);
  w.put(out.threads);
  w.put(out.wall_s);
  w.put(out.cpu_s);
  w.save(file);
}

const OutputState& Simulation::restore(const std::filesystem::path& dir) {
  const auto file = dir / "checkpoint.bin";
  if (!std::filesystem::exists(file))
    throw CheckpointError(file, "no checkpoint (was " + dir.string() + " written by overmps run?)");
  CheckpointReader r(file);
  load(r);
  OutputState out;
  r.tag("OUTP");
  r.get(out.csv_bytes);
  std::uint64_t frames;
  r.get(frames);
  for (std::uint64_t k = 0; k < frames; ++k) {
    double t;
    std::string name;
    r.get(t);
    r.get(name);
    r.require(name.rfind("vtk/particles_", 0) == 0 && name.find("..") == std::string::npos,
              "a VTK frame named " + name);
    out.frames.emplace_back(t, name);
  }
  r.get(out.end_time);
  r.get(out.threads);
  r.get(out.wall_s);
  r.get(out.cpu_s);
  r.finish();

  // probes.csv must still hold every row up to the checkpoint, the last one whole.
  const auto csv = dir / "probes.csv";
  std::error_code ec;
  const auto size = std::filesystem::file_size(csv, ec);
  if (ec || size < out.csv_bytes)
    throw CheckpointError(file, csv.string() + " holds " +
                                    (ec ? std::string("nothing") : std::to_string(size) + " bytes") +
                                    ", the checkpoint was written after " + std::to_string(out.csv_bytes));
  std::ifstream in(csv, std::ios::binary);
  char last = 0;
  in.seekg(std::streamoff(out.csv_bytes) - 1);
  in.get(last);
  if (out.csv_bytes == 0 || last != '\n')
    throw CheckpointError(file, csv.string() + " does not end a row where the checkpoint says");
  resume_ = out;
  return *resume_;
}

}  // namespace overmps
