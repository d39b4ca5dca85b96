#pragma once
// The artificial viscosity's wall terms with the wall as a free-slip surface
// (numerics.artificial_viscosity_wall_slip).
#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps::viscosity {

/// n_i = sum_w w_iw (r_i - r_w) / |sum_w w_iw (r_i - r_w)| over i's wall and dummy neighbours w,
/// the direction from them to i (at a flat wall its normal; in a corner the bisector); zero
/// when i has none. With `du`, sum_w w_iw (u_w - u_i) too, from the same pass.
inline Vec3 wallNormal(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i,
                       Vec3* du = nullptr) {
  const auto& x = parts.pos;
  const auto& u = parts.vel;
  Vec3 normal = Vec3::Zero();
  for (auto j : nl.of(i)) {
    if (parts.kind[j] == Kind::Fluid) continue;
    const double w = c.w_lap((x[j] - x[i]).norm());
    normal += w * (x[i] - x[j]);
    if (du) *du += w * (u[j] - u[i]);
  }
  const double len = normal.norm();
  return len > 0 ? Vec3(normal / len) : Vec3::Zero();
}

/// The wall and dummy terms of the Laplacian (7), 2d / (n0 lambda) sum_w w_iw (u_w - u_i),
/// with only their part along the wall's normal kept:
///   2d / (n0 lambda) sum_w w_iw ((u_w - u_i) . n_i) n_i,   n_i = wallNormal() above.
/// The artificial viscosity is there to damp the lattice's particle-size modes, which against
/// a wall are motions into and out of it; its tangential part is a wall friction of
/// nu_a = alpha l0 sqrt(|g| l0), hundreds of times water's, that a thin film along a floor or a
/// narrow slab between side walls feels over its whole depth. Keeping the normal part only is
/// the free-slip wall of Adami, Hu & Adams 2012 (the wall's velocity taken equal to the fluid's
/// tangential one) applied to the artificial term; the physical viscosity keeps its no-slip wall.
inline Vec3 wallSlipTerm(const Particles& parts, const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  Vec3 sum = Vec3::Zero();
  const Vec3 normal = wallNormal(parts, nl, c, i, &sum);
  if (normal.squaredNorm() <= 0) return Vec3::Zero();
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * sum.dot(normal) * normal;
}

}  // namespace overmps::viscosity
