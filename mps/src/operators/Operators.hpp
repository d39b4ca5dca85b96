#pragma once
// The particle interaction models of section 2 of the paper, for one particle i.
// Each takes the level's constants; sums run over the neighbour row of i (j != i).
#include <algorithm>
#include <cmath>
#include <vector>

#include "level/Particles.hpp"
#include "neighbors/NeighborList.hpp"
#include "operators/LevelConstants.hpp"

namespace overmps::ops {

/// Where the kernel value W(|r_j - r_i|) of the k-th pair of a row comes from: the kernel of
/// the distance, or a row of weights stored when the positions were the same (PairWeights in
/// Level: the sqrt and the division of (3) once per pair and step instead of once per use).
/// Both give the same bits: the stored value was computed by the same expression.
struct FromKernel {
  const Kernel& w;
  double operator()(std::size_t, double r2) const { return w(std::sqrt(r2)); }
};
struct Stored {
  const double* w;  ///< the row's weights, w[k] for the k-th neighbour
  double operator()(std::size_t k, double) const { return w[k]; }
};

/// Particle number density:  n_i = sum_j W(|r_j - r_i|).
inline double numberDensity(const std::vector<Vec3>& x, const NeighborList& nl, const Kernel& w, std::size_t i) {
  double n = 0;
  for (auto j : nl.of(i)) n += w((x[j] - x[i]).norm());
  return n;
}

/// Divergence, eq. (6):
///   <div V>_i = d/n0 sum_j (V_j - V_i).(r_j - r_i) / |r_j - r_i|^2 W(|r_j - r_i|).
template <class Weight>
double divergence(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const NeighborList& nl,
                  const LevelConstants& c, std::size_t i, const Weight& w) {
  double s = 0;
  const auto row = nl.of(i);
  for (std::size_t k = 0; k < row.size(); ++k) {
    const auto j = row[k];
    const Vec3 r = x[j] - x[i];
    const double r2 = r.squaredNorm();
    if (r2 <= 0) continue;
    s += (v[j] - v[i]).dot(r) / r2 * w(k, r2);
  }
  return LevelConstants::d / c.n0 * s;
}
inline double divergence(const std::vector<Vec3>& x, const std::vector<Vec3>& v, const NeighborList& nl,
                         const LevelConstants& c, std::size_t i) {
  return divergence(x, v, nl, c, i, FromKernel{c.w_n});
}

/// Laplacian of a vector field, eq. (7):
///   <lap phi>_i = 2d / (n0 lambda) sum_j (phi_j - phi_i) W(|r_j - r_i|).
inline Vec3 laplacian(const std::vector<Vec3>& x, const std::vector<Vec3>& phi, const NeighborList& nl,
                      const LevelConstants& c, std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) s += (phi[j] - phi[i]) * c.w_lap((x[j] - x[i]).norm());
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

/// Laplacian of a vector field, eq. (8), over the fluid neighbours only: the artificial
/// viscosity damps particle-scale noise inside the water and must not add wall friction.
inline Vec3 laplacianAmongFluid(const Particles& parts, const std::vector<Vec3>& phi, const NeighborList& nl,
                                const LevelConstants& c, std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i))
    if (parts.kind[j] == Kind::Fluid) s += (phi[j] - phi[i]) * c.w_lap((parts.pos[j] - parts.pos[i]).norm());
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

/// Laplacian of a scalar field, eq. (7).
inline double laplacian(const std::vector<Vec3>& x, const std::vector<double>& phi, const NeighborList& nl,
                        const LevelConstants& c, std::size_t i) {
  double s = 0;
  for (auto j : nl.of(i)) s += (phi[j] - phi[i]) * c.w_lap((x[j] - x[i]).norm());
  return 2.0 * LevelConstants::d / (c.n0_lap * c.lambda) * s;
}

/// Asymmetry vector of the neighbourhood, eq. (10):
///   F_i = d/n0 sum_j (r_j - r_i) / |r_j - r_i| W(|r_j - r_i|).
inline Vec3 asymmetry(const std::vector<Vec3>& x, const NeighborList& nl, const LevelConstants& c, std::size_t i) {
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = x[j] - x[i];
    const double d = r.norm();
    if (d <= 0) continue;
    s += r / d * c.w_n(d);
  }
  return LevelConstants::d / c.n0 * s;
}

}  // namespace overmps::ops
