#pragma once
#include "regularisation/Regulariser.hpp"

namespace overmps {

/// Particle shifting: each fluid particle moves down the gradient of the particle
/// concentration C = n/n0 (Lind et al. 2012), with the diffusion coefficient of Skillen et al.
/// (2013) and Lind's term against pairing:
///   dr_i = -D grad C_i,   D = A l0 |u_i| dt,
///   grad C_i = -(1/n0) sum_j (1 + R (W_ij / W(l0))^4) dW/dr(r_ij) r_ij/|r_ij|,  R = 0.2.
/// Wall and dummy neighbours count, so water is shifted away from walls, never into them.
/// "fickian": free-surface particles are not shifted. "optimised" (Khayyer, Gotoh & Shimizu
/// 2017): free-surface particles and those with a free-surface neighbour lose the component
/// of dr_i normal to the surface (a surface stays where the pressure put it), interior
/// particles shift in full. The normal is -N/|N|, N = W(0) F_i + sum_j W_ij F_j over the fluid
/// neighbours, F the asymmetry vector (10): n from grad C itself would remove all of dr_i, and
/// a particle's own F leans with its own displacement. Velocities are left as they are.
class ParticleShifting : public Regulariser {
 public:
  ParticleShifting(bool optimised, double coefficient) : optimised_(optimised), a_(coefficient) {}
  Stage stage() const override { return Stage::AfterCorrection; }
  RegulariseStats apply(RegulariseContext& ctx) const override;

 private:
  bool optimised_;
  double a_;
};

}  // namespace overmps
