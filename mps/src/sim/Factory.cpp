#include "sim/Factory.hpp"

#include <cmath>

#include "geometry/ParticleGenerator.hpp"
#include "pressure/LaplacianPpe.hpp"
#include "regularisation/Regulariser.hpp"
#include "surface/AsymmetrySurfaceDetector.hpp"
#include "viscosity/ApproachViscosity.hpp"
#include "viscosity/ClosingViscosity.hpp"
#include "viscosity/ResidualViscosity.hpp"

namespace overmps {

Box levelBounds(const Scene& scene, double spacing) {
  const double pad = (scene.numerics.wall_layers + 1) * spacing;
  Box b = scene.tank;
  b.min.array() -= pad;
  b.max.array() += pad;
  return b;
}

std::unique_ptr<Level> makeLevel(const Scene& scene, double spacing, const std::optional<Box>& clip,
                                 const std::vector<Box>* fluid) {
  GeometrySpec g{scene.tank,
                 scene.open_top,
                 scene.obstacles,
                 fluid ? *fluid : scene.fluid,
                 spacing,
                 scene.numerics.wall_layers,
                 clip,
                 scene.numerics.obstacle_walls == ObstacleWalls::Faces};
  const auto& n = scene.numerics;
  Level::Methods m;
  m.pressure = std::make_unique<LaplacianPpe>(n.compressibility, n.ppe_tolerance, n.ppe_max_iterations,
                                              n.ppe_coarse_cell, n.ppe_coarse_size);
  m.surface = std::make_unique<AsymmetrySurfaceDetector>(n.surface_threshold, n.surface_density_ratio);
  m.source = makeSourceTerm(n.source, n.gamma);
  m.wall = makeWallPressure(n.wall_pressure, scene.tank, scene.open_top, scene.obstacles);
  m.gradient = std::make_unique<PressureGradient>(
      n.gradient, n.gradient_correction, n.gradient_correction_threshold, m.wall->inGradient(),
      scene.density * scene.gravity, n.free_surface == FreeSurface::SpacePotential, n.gradient_reference_ramp,
      n.gradient_density_floor, n.gradient_correction_fallback_floor);
  m.regularisers = makeRegularisers(scene);
  const double nuA = n.artificial_viscosity * spacing * std::sqrt(scene.gravity.norm() * spacing);
  if (n.artificial_viscosity_form == ViscosityForm::Residual && nuA > 0)
    m.viscosity =
        std::make_unique<ResidualViscosity>(nuA, n.artificial_viscosity_at_walls, n.artificial_viscosity_wall_slip);
  if (n.artificial_viscosity_form == ViscosityForm::Approach && nuA > 0)
    m.viscosity = std::make_unique<ApproachViscosity>(nuA, n.artificial_viscosity_at_walls);
  if (n.artificial_viscosity_form == ViscosityForm::Closing && nuA > 0)
    m.viscosity =
        std::make_unique<ClosingViscosity>(nuA, n.artificial_viscosity_at_walls, n.artificial_viscosity_wall_slip);
  // A clipped level's cells cover its clip box (a spacing more), not the whole tank: each
  // neighbour build visits every cell (bins, seeds), and the region is a fraction of the tank.
  // Particles outside fall into the boundary cells, which reach to infinity (CellList).
  Box bounds = levelBounds(scene, spacing);
  if (clip) {
    bounds.min = bounds.min.cwiseMax(clip->min - Vec3::Constant(spacing));
    bounds.max = bounds.max.cwiseMin(clip->max + Vec3::Constant(spacing));
  }
  return std::make_unique<Level>(generateParticles(g), spacing,
                                 Level::Physics{scene.density, scene.viscosity, scene.gravity}, n, bounds,
                                 std::move(m));
}

std::unique_ptr<OverlapStepper> makeOverlap(const Scene& scene, const Level& coarse) {
  Box clip = scene.overlap->region;
  const double pad = scene.numerics.wall_layers * scene.overlap->spacing;
  clip.min.array() -= pad;
  clip.max.array() += pad;
  const auto fluid =
      scene.overlap->fill == OverlapFill::Coarse ? latticeCells(scene.fluid, scene.tank, scene.spacing) : scene.fluid;
  return std::make_unique<OverlapStepper>(scene, coarse, makeLevel(scene, scene.overlap->spacing, clip, &fluid));
}

}  // namespace overmps
