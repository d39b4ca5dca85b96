#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "level/Level.hpp"
#include "overlap/OverlapStepper.hpp"
#include "probes/ProbeSampler.hpp"
#include "scene/Scene.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

struct Progress {
  double time, end_time, dt, wall_s;
  long step;
  int ppe_iterations;
  std::size_t particles;
};

/// Fluid particles out of their place, counted by where they are (run.json "lost"). Those
/// beyond the walls are removed after the step and counted, so these counts and the number of
/// fluid particles account for all the water.
struct Strays {
  std::size_t in_walls = 0;        ///< outside the fluid domain, within a wall's layers or an obstacle
  std::size_t through_walls = 0;   ///< below the rim and beyond the wall layers
  std::size_t above_roof = 0;      ///< above an open top, over the tank or its walls
  std::size_t over_rim = 0;        ///< above an open top, beyond the walls: left the tank
  double depth = 0;                ///< m, the deepest of them past the fluid domain's face (tank or obstacle)
  Vec3 through_at = Vec3::Zero();  ///< where the first particle through a wall is
};

/// Columns of run.json "diagnostics": time; kinetic and potential energy of the coarse fluid
/// (J, potential from z = 0); the energy the viscous term, the collisions, the pressure
/// correction and the other regularisers changed it by so far (J); the fluid's extent in x
/// (the 0.1 % and 99.9 % quantiles of the fluid particles' x, so a lone spray particle does
/// not count: the leading edges of a dam break); the largest fluid speed (m/s).
inline constexpr std::size_t kDiagnosticsColumns = 10;
inline const char* const kDiagnosticsNames[kDiagnosticsColumns] = {
    "time",     "kinetic",        "potential", "viscous", "collisions",
    "pressure", "regularisation", "x_min",     "x_max",   "max_speed"};

/// Wall-clock seconds of a step's work outside the levels' and the overlap's phases, summed
/// over the run (run.json phase_times_s.run).
struct RunTimes {
  double rollback_s = 0;     ///< the state before the step, kept for a rollback
  double checks_s = 0;       ///< fluid in and through walls, the extremes, the leavers removed
  double diagnostics_s = 0;  ///< the energy and front rows (diagnostics.interval)
  double probes_s = 0;       ///< the probes sampled into probes.csv
};

/// Figures of a run, summed over its steps; written into run.json (the fine level's are the
/// OverlapStepper's).
struct RunStats {
  long steps = 0;
  long ppe_iterations_sum = 0;
  int ppe_iterations_max = 0;
  int ppe_iterations_last = 0;
  long ppe_unconverged = 0;
  double dt_min = 1e300, dt_max = 0;
  double max_speed = 0;
  long collisions = 0;
  std::size_t max_penetrations = 0;
  double max_penetration_depth = 0;
  std::size_t max_above_roof = 0;
  std::size_t over_rim = 0;        // fluid particles removed: they left over the rim of an open tank
  std::size_t through_walls = 0;   // fluid particles removed: they went through a wall
  double first_through_time = -1;  // when and where the first went through (-1: none)
  Vec3 first_through_at = Vec3::Zero();
  double max_speed_time = 0;
  double max_pressure = 0, max_pressure_time = 0;  // over fluid particles of every level
  double particle_steps = 0;                       // sum over steps of all particles of the levels
  // Coarse level: what each phase did to the fluid's energy, summed (J); the diagnostics rows.
  StepEnergy energy;
  double next_diagnostics = 0;
  std::vector<std::array<double, kDiagnosticsColumns>> diagnostics;
  RunTimes times;
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);
};

/// What a run's outputs need to continue after a checkpoint.
struct OutputState {
  std::uint64_t csv_bytes = 0;                         ///< length of probes.csv when the checkpoint was written
  std::vector<std::pair<double, std::string>> frames;  ///< the VTK series so far
  double end_time = 0;                                 ///< the end time that run was asked for
  int threads = 0;                                     ///< its OpenMP threads (bitwise repeatable only with as many)
  double wall_s = 0, cpu_s = 0;                        ///< time the run had taken up to the checkpoint
};

/// A scene's time loop: the levels, the time step rule, probes and output, divergence checks.
class Simulation {
 public:
  explicit Simulation(const Scene& scene);
  ~Simulation();

  /// Time step: dt = min(max_dt, courant l0 / max|u|, time to the next output).
  double nextDt() const;
  /// One step of every level. Returns false when the step diverged: a NaN, a fluid speed
  /// above numerics.max_speed, or more than numerics.max_lost_fraction of the fluid particles
  /// gone through walls; the state is then the one before the step, to the byte that save()
  /// writes (the step's figures are kept apart for run.json: failure()). Coarse fluid particles
  /// beyond the wall layers are removed and counted: through a wall (below the rim; kept, such
  /// a particle would fall for ever and reach max_speed about 2 s later), or over the rim of an
  /// open tank.
  bool step(double dt);
  /// What the last failed step saw before it was undone (reason empty: it did not fail).
  struct Failure {
    std::string reason;              ///< "nan" (a NaN or infinite speed), "speed" or "through_walls"
    double max_speed = 0;            ///< the largest fluid speed it reached (1e300: not finite)
    double through_time = -1;        ///< when it took the first fluid particle through a wall
    Vec3 through_at = Vec3::Zero();  ///< and where (when the run had none through before)
  };
  const Failure& failure() const { return failure_; }
  const std::string& divergence() const { return failure_.reason; }

  /// How run() ended; the command line turns it into an exit code (mps/app/).
  enum class Outcome { Done, Diverged, Interrupted };
  /// Runs to end_time writing probes.csv, particles.pvd + vtk/, run.json and checkpoint.bin
  /// into out. Interrupted: the stop request came (checkpoint and run.json written first).
  Outcome run(const std::filesystem::path& out, double end_time, const std::function<void(const Progress&)>& progress);
  /// Written into run.json as `provenance` (what built the program, host, date, command line).
  void setProvenance(nlohmann::ordered_json p) { provenance_ = std::move(p); }
  const nlohmann::ordered_json& provenance() const { return provenance_; }
  /// Asked after every step; true: run() writes a checkpoint and run.json with status
  /// "interrupted" and returns Outcome::Interrupted.
  void setStopRequest(std::function<bool()> stop) { stop_ = std::move(stop); }

  /// Everything the next steps depend on: time, next output time, stats, the coarse level,
  /// the overlap. load() expects a simulation built from the same scene (checked).
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);
  /// save() and the outputs' state into a checkpoint file (atomically).
  void saveCheckpoint(const std::filesystem::path& file, const OutputState& out) const;
  /// Loads dir/checkpoint.bin; run() into dir then continues the outputs (probes.csv cut at
  /// the checkpoint's row) instead of starting them. Throws CheckpointError on a missing,
  /// corrupt or mismatched checkpoint or a probes.csv shorter than it says.
  const OutputState& restore(const std::filesystem::path& dir);

  double time() const { return time_; }
  const Scene& scene() const { return scene_; }
  const Level& coarse() const { return *coarse_; }
  Level& coarse() { return *coarse_; }
  /// The overlap (null without one) and its fine level.
  const OverlapStepper* overlap() const { return overlap_.get(); }
  const Level* fine() const { return overlap_ ? &overlap_->fine() : nullptr; }
  /// The coarse level and, with an overlap, the fine one.
  std::vector<const Level*> levels() const;
  const RunStats& stats() const { return stats_; }
  /// Coarse fluid particles and their volume at t = 0.
  std::size_t initialFluid() const { return initial_fluid_; }
  double initialVolume() const { return initial_volume_; }
  /// Fluid particles now out of their place (in a wall or obstacle, beyond the walls, above
  /// the roof), by place.
  Strays strays() const;

 private:
  Scene scene_;
  std::unique_ptr<Level> coarse_;
  std::unique_ptr<OverlapStepper> overlap_;
  ProbeSampler probes_;
  double time_ = 0;
  double next_output_ = 0;
  RunStats stats_;
  Failure failure_;
  void recordExtremes(double umax, const Strays& now);
  void recordDiagnostics();
  void removeLeavers();
  /// What a step changes (the run's figures, the levels, the overlap), as a checkpoint holds
  /// it: step() keeps it in before_ and loads it back when the step fails.
  void saveStepState(CheckpointWriter& w) const;
  void loadStepState(CheckpointReader& r);
  std::unique_ptr<CheckpointWriter> before_;
  double initial_volume_ = 0;
  std::size_t initial_fluid_ = 0;
  std::function<bool()> stop_;
  std::optional<OutputState> resume_;
  nlohmann::ordered_json provenance_;
};

}  // namespace overmps
