#pragma once
// An artificial viscosity that leaves a linear velocity field alone (numerics.artificial_viscosity_form).
#include "viscosity/ArtificialViscosity.hpp"

namespace overmps {

/// Damps only what a linear velocity field does not explain. The Laplacian (7) of a linear
/// field is zero on a full neighbourhood but not on a one-sided one: at a surge front, where
/// u grows linearly toward the tip (Ritter's solution), nu lap u drags the tip back toward
/// the slower water behind it. Here the velocity gradient is fitted first and only the
/// residual is diffused:
///   G_i = [sum_j w_ij (u_j - u_i) r_ij^T / r_ij^2] [sum_j w_ij r_ij r_ij^T / r_ij^2]^+,
///   a_i = nu_a 2d / (n0 lambda) sum_j w_ij (u_j - u_i - G_i r_ij),
/// sums over the fluid neighbours, w the Laplacian's kernel, ^+ the inverse on the
/// eigen-directions the neighbourhood supports (a sheet or a chain is fitted along itself).
/// Zero for any linear field on any neighbourhood; the lattice's noise modes (a particle
/// against its neighbours) are damped as by the Laplacian. With walls, the wall and dummy
/// neighbours add their terms of (7), nu_a 2d / (n0 lambda) w_ij (u_j - u_i): the wall friction
/// of the Laplacian form, kept apart from the fluid's drag on itself; with `slip` only their
/// part along the wall's normal (viscosity/WallSlip.hpp).
class ResidualViscosity final : public ArtificialViscosity {
 public:
  ResidualViscosity(double nu, bool walls, bool slip = false) : nu_(nu), walls_(walls), slip_(slip) {}
  Vec3 accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i) const override;

 private:
  double nu_;
  bool walls_;
  bool slip_;
};

}  // namespace overmps
