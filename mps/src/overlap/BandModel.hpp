#pragma once
#include <memory>

#include "level/StepHooks.hpp"
#include "overlap/ImaginaryCells.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// What the fine level does with its particles in the imaginary cells: a strategy of the
/// fine level's step (StepHooks), chosen by overlap.band (makeBand).
class BandModel : public StepHooks {
 public:
  explicit BandModel(const ImaginaryCells& cells) : cells_(cells) {}
  /// Free surface in the imaginary cells: a particle there is on the surface when its cell is
  /// not covered by coarse fluid (chi <= chi_0); (10)-(11) would call every particle there a
  /// surface particle, its neighbourhood being cut by the face.
  void afterSurface(Level& level) override;

 protected:
  const ImaginaryCells& cells_;
};

/// overlap.band: "buffer" (BufferBand) or "paper" (PaperBand).
std::unique_ptr<BandModel> makeBand(const Scene& scene, const ImaginaryCells& cells);

}  // namespace overmps
