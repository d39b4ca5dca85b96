#include "sim/Factory.hpp"

#include "geometry/ParticleGenerator.hpp"
#include "pressure/MixedSourcePpe.hpp"
#include "surface/AsymmetrySurfaceDetector.hpp"

namespace overmps {

Box levelBounds(const Scene& scene, double spacing) {
  const double pad = (scene.numerics.wall_layers + 1) * spacing;
  Box b = scene.tank;
  b.min.array() -= pad;
  b.max.array() += pad;
  return b;
}

std::unique_ptr<Level> makeLevel(const Scene& scene, double spacing, const std::optional<Box>& clip) {
  GeometrySpec g{scene.tank, scene.open_top, scene.obstacles, scene.fluid, spacing,
                 scene.numerics.wall_layers, clip};
  const auto& n = scene.numerics;
  auto ppe = std::make_unique<MixedSourcePpe>(n.gamma, n.compressibility, n.ppe_tolerance,
                                              n.ppe_max_iterations, n.ppe_coarse_cell,
                                              n.ppe_coarse_size);
  auto surface = std::make_unique<AsymmetrySurfaceDetector>(n.surface_threshold, n.surface_density_ratio);
  return std::make_unique<Level>(generateParticles(g), spacing,
                                 Level::Physics{scene.density, scene.viscosity, scene.gravity}, n,
                                 levelBounds(scene, spacing), std::move(ppe), std::move(surface));
}

}  // namespace overmps
