#pragma once
#include <cstdint>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps {

/// One pressure Poisson problem of a level at the predicted positions r*.
struct PpeProblem {
  const Particles& parts;
  const NeighborList& nl;
  const LevelConstants& c;
  double dt;
  double density;
  const std::vector<std::uint8_t>& unknown;  ///< 1: p_i is solved for (fluid or wall, inner)
  const std::vector<double>& source;         ///< s_i of a SourceTerm (PPE right-hand side)
  /// Optional, eq. (16): weight c (n0 - n*_i) of a virtual neighbour at pressure p_cell,
  /// added to the diagonal, and the matching right-hand side c (n0 - n*_i) p_cell.
  const std::vector<double>* virtual_weight = nullptr;
  const std::vector<double>* virtual_pressure = nullptr;
  /// Optional: W_lap(|r_j - r_i|) of every neighbour-list entry at these positions (nl.index
  /// order), so that the assembly need not evaluate the kernel again.
  const std::vector<double>* pair_weights = nullptr;
  /// Optional: particles with a prescribed pressure parts.p[j] (not unknowns), which enter
  /// their neighbours' rows as Dirichlet values, as free-surface neighbours do with p = 0.
  const std::vector<std::uint8_t>* fixed = nullptr;
  /// Neumann walls: wall and dummy neighbours (not unknowns) enter a row with the mirrored
  /// p_j = p_i + rho g.(r_j - r_i), a known term (NeumannWall, wall/WallPressure.hpp).
  bool mirror_solids = false;
  /// Dummy neighbours enter a row with the hydrostatic p_d = p_i + rho g.(r_d - r_i), a known
  /// term, instead of being left out (numerics.dummies_in_ppe).
  bool hydrostatic_dummies = false;
  /// Space potential (numerics.free_surface), 0: off; else every row with a thin neighbourhood
  /// gets a virtual neighbour at p = 0 of weight space_potential spp_scale max(0, n0 - n_i)
  /// (numerics.space_potential_scale; spp_scale: LevelConstants).
  double space_potential = 0;
  Vec3 gravity = Vec3::Zero();
};

struct PpeStats {
  int rows = 0;
  int iterations = 0;
  double residual = 0;
  bool converged = true;
  double assembly_s = 0;
  double solve_s = 0;
};

/// Strategy for the pressure of a level: given the problem, writes p for the unknowns and
/// leaves every other particle's p untouched.
class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  virtual PpeStats solve(const PpeProblem& problem, std::vector<double>& p) = 0;
};

}  // namespace overmps
