#include <cmath>

#include "regularisation/Collisions.hpp"
#include "regularisation/DynamicStabilisation.hpp"
#include "regularisation/ParticleShifting.hpp"
#include "regularisation/Regulariser.hpp"
#include "wall/WallGuard.hpp"

namespace overmps {

double applyCorrection(RegulariseContext& ctx, bool move_with_velocity, bool change_velocity) {
  auto& x = ctx.parts.pos;
  auto& v = ctx.parts.vel;
  const long nf = long(ctx.fluid.size());
  double de = 0;
#pragma omp parallel for schedule(static) reduction(+ : de)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(ctx.fluid[f]);
    if (ctx.fixed && (*ctx.fixed)[i]) continue;
    const Vec3 dxi = move_with_velocity ? Vec3(ctx.dt * ctx.dv[i]) : ctx.dx[i];
    if (change_velocity) {
      const Vec3 v1 = v[i] + ctx.dv[i];
      de += 0.5 * (v1.squaredNorm() - v[i].squaredNorm());
      v[i] = v1;
    }
    de -= ctx.gravity.dot(dxi);
    x[i] += dxi;
  }
  return ctx.mass * de;
}

std::vector<std::unique_ptr<Regulariser>> makeRegularisers(const Scene& scene) {
  const Numerics& n = scene.numerics;
  std::vector<std::unique_ptr<Regulariser>> r;
  if (n.collision_distance > 0) r.push_back(std::make_unique<Collisions>(n.collision_distance, n.restitution));
  if (n.ds_distance > 0) r.push_back(std::make_unique<DynamicStabilisation>(n.ds_distance));
  if (n.shifting != Shifting::None)
    r.push_back(std::make_unique<ParticleShifting>(n.shifting == Shifting::Optimised, n.shifting_coefficient));
  if (n.wall_distance > 0)  // last: nothing after it moves a particle
    r.push_back(std::make_unique<WallGuard>(scene.tank, scene.open_top, scene.obstacles, n.wall_distance));
  return r;
}

}  // namespace overmps
