#pragma once
#include <memory>
#include <vector>

#include "level/Particles.hpp"
#include "level/StepHooks.hpp"
#include "neighbors/CellList.hpp"
#include "operators/LevelConstants.hpp"
#include "pressure/PressureSolver.hpp"
#include "scene/Scene.hpp"
#include "surface/SurfaceDetector.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// Wall-clock seconds spent in each phase of the step, summed over the run.
struct PhaseTimes {
  double explicit_s = 0, neighbors_s = 0, density_surface_s = 0, ppe_assembly_s = 0,
         ppe_solve_s = 0, correction_s = 0;
};

struct StepStats {
  PpeStats ppe;
  int collisions = 0;
};

/// One resolution's particles and its MPS stepper (semi-implicit, Koshizuka & Oka 1996, with
/// the models of section 2 of the paper).
class Level {
 public:
  struct Physics {
    double density, viscosity;
    Vec3 gravity;
  };
  Level(Particles particles, double spacing, const Physics& physics, const Numerics& numerics,
        const Box& bounds, std::unique_ptr<PressureSolver> pressure,
        std::unique_ptr<SurfaceDetector> surface);

  /// Neighbour lists, number density and surface flags of the initial state.
  void prepare();

  /// One step of length dt:
  ///  1. u* = u + dt (nu lap u + g),  r* = r + dt u*           (explicit, eq. (2) without p)
  ///  2. neighbour lists at r*, collisions of close pairs
  ///  3. n*, free surface (10)-(11), div u* (6)
  ///  4. PPE (9) for p^{n+1}
  ///  5. u = u* - dt/rho <grad p> (5),  r = r* - dt^2/rho <grad p>
  StepStats step(double dt);

  /// The largest fluid speed.
  double maxFluidSpeed() const;
  void setHooks(StepHooks* hooks) { hooks_ = hooks; }

  Particles& particles() { return parts_; }
  const Particles& particles() const { return parts_; }
  const NeighborList& neighbors() const { return nl_; }
  const CellList& cells() const { return cells_; }
  const LevelConstants& constants() const { return c_; }
  const PhaseTimes& times() const { return times_; }
  double spacing() const { return c_.l0; }
  /// Particles whose neighbourhood was computed this step (fluid, and walls near fluid).
  const std::vector<std::uint8_t>& active() const { return need_; }

  /// Rebuilds cell bins and neighbour lists at the current positions (after births/removals).
  void rebuildNeighbors();

  /// The state the next step depends on: the particles, the step count (for the reordering),
  /// the phase times, and the positions and kinds the neighbour lists were built from (the
  /// next step's viscous term and a coupling's searches still use those lists), so that
  /// load() rebuilds the very same lists and a restarted run repeats the continuous one.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  void explicitStep(double dt);
  int collide(double dt);
  void densityAndSurface();
  PpeStats solvePressure(double dt);
  void correct(double dt);
  /// Cell bins, neighbour rows and need_ from list_pos_ and list_kind_.
  void indexNeighbors();
  /// The fluid (and, with rows, the particles with a row) as index lists.
  void listParticles(bool rows);

  Particles parts_;
  LevelConstants c_;
  Physics phys_;
  Numerics num_;
  CellList cells_;
  NeighborList nl_;
  std::unique_ptr<PressureSolver> pressure_;
  std::unique_ptr<SurfaceDetector> surface_;
  StepHooks* hooks_ = nullptr;
  std::vector<Vec3> list_pos_;  // positions and kinds at the last neighbour build
  std::vector<Kind> list_kind_;
  std::vector<std::uint8_t> need_, unknown_, fixed_, fluid_, wall_;
  bool has_fixed_ = false;
  // Scratch kept from step to step (no allocation per step); every one is rewritten before it
  // is read in a step, so none of it is part of a checkpoint.
  Particles spare_;  // the reordering by cell
  std::vector<std::int32_t> fluidIdx_, rowIdx_;  // the fluid; the particles with a row
  std::vector<double> div_, vweight_, vpressure_, pself_;
  std::vector<double> pairw_;  // W(|r_j - r_i|) per neighbour-list entry, at this step's r*
  std::vector<Vec3> dv_, gextra_;
  long steps_ = 0;
  PhaseTimes times_;
};

}  // namespace overmps
