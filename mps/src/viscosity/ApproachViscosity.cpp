#include "viscosity/ApproachViscosity.hpp"

#include "viscosity/WallSlip.hpp"

namespace overmps {

Vec3 ApproachViscosity::accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                              std::size_t i) const {
  const auto& x = parts.pos;
  const auto& u = parts.vel;
  const auto row = nl.of(i);
  const Vec3 normal = walls_ ? viscosity::wallNormal(parts, nl, c, i) : Vec3::Zero();
  const bool atWall = normal.squaredNorm() > 0;
  Vec3 s = Vec3::Zero();
  for (auto j : row) {
    const bool fluid = parts.kind[j] == Kind::Fluid;
    if (!fluid && !atWall) continue;
    const Vec3 r = x[j] - x[i];
    const double len = r.norm();
    if (len <= 0) continue;
    const double w = c.w_lap(len);
    // a wall moves with the fluid along itself (free slip): only the normal relative velocity
    const Vec3 du = fluid ? Vec3(u[j] - u[i]) : Vec3((u[j] - u[i]).dot(normal) * normal);
    const double closing = du.dot(r) / len;
    if (w > 0 && closing < 0) s += (w * closing / len) * r;
  }
  return nu_ * 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

}  // namespace overmps
