#include "regularisation/DynamicStabilisation.hpp"

namespace overmps {

RegulariseStats DynamicStabilisation::apply(RegulariseContext& ctx) const {
  const double d = distance_ * ctx.c.l0;
  const auto& kind = ctx.parts.kind;
  return correctClosePairs(ctx, d, ctx.dt, [&](std::size_t, std::size_t j, const Vec3& r, double dist, Vec3& du) {
    const double share = kind[j] == Kind::Fluid ? 0.5 : 1.0;
    du -= share * (d - dist) / dist * r;
    return true;
  });
}

}  // namespace overmps
