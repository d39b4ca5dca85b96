#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// What a regulariser may read and move: the fluid particles of one level.
struct RegulariseContext {
  Particles& parts;
  const NeighborList& nl;
  const LevelConstants& c;
  const std::vector<std::int32_t>& fluid;  ///< indices of the fluid particles
  const std::vector<std::uint8_t>* fixed;  ///< particles a coupling moves (left alone), or null
  double dt;
  double mass;  ///< of one particle, rho l0^3
  Vec3 gravity;
  std::vector<Vec3>& dv;  ///< scratch, one per particle
  std::vector<Vec3>& dx;  ///< scratch, one per particle
};

struct RegulariseStats {
  long events = 0;    ///< pairs corrected, or particles shifted
  double energy = 0;  ///< J: the change of the fluid's kinetic plus potential energy
};

/// Strategy that keeps particles apart or evenly spread, beside the pressure: collisions,
/// dynamic stabilisation, particle shifting (numerics.regularisation). Each runs at one point
/// of the step.
class Regulariser {
 public:
  enum class Stage {
    BeforeDensity,    ///< after the neighbour build at r*, before n* and the PPE
    AfterCorrection,  ///< after the pressure correction, on the new positions
  };
  virtual ~Regulariser() = default;
  virtual Stage stage() const = 0;
  virtual RegulariseStats apply(RegulariseContext& ctx) const = 0;
};

/// Applies dv and dx (dx: dt * dv when move_with_velocity) to the fluid, returning the change
/// of kinetic plus potential energy: sum_i m [ (|v_i + dv_i|^2 - |v_i|^2) / 2 - g . dx_i ].
double applyCorrection(RegulariseContext& ctx, bool move_with_velocity, bool change_velocity);

/// A pair model (collisions, dynamic stabilisation): for every fluid particle i,
///   dv_i = (sum over the neighbours j closer than `radius` of the pair's term) / divisor,
/// the term added by pair(i, j, r_ij, |r_ij|, du), which returns whether the pair counted; the
/// velocities change by dv and the positions by dt dv when any pair counted.
template <class Pair>
RegulariseStats correctClosePairs(RegulariseContext& ctx, double radius, double divisor, const Pair& pair) {
  const double r2max = radius * radius;
  const auto& x = ctx.parts.pos;
  long count = 0;
  const long nf = long(ctx.fluid.size());
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(ctx.fluid[f]);
    Vec3 du = Vec3::Zero();
    for (auto j : ctx.nl.of(i)) {
      const Vec3 r = x[j] - x[i];
      const double r2 = r.squaredNorm();
      if (r2 >= r2max || r2 <= 0) continue;
      if (pair(i, std::size_t(j), r, std::sqrt(r2), du)) ++count;
    }
    ctx.dv[i] = du / divisor;
  }
  RegulariseStats st;
  st.events = count;
  if (count > 0) st.energy = applyCorrection(ctx, true, true);
  return st;
}

/// The regularisers a scene asks for, in the order they run.
std::vector<std::unique_ptr<Regulariser>> makeRegularisers(const Scene& scene);

}  // namespace overmps
