#include "wall/WallPressure.hpp"

#include <algorithm>
#include <stdexcept>

namespace overmps {

void DummyLayerWall::assign(Particles& parts, const NeighborList&, const LevelConstants&,
                            const std::vector<std::uint8_t>&, double density, const Vec3& gravity) const {
  // Without the hydrostatic part the bottom fluid layer, which sees the first dummy layer,
  // lacks support and sinks to the floor.
  const Vec3 rg = density * gravity;
  const std::size_t n = parts.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Dummy) continue;
    const auto w = parts.wall_ref[i];
    const double pw = w >= 0 ? parts.p[w] : 0.0;
    parts.p[i] = pw > 0 ? std::max(0.0, pw + rg.dot(parts.pos[i] - parts.pos[w])) : 0.0;
  }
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
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Dummy) continue;
    const auto w = parts.wall_ref[i];
    parts.p[i] = w >= 0 && parts.p[w] != 0.0 ? parts.p[w] + rg.dot(parts.pos[i] - parts.pos[w]) : 0.0;
  }
}

void PushingWall::assign(Particles& parts, const NeighborList&, const LevelConstants&,
                         const std::vector<std::uint8_t>& wet, double density, const Vec3& gravity) const {
  const Vec3 rg = density * gravity;
  const std::size_t n = parts.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (parts.kind[i] != Kind::Dummy) continue;
    const auto w = parts.wall_ref[i];
    const bool live = w >= 0 && std::size_t(w) < wet.size() && wet[w];
    parts.p[i] = live ? parts.p[w] + rg.dot(parts.pos[i] - parts.pos[w]) : 0.0;
  }
}

std::unique_ptr<WallPressure> makeWallPressure(WallModel model) {
  switch (model) {
    case WallModel::Pushing: return std::make_unique<PushingWall>();
    case WallModel::Neumann: return std::make_unique<NeumannWall>();
    case WallModel::Ppe: break;
  }
  return std::make_unique<DummyLayerWall>();
}

}  // namespace overmps
