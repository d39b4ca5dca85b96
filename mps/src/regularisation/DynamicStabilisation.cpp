#include "regularisation/DynamicStabilisation.hpp"

#include <cmath>

namespace overmps {

RegulariseStats DynamicStabilisation::apply(RegulariseContext& ctx) const {
  const double d = distance_ * ctx.c.l0, d2 = d * d;
  const auto& x = ctx.parts.pos;
  const auto& kind = ctx.parts.kind;
  long count = 0;
  const long nf = long(ctx.fluid.size());
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(ctx.fluid[f]);
    Vec3 du = Vec3::Zero();
    for (auto j : ctx.nl.of(i)) {
      const Vec3 r = x[j] - x[i];
      const double r2 = r.squaredNorm();
      if (r2 >= d2 || r2 <= 0) continue;
      const double dist = std::sqrt(r2);
      const double share = kind[j] == Kind::Fluid ? 0.5 : 1.0;
      du -= share * (d - dist) / dist * r;
      ++count;
    }
    ctx.dv[i] = du / ctx.dt;
  }
  RegulariseStats st;
  st.events = count;
  if (count > 0) st.energy = applyCorrection(ctx, true, true);
  return st;
}

}  // namespace overmps
