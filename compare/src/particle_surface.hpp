#pragma once
// The free surface of a set of MPS particles as a surface, and the distance between the free
// surfaces of two runs (the fine level of an overlapping run against the uniform fine run,
// issue 13), measured without a third surface in between.
#include <optional>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "box.hpp"
#include "surface_distance.hpp"

namespace overmps::compare {

/// The solids a surface is drawn against: the tank (water inside it) and the obstacles.
struct Solids {
  std::optional<Box> tank;
  std::vector<Box> obstacles;
};

/// The isosurface c(x) = 1/2 of the colour function of fluid particles of spacing l,
///   c(x) = (1 / c0) sum_j w(|x - x_j|),  w(r) = (1 - r^2 / R^2)^3 for r < R = 2 l, else 0,
/// where c0 = sum_k w(|k| l) over the points k of a cubic lattice of spacing l (so c = 1 at a
/// lattice point inside the water). The sum also runs over the mirror images of the particles
/// within R of a tank wall or an obstacle's face, so that c stays 1 at a wetted wall and the
/// surface is the water's free surface only. Sampled on a grid of cell l / 3 over `drawn` (and
/// within the tank) and
/// contoured by vtkFlyingEdges3D. For a flat lattice surface c = 1/2 lies half a spacing above
/// the last layer's centres, the water's edge, by the symmetry of the lattice sum: runs of
/// different spacings are drawn at the same surface.
vtkSmartPointer<vtkPolyData> particleSurface(const std::vector<Vec3>& fluid, double spacing, const Box& drawn,
                                             const Solids& solids = {});

/// One run's side of a surface comparison: its fluid particles (one level, one spacing) and
/// which of them are on the free surface.
struct ParticleSurfaceInput {
  std::vector<Vec3> fluid;
  std::vector<Vec3> free_surface;
  double spacing = 0;
};

/// The distance between the free surfaces of two particle runs a and b inside `keep`:
/// each run's surface is particleSurface(), drawn over `keep` grown by 3 of its kernel radii;
/// a vertex of it counts when it lies inside `keep` and within 1.5 spacings of one of the run's
/// own free-surface particles (where the water is cut, e.g. at a region's face, c also falls
/// to 1/2); its distance is that to the nearest triangle of the other run's surface.
struct SurfaceGap {
  DistanceStats a_to_b, b_to_a;
  DistanceStats both;  ///< the two sets of distances together
};
SurfaceGap surfaceGap(const ParticleSurfaceInput& a, const ParticleSurfaceInput& b, const Box& keep,
                      const Solids& solids = {});

}  // namespace overmps::compare
