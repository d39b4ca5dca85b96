#include "viscosity/ClosingViscosity.hpp"

#include "viscosity/WallSlip.hpp"

namespace overmps {

Vec3 ClosingViscosity::accel(const Particles& parts, const NeighborList& nl, const LevelConstants& c,
                             std::size_t i) const {
  const auto& x = parts.pos;
  const auto& u = parts.vel;
  const Vec3 normal = walls_ && slip_ ? viscosity::wallNormal(parts, nl, c, i) : Vec3::Zero();
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const bool fluid = parts.kind[j] == Kind::Fluid;
    if (!fluid && !walls_) continue;
    const Vec3 r = x[j] - x[i];
    const double len = r.norm();
    if (len <= 0) continue;
    const double w = c.w_lap(len);
    const Vec3 du = fluid || !slip_ ? Vec3(u[j] - u[i]) : Vec3((u[j] - u[i]).dot(normal) * normal);
    if (w > 0 && du.dot(r) < 0) s += w * du;
  }
  return nu_ * 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

}  // namespace overmps
