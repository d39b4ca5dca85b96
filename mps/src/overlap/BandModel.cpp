#include "overlap/BandModel.hpp"

#include "overlap/BufferBand.hpp"
#include "overlap/PaperBand.hpp"

namespace overmps {

void BandModel::afterSurface(Level& level) {
  auto& p = level.particles();
  const auto& active = level.active();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.kind[i] == Kind::Dummy) continue;
    const auto c = cells_.cellOf(p.pos[i]);
    if (c >= 0) p.surface[i] = !cells_.covered(std::size_t(c));
  }
}

std::unique_ptr<BandModel> makeBand(const Scene& scene, const ImaginaryCells& cells) {
  const auto& o = *scene.overlap;
  if (o.band == Band::Paper)
    return std::make_unique<PaperBand>(cells, o.gradient == BandGradient::Difference,
                                       o.virtual_neighbour == VirtualNeighbour::Centroid);
  return std::make_unique<BufferBand>(cells, scene.density * scene.gravity.norm() * o.band_pressure_shift);
}

}  // namespace overmps
