#include "wall/WallGuard.hpp"

#include <cmath>

#include "wall/ObstacleFace.hpp"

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
      Box grown = o;
      grown.min.array() -= m;
      grown.max.array() += m;
      if (!grown.containsOpen(p)) continue;
      const ObstacleFace face = nearestFreeFace(o, tank_, p, m);
      if (face.axis < 0) continue;
      const int axis = face.axis;
      const bool low = face.at < o.min[axis];
      p[axis] = face.at;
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
