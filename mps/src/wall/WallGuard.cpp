#include "wall/WallGuard.hpp"

#include <cmath>

namespace overmps {

RegulariseStats WallGuard::apply(RegulariseContext& ctx) const {
  const double m = distance_ * ctx.c.l0;
  auto& x = ctx.parts.pos;
  auto& v = ctx.parts.vel;
  long count = 0;
  double de = 0;
  const long nf = long(ctx.fluid.size());
#pragma omp parallel for schedule(static) reduction(+ : count, de)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(ctx.fluid[f]);
    if (ctx.fixed && (*ctx.fixed)[i]) continue;
    Vec3 p = x[i], u = v[i];
    bool moved = false;
    // The tank: each face keeps the centre m inside (an open top has no face).
    for (int a = 0; a < 3; ++a) {
      if (p[a] < tank_.min[a] + m) {
        p[a] = tank_.min[a] + m, u[a] = std::max(u[a], 0.0), moved = true;
      }
      if (p[a] > tank_.max[a] - m && !(a == 2 && open_top_)) {
        p[a] = tank_.max[a] - m, u[a] = std::min(u[a], 0.0), moved = true;
      }
    }
    // An obstacle: out through the face of least penetration of its box grown by m.
    for (const auto& o : obstacles_) {
      int axis = -1;
      double best = INFINITY, to = 0;
      for (int a = 0; a < 3; ++a) {
        const double lo = o.min[a] - m, hi = o.max[a] + m;
        if (!(p[a] > lo && p[a] < hi)) {
          axis = -2;
          break;
        }
        // A face on the tank's boundary (the box standing on the floor) is no way out.
        if (o.min[a] > tank_.min[a] && p[a] - lo < best) best = p[a] - lo, axis = a, to = lo;
        if (o.max[a] < tank_.max[a] && hi - p[a] < best) best = hi - p[a], axis = a, to = hi;
      }
      if (axis < 0) continue;
      const bool low = to < o.min[axis];
      p[axis] = to;
      u[axis] = low ? std::min(u[axis], 0.0) : std::max(u[axis], 0.0);
      moved = true;
    }
    if (!moved) continue;
    ++count;
    de += 0.5 * (u.squaredNorm() - v[i].squaredNorm()) - ctx.gravity.dot(p - x[i]);
    x[i] = p;
    v[i] = u;
  }
  RegulariseStats st;
  st.events = count;
  st.energy = ctx.mass * de;
  return st;
}

}  // namespace overmps
