#pragma once
#include <memory>
#include <vector>

#include "level/Particles.hpp"
#include "level/StepHooks.hpp"
#include "neighbors/CellList.hpp"
#include "operators/LevelConstants.hpp"
#include "pressure/PressureGradient.hpp"
#include "pressure/PressureSolver.hpp"
#include "pressure/SourceTerm.hpp"
#include "regularisation/Regulariser.hpp"
#include "scene/Scene.hpp"
#include "surface/SurfaceDetector.hpp"
#include "viscosity/ArtificialViscosity.hpp"
#include "wall/WallPressure.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// Wall-clock seconds spent in each phase of the step, summed over the run.
struct PhaseTimes {
  double explicit_s = 0, neighbors_s = 0, density_surface_s = 0, ppe_assembly_s = 0, ppe_solve_s = 0, correction_s = 0,
         regularisation_s = 0;
  double ppe_setup_s = 0;  ///< the pressure step outside assembly and solve: source, walls, clamp
};

/// J: what each phase of a step changed in the fluid's kinetic plus potential energy
/// (negative: energy taken). Gravity alone changes neither sum; the explicit phase's share
/// is the viscous work, its O(dt^2) change under gravity is counted with the pressure's.
struct StepEnergy {
  double viscous = 0, collisions = 0, pressure = 0, regularisation = 0;
  StepEnergy& operator+=(const StepEnergy& o) {
    viscous += o.viscous, collisions += o.collisions, pressure += o.pressure, regularisation += o.regularisation;
    return *this;
  }
};

struct StepStats {
  PpeStats ppe;
  int collisions = 0;
  long regularised = 0;  ///< pairs or particles the after-correction regularisers changed
  StepEnergy energy;
};

/// One resolution's particles and its MPS stepper (semi-implicit, Koshizuka & Oka 1996, with
/// the models of section 2 of the paper).
class Level {
 public:
  struct Physics {
    double density, viscosity;
    Vec3 gravity;
  };
  /// The methods a level's step is made of (each chosen by scene keys: sim/Factory).
  struct Methods {
    std::unique_ptr<PressureSolver> pressure;
    std::unique_ptr<SurfaceDetector> surface;
    std::unique_ptr<SourceTerm> source;
    std::unique_ptr<PressureGradient> gradient;
    std::vector<std::unique_ptr<Regulariser>> regularisers;
    std::unique_ptr<WallPressure> wall;
    /// The artificial viscosity when its form is not the Laplacian (7); null: the Laplacian.
    std::unique_ptr<ArtificialViscosity> viscosity;
  };
  Level(Particles particles, double spacing, const Physics& physics, const Numerics& numerics, const Box& bounds,
        Methods methods);

  /// Neighbour lists, number density and surface flags of the initial state.
  void prepare();

  /// One step of length dt:
  ///  1. u* = u + dt (nu lap u + g),  r* = r + dt u*           (explicit, eq. (2) without p)
  ///  2. neighbour lists at r*, regularisers of that stage (collisions of close pairs)
  ///  3. n*, free surface (10)-(11)
  ///  4. the source term (eq. (9) or another), the PPE for p^{n+1}
  ///  5. u = u* - dt/rho <grad p>,  r = r* - dt^2/rho <grad p>
  ///  6. regularisers of that stage (dynamic stabilisation, particle shifting)
  StepStats step(double dt);

  /// The largest fluid speed.
  double maxFluidSpeed() const;
  void setHooks(StepHooks* hooks) { hooks_ = hooks; }

  Particles& particles() { return parts_; }
  const Particles& particles() const { return parts_; }
  const NeighborList& neighbors() const { return nl_; }
  /// The bins of the last neighbour build: they hold the particles listedParticles() counts, at
  /// the positions they had then (listDisplacement() since).
  const CellList& cells() const { return cells_; }
  /// Particles the last neighbour build binned (those after them were added since).
  std::size_t listedParticles() const { return list_pos_.size(); }
  /// The largest distance a binned particle moved since the last neighbour build: a search of
  /// cells() at the current positions reaches that much further to miss none.
  double listDisplacement() const;
  const LevelConstants& constants() const { return c_; }
  const PhaseTimes& times() const { return times_; }
  double spacing() const { return c_.l0; }
  /// Mass of one particle, rho l0^3.
  double mass() const { return phys_.density * c_.l0 * c_.l0 * c_.l0; }
  /// Particles whose neighbourhood was computed this step (fluid, and walls near fluid).
  const std::vector<std::uint8_t>& active() const { return need_; }

  /// Rebuilds cell bins and neighbour lists at the current positions.
  void rebuildNeighbors();
  /// Removes the particles flagged in `remove` and keeps the lists of the rest: their rows lose
  /// the removed ones and are renumbered, the cells are binned again from the positions of the
  /// last build. The next step's explicit phase and the searches between steps (probes,
  /// births) then see the particles that are there, without a new search. Particles added
  /// since the last build (births) have no row until the next one: their first explicit phase
  /// is gravity alone.
  void removeParticles(const std::vector<std::uint8_t>& remove);

  /// The state the next step depends on: the particles, the step count (for the reordering),
  /// the phase times, and the positions and kinds the neighbour lists were built from (the
  /// next step's viscous term and a coupling's searches still use those lists), so that
  /// load() rebuilds the very same lists and a restarted run repeats the continuous one.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  std::pair<double, double> explicitStep(double dt);
  RegulariseStats regularise(Regulariser::Stage stage, double dt);
  void densityAndSurface();
  PpeStats solvePressure(double dt);
  double correct(double dt);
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
  Methods m_;
  StepHooks* hooks_ = nullptr;
  std::vector<Vec3> list_pos_;  // positions and kinds at the last neighbour build
  std::vector<Kind> list_kind_;
  std::vector<std::uint8_t> need_, unknown_, fixed_, fluid_, wall_;
  bool has_fixed_ = false;
  // Scratch kept from step to step (no allocation per step); every one is rewritten before it
  // is read in a step, so none of it is part of a checkpoint.
  Particles spare_;                              // the reordering by cell
  std::vector<std::int32_t> fluidIdx_, rowIdx_;  // the fluid; the particles with a row
  std::vector<double> source_, vweight_, vpressure_, pself_;
  std::vector<double> pairw_;  // W(|r_j - r_i|) per neighbour-list entry, at this step's r*
  std::vector<Vec3> dv_, dx_, gextra_;
  NeighborList spareList_;              // removeParticles' renumbered rows
  std::vector<std::int32_t> renumber_;  // removeParticles: old index -> new (-1: removed)
  long steps_ = 0;
  PhaseTimes times_;
};

}  // namespace overmps
