#include "regularisation/Collisions.hpp"

#include <cmath>

namespace overmps {

RegulariseStats Collisions::apply(RegulariseContext& ctx) const {
  const double dc = distance_ * ctx.c.l0, dc2 = dc * dc;
  const auto& x = ctx.parts.pos;
  const auto& v = ctx.parts.vel;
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
      if (r2 >= dc2 || r2 <= 0) continue;
      const Vec3 nrm = r / std::sqrt(r2);
      const double vn = (v[i] - v[j]).dot(nrm);
      if (vn <= 0) continue;
      const double share = kind[j] == Kind::Fluid ? 0.5 : 1.0;
      du -= share * (1.0 + e_) * vn * nrm;
      ++count;
    }
    ctx.dv[i] = du;
  }
  RegulariseStats st;
  st.events = count;
  if (count > 0) st.energy = applyCorrection(ctx, true, true);
  return st;
}

}  // namespace overmps
