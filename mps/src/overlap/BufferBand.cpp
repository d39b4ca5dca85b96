#include "overlap/BufferBand.hpp"

namespace overmps {

/// A fluid particle that started the step at x^n = r* - dt u* in a covered cell k moves with
/// that cell's coarse velocity instead: u = u_k, r = x^n + dt u_k.
void BufferBand::afterNeighbors(Level& level, double dt) {
  auto& p = level.particles();
  moved_.assign(p.size(), -1);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const Vec3 start = p.pos[i] - dt * p.vel[i];
    const auto k = cells_.cellOf(start);
    if (k < 0 || !cells_.covered(std::size_t(k))) continue;
    p.vel[i] = cells_.uCell(std::size_t(k));
    p.pos[i] = start + dt * p.vel[i];
    moved_[i] = std::int32_t(k);
  }
}

void BufferBand::afterSurface(Level& level) {
  auto& p = level.particles();
  const auto& active = level.active();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.kind[i] == Kind::Dummy) continue;
    if (moved_[i] >= 0) {
      p.surface[i] = 0;  // a Dirichlet value of its own, not p = 0
      continue;
    }
    const auto c = cells_.cellOf(p.pos[i]);
    if (c >= 0) p.surface[i] = !cells_.covered(std::size_t(c));
  }
}

bool BufferBand::prescribedPressure(const Level& level, std::vector<std::uint8_t>& fixed, std::vector<double>& value) {
  const auto& p = level.particles();
  const auto& active = level.active();
  fixed.assign(p.size(), 0);
  value.assign(p.size(), 0.0);
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::Fluid && moved_[i] >= 0) {
      const auto k = std::size_t(moved_[i]);
      const double pc = cells_.pCell(k);
      value[i] = bandValue(pc + cells_.hydrostatic(pc, p.pos[i] - cells_.centre(k)));
      fixed[i] = 1;
      any = true;
    } else if (p.kind[i] == Kind::Wall && active[i] && cells_.nearTruncatedFace(p.pos[i])) {
      value[i] = bandValue(cells_.coarsePressureAt(p.pos[i]));
      fixed[i] = 1;
      any = true;
    }
  }
  return any;
}

}  // namespace overmps
