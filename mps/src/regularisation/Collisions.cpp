#include "regularisation/Collisions.hpp"

namespace overmps {

RegulariseStats Collisions::apply(RegulariseContext& ctx) const {
  const auto& v = ctx.parts.vel;
  const auto& kind = ctx.parts.kind;
  const double e = e_;
  return correctClosePairs(ctx, distance_ * ctx.c.l0, 1.0,
                           [&](std::size_t i, std::size_t j, const Vec3& r, double dist, Vec3& du) {
                             const Vec3 nrm = r / dist;
                             const double vn = (v[i] - v[j]).dot(nrm);
                             if (vn <= 0) return false;
                             const double share = kind[j] == Kind::Fluid ? 0.5 : 1.0;
                             du -= share * (1.0 + e) * vn * nrm;
                             return true;
                           });
}

}  // namespace overmps
