#include "surface/AsymmetrySurfaceDetector.hpp"

#include "operators/Operators.hpp"

namespace overmps {

void AsymmetrySurfaceDetector::detect(Particles& parts, const NeighborList& nl, const LevelConstants& c,
                                      const std::vector<std::uint8_t>& rows) const {
  const double alpha = threshold_ * c.f0;
  const double nmin = density_ratio_ * c.n0;
  const std::size_t n = parts.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!rows[i]) continue;
    const bool sparse = parts.n[i] < nmin;
    parts.surface[i] = sparse || ops::asymmetry(parts.pos, nl, c, i).norm() > alpha;
  }
}

}  // namespace overmps
