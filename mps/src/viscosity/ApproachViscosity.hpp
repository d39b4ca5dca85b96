#pragma once
// An artificial viscosity between approaching pairs only (numerics.artificial_viscosity_form: approach).
#include "viscosity/ArtificialViscosity.hpp"

namespace overmps {

/// Damps only the closing speed of pairs that approach each other, along their line, with the
/// Laplacian's weights:
///   a_i = nu_a 2d / (n0 lambda) sum_j w_ij min(0, u_ij . e_ij) e_ij,
///   u_ij = u_j - u_i, e_ij = (r_j - r_i) / |r_j - r_i|,
/// the switch of Monaghan's (1992) SPH artificial viscosity: nothing between pairs that move
/// apart, so a front that thins as it runs (u growing toward its tip) is not dragged back, as
/// it is by the Laplacian (7); a linear field on a full neighbourhood and a rigid motion give
/// zero, a shear on a one-sided neighbourhood (a surface) less than the Laplacian's. What it
/// keeps is what the artificial term is there for: a particle driven into its neighbours is
/// slowed. Pairwise antisymmetric: momentum is conserved among fluid particles.
/// With `walls`, a wall or dummy neighbour w takes part with u_iw = ((u_w - u_i) . n_i) n_i,
/// n_i the wall's normal at i (viscosity/WallSlip.hpp): water driven into a wall is slowed,
/// water sliding along it or leaving it is not (a free-slip wall, Adami, Hu & Adams 2012).
class ApproachViscosity final : public ArtificialViscosity {
 public:
  ApproachViscosity(double nu, bool walls) : nu_(nu), walls_(walls) {}
  Vec3 accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i) const override;

 private:
  double nu_;
  bool walls_;
};

}  // namespace overmps
