#pragma once
// The Laplacian artificial viscosity between closing pairs only
// (numerics.artificial_viscosity_form: closing).
#include "viscosity/ArtificialViscosity.hpp"

namespace overmps {

/// The Laplacian (7)'s terms of the pairs that approach each other, the whole relative velocity
/// (shear included), nothing from the pairs that move apart:
///   a_i = nu_a 2d / (n0 lambda) sum_j w_ij u_ij [u_ij . r_ij < 0],   u_ij = u_j - u_i.
/// Between the Laplacian and the approach form (viscosity/ApproachViscosity.hpp): a front that
/// thins as it runs (its pairs part) is not dragged back, while water driven together, as at
/// an impact, is damped as the Laplacian damps it, along the pair's line and across it.
/// The switch depends on the pair alone, so the sum stays pairwise antisymmetric (momentum is
/// conserved among fluid particles). With `walls`, a wall or dummy neighbour w takes part with
/// u_iw = u_w - u_i while i approaches w (sliding along a floor meets the wall particles ahead),
/// or with `slip` with its part along the wall's normal at i only (viscosity/WallSlip.hpp),
/// that is only while i moves into the wall.
class ClosingViscosity final : public ArtificialViscosity {
 public:
  ClosingViscosity(double nu, bool walls, bool slip) : nu_(nu), walls_(walls), slip_(slip) {}
  Vec3 accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i) const override;

 private:
  double nu_;
  bool walls_;
  bool slip_;
};

}  // namespace overmps
