#include "wall/WallPressure.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wall/ObstacleFace.hpp"

namespace overmps {
namespace {

/// Every dummy particle d gets fromWall(w, p_w + rho g.(r_d - r_w)) of its wall particle w, or
/// 0 without one.
template <class FromWall>
void dummiesFromWalls(Particles& parts, double density, const Vec3& gravity, const FromWall& fromWall) {
  const Vec3 rg = density * gravity;
  const std::size_t n = parts.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Dummy) continue;
    const auto w = parts.wall_ref[i];
    parts.p[i] = w >= 0 ? fromWall(std::size_t(w), parts.p[w] + rg.dot(parts.pos[i] - parts.pos[w])) : 0.0;
  }
}

}  // namespace

void DummyLayerWall::assign(Particles& parts, const NeighborList&, const CellList&, const LevelConstants&,
                            const std::vector<std::uint8_t>&, double density, const Vec3& gravity) const {
  // Without the hydrostatic part the bottom fluid layer, which sees the first dummy layer,
  // lacks support and sinks to the floor.
  dummiesFromWalls(parts, density, gravity, [&](std::size_t w, double hydrostatic) {
    return parts.p[w] > 0 ? std::max(0.0, hydrostatic) : 0.0;
  });
}

void NeumannWall::assign(Particles& parts, const NeighborList& nl, const CellList&, const LevelConstants& c,
                         const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const {
  const Vec3 rg = density * gravity;
  const std::size_t n = parts.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Wall) continue;
    double sw = 0, swp = 0;
    if (i < wet.size() && wet[i])
      for (auto j : nl.of(i)) {
        if (parts.kind[j] != Kind::Fluid) continue;
        const double w = c.w_n((parts.pos[j] - parts.pos[i]).norm());
        sw += w;
        swp += w * (parts.p[j] + rg.dot(parts.pos[i] - parts.pos[j]));
      }
    parts.p[i] = sw > 0 ? swp / sw : 0.0;
  }
  dummiesFromWalls(parts, density, gravity,
                   [&](std::size_t w, double hydrostatic) { return parts.p[w] != 0.0 ? hydrostatic : 0.0; });
}

void PushingWall::assign(Particles& parts, const NeighborList&, const CellList&, const LevelConstants&,
                         const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const {
  dummiesFromWalls(parts, density, gravity,
                   [&](std::size_t w, double hydrostatic) { return w < wet.size() && wet[w] ? hydrostatic : 0.0; });
}

Vec3 ExtrapolatedWall::ghost(const Vec3& x) const {
  Vec3 g = x;
  bool beyond = false;
  for (int a = 0; a < 3; ++a) {
    if (x[a] < tank_.min[a]) g[a] = 2 * tank_.min[a] - x[a], beyond = true;
    if (x[a] > tank_.max[a] && !(a == 2 && open_top_)) g[a] = 2 * tank_.max[a] - x[a], beyond = true;
  }
  if (beyond) return g;
  for (const auto& o : obstacles_) {
    if (!o.contains(x)) continue;
    const ObstacleFace face = nearestFreeFace(o, tank_, x);
    if (face.axis >= 0) g[face.axis] = 2 * face.at - x[face.axis];
    return g;
  }
  return g;
}

void ExtrapolatedWall::assign(Particles& parts, const NeighborList& nl, const CellList& cells, const LevelConstants& c,
                              const std::vector<std::uint8_t>&, double density, const Vec3& gravity) const {
  const Vec3 rg = density * gravity;
  const std::size_t n = parts.size();
  // The solids some fluid particle sees (a benign race: every writer stores 1).
  std::vector<std::uint8_t> seen(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Fluid || nl.start.size() <= i + 1) continue;
    for (auto j : nl.of(i))
      if (parts.kind[j] != Kind::Fluid) seen[j] = 1;
  }
  const double re = c.w_n.re;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t j = 0; j < n; ++j) {
    if (parts.kind[j] == Kind::Fluid) continue;
    if (!seen[j]) {
      parts.p[j] = 0.0;
      continue;
    }
    const Vec3 g = ghost(parts.pos[j]);
    // A linear fit a + b.(r - g) of the carried values, weighted W (first-order consistent,
    // English et al. 2022); Shepard's a where the fluid around g is too thin to fit a slope.
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    cells.forEachWithin(parts.pos, g, re, [&](std::int32_t f) {
      if (parts.kind[f] != Kind::Fluid) return;
      const Vec3 r = parts.pos[f] - g;
      const double w = c.w_n(r.norm());
      const Eigen::Vector4d e(1.0, r.x(), r.y(), r.z());
      m.noalias() += w * e * e.transpose();
      rhs += w * (parts.p[f] + rg.dot(parts.pos[j] - parts.pos[f])) * e;
    });
    double pj = 0.0;
    if (m(0, 0) > 0) {
      pj = rhs(0) / m(0, 0);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.bottomRightCorner<3, 3>() / m(0, 0));
      if (eig.eigenvalues().minCoeff() > 0.05 * c.l0 * c.l0) pj = m.ldlt().solve(rhs)(0);
    }
    parts.p[j] = std::max(0.0, pj);
  }
}

std::unique_ptr<WallPressure> makeWallPressure(WallModel model, const Box& tank, bool open_top,
                                               const std::vector<Box>& obstacles) {
  switch (model) {
    case WallModel::Extrapolated:
      return std::make_unique<ExtrapolatedWall>(tank, open_top, obstacles);
    case WallModel::Pushing:
      return std::make_unique<PushingWall>();
    case WallModel::Neumann:
      return std::make_unique<NeumannWall>();
    case WallModel::Ppe:
      break;
  }
  return std::make_unique<DummyLayerWall>();
}

}  // namespace overmps
