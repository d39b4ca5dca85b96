#include "overlap/Band.hpp"

#include "overlap/BufferBand.hpp"
#include "overlap/PaperBand.hpp"

namespace overmps {

void Band::afterSurface(Level& level) {
  auto& p = level.particles();
  const auto& active = level.active();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.kind[i] == Kind::Dummy) continue;
    const auto c = cells_.cellOf(p.pos[i]);
    if (c >= 0) p.surface[i] = !cells_.covered(std::size_t(c));
  }
}

std::unique_ptr<Band> makeBand(const Scene& scene, const ImaginaryCells& cells) {
  const auto& o = *scene.overlap;
  if (o.band == "paper") return std::make_unique<PaperBand>(cells, o.gradient == "difference", o.virtual_neighbour == "centroid");
  return std::make_unique<BufferBand>(cells, scene.density * scene.gravity.norm() * o.band_pressure_shift);
}

}  // namespace overmps
