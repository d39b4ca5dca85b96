#include "regularisation/ParticleShifting.hpp"

#include <cmath>

namespace overmps {

RegulariseStats ParticleShifting::apply(RegulariseContext& ctx) const {
  const auto& x = ctx.parts.pos;
  const auto& v = ctx.parts.vel;
  const auto& surface = ctx.parts.surface;
  const auto& kind = ctx.parts.kind;
  const double re = ctx.c.w_n.re, re2 = re * re, l0 = ctx.c.l0;
  const double w0 = ctx.c.w_n(l0), wself = ctx.c.w_n(0.0);
  constexpr double R = 0.2;
  const long nf = long(ctx.fluid.size());
  // The asymmetry vector F (10) of every fluid particle (in dv, unused here): the optimised form
  // takes the surface normal from F averaged over the neighbourhood, since a particle's own F
  // leans with its own displacement.
  auto& asym = ctx.dv;
  if (optimised_) {
#pragma omp parallel for schedule(static)
    for (long f = 0; f < nf; ++f) {
      const std::size_t i = std::size_t(ctx.fluid[f]);
      Vec3 a = Vec3::Zero();
      for (auto j : ctx.nl.of(i)) {
        const Vec3 r = x[j] - x[i];
        const double r2 = r.squaredNorm();
        if (r2 >= re2 || r2 <= 0) continue;
        const double d = std::sqrt(r2);
        a += ctx.c.w_n(d) / d * r;
      }
      asym[i] = a;
    }
  }
  long count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(ctx.fluid[f]);
    ctx.dx[i] = Vec3::Zero();
    if ((ctx.fixed && (*ctx.fixed)[i]) || (!optimised_ && surface[i])) continue;
    Vec3 grad = Vec3::Zero();
    Vec3 normal = optimised_ ? Vec3(wself * asym[i]) : Vec3::Zero();
    bool nearSurface = surface[i];
    for (auto j : ctx.nl.of(i)) {
      const Vec3 r = x[j] - x[i];
      const double r2 = r.squaredNorm();
      if (r2 >= re2 || r2 <= 0) continue;
      const double d = std::sqrt(r2);
      const double wij = ctx.c.w_n(d);
      const double q = wij / w0;
      grad -= (1.0 + R * q * q * q * q) * ctx.c.w_n.derivative(d) / d * r;
      if (kind[j] != Kind::Fluid) continue;
      nearSurface = nearSurface || surface[j];
      if (optimised_) normal += wij * asym[j];
    }
    grad /= ctx.c.n0;
    Vec3 dr = -a_ * l0 * v[i].norm() * ctx.dt * grad;
    if (optimised_ && nearSurface) {
      const double a = normal.norm();
      if (a > 0) {
        const Vec3 nrm = -normal / a;
        dr -= dr.dot(nrm) * nrm;
      }
    }
    ctx.dx[i] = dr;
    count += dr.squaredNorm() > 0;
  }
  RegulariseStats st;
  st.events = count;
  st.energy = applyCorrection(ctx, false, false);
  return st;
}

}  // namespace overmps
