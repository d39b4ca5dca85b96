#include "probes/ProbeSampler.hpp"

#include <algorithm>
#include <cmath>

namespace overmps {

ProbeSampler::ProbeSampler(const Scene& scene)
    : pressure_(scene.pressure_probes),
      height_(scene.height_probes),
      radius_(scene.numerics.probe_radius),
      width_(scene.numerics.height_gauge_width) {
  if (scene.overlap) fine_region_ = scene.overlap->region;
}

std::vector<std::string> ProbeSampler::names() const {
  std::vector<std::string> n;
  for (const auto& p : pressure_) n.push_back(p.name);
  for (const auto& h : height_) n.push_back(h.name);
  return n;
}

double ProbeSampler::pressureAt(const Level& level, const Vec3& x) const {
  const auto& parts = level.particles();
  const double r = std::min(radius_ * level.spacing(), level.cells().cutoff());
  const Kernel w{r};
  double sw = 0, swp = 0;
  level.cells().forEachWithin(parts.pos, x, r, [&](std::int32_t j) {
    if (parts.kind[j] == Kind::Dummy) return;
    const double wj = w((parts.pos[j] - x).norm());
    sw += wj;
    swp += wj * parts.p[j];
  });
  return sw > 0 ? swp / sw : 0.0;
}

double ProbeSampler::heightAt(const Level& level, double x, double y, double zmin, double zmax) const {
  const auto& parts = level.particles();
  const double l0 = level.spacing();
  const double b = width_ * l0;
  double h = 0;
  for (std::size_t j = 0; j < parts.size(); ++j) {
    if (parts.kind[j] != Kind::Fluid || parts.pos[j].z() < zmin || parts.pos[j].z() >= zmax) continue;
    const double tx = 1.0 - std::abs(parts.pos[j].x() - x) / b;
    if (tx <= 0) continue;
    const double ty = 1.0 - std::abs(parts.pos[j].y() - y) / b;
    if (ty <= 0) continue;
    h += tx * ty;
  }
  return h * (l0 / (width_ * width_));
}

void ProbeSampler::sample(const std::vector<const Level*>& levels, std::vector<double>& out) const {
  out.clear();
  // levels[0] is the coarse level; levels[1], if any, the fine level of the overlap region.
  auto pick = [&](const Vec3& x) -> const Level& {
    if (levels.size() > 1 && fine_region_ && fine_region_->contains(x)) return *levels[1];
    return *levels[0];
  };
  for (const auto& p : pressure_) out.push_back(pressureAt(pick(p.position), p.position));
  for (const auto& h : height_) {
    // A gauge in the region's footprint: the fine level below the region's top, the coarse
    // level above it (the column is cut by the region's top face, if that is below the rim).
    if (levels.size() > 1 && fine_region_) {
      const auto& r = *fine_region_;
      if (h.x >= r.min.x() && h.x <= r.max.x() && h.y >= r.min.y() && h.y <= r.max.y()) {
        out.push_back(heightAt(*levels[1], h.x, h.y, -INFINITY, r.max.z()) +
                      heightAt(*levels[0], h.x, h.y, r.max.z(), INFINITY));
        continue;
      }
    }
    out.push_back(heightAt(*levels[0], h.x, h.y));
  }
}

}  // namespace overmps
