#include "wall/WallPressure.hpp"

#include <algorithm>
#include <stdexcept>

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

void DummyLayerWall::assign(Particles& parts, const NeighborList&, const LevelConstants&,
                            const std::vector<std::uint8_t>&, double density, const Vec3& gravity) const {
  // Without the hydrostatic part the bottom fluid layer, which sees the first dummy layer,
  // lacks support and sinks to the floor.
  dummiesFromWalls(parts, density, gravity, [&](std::size_t w, double hydrostatic) {
    return parts.p[w] > 0 ? std::max(0.0, hydrostatic) : 0.0;
  });
}

void NeumannWall::assign(Particles& parts, const NeighborList& nl, const LevelConstants& c,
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

void PushingWall::assign(Particles& parts, const NeighborList&, const LevelConstants&,
                         const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const {
  dummiesFromWalls(parts, density, gravity,
                   [&](std::size_t w, double hydrostatic) { return w < wet.size() && wet[w] ? hydrostatic : 0.0; });
}

std::unique_ptr<WallPressure> makeWallPressure(WallModel model) {
  switch (model) {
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
