#pragma once
// Water-depth maps h(x, y) on a regular grid of square cells, from particles and from a VOF
// isosurface, and their difference.
#include <vector>

#include <vtkPolyData.h>

#include "box.hpp"

namespace overmps::compare {

/// Cells tile [x0, x1] x [y0, y1] exactly: nx = round((x1 - x0) / cell) columns of width
/// dx = (x1 - x0) / nx (so about `cell`; 3.22 m at 0.04 gives 81 columns of 0.03975 m), and
/// likewise in y. No partial cells at the walls.
struct DepthGrid {
  double x0 = 0, y0 = 0, x1 = 3.22, y1 = 1.0, cell = 0.04;
  int nx() const;
  int ny() const;
  double dx() const { return (x1 - x0) / nx(); }
  double dy() const { return (y1 - y0) / ny(); }
  double area(int i, int j) const { return dx() * dy(); }
  double xc(int i) const { return x0 + (i + 0.5) * dx(); }
  double yc(int j) const { return y0 + (j + 0.5) * dy(); }
};

struct DepthMap {
  DepthGrid grid;
  std::vector<double> h;  ///< index i + nx * j; NaN where undefined
  double& at(int i, int j) { return h[static_cast<std::size_t>(i + grid.nx() * j)]; }
  double at(int i, int j) const { return h[static_cast<std::size_t>(i + grid.nx() * j)]; }
};

/// Particle depth: each particle stands for a cube of edge s_p (its level's spacing) and puts
/// its volume s_p^3 onto the cells its square footprint [x +- s_p/2] x [y +- s_p/2] overlaps,
/// in proportion to the overlap area: h(cell) = sum_p s_p^3 * A(footprint_p and cell) / s_p^2
/// / area(cell). (Area weighting avoids the aliasing of plain counting when the cell is close
/// to the spacing.) Footprint parts outside the grid are dropped.
DepthMap depthFromParticles(const DepthGrid& g, const std::vector<Vec3>& pos, const std::vector<double>& spacing);

/// Isosurface depth: per cell, `sub` x `sub` vertical lines; along each, the crossings z_1 <
/// ... < z_m with the (triangulated) surface split the line into wet and dry parts, the top
/// (above every crossing) being dry: wet = [z_{m-1}, z_m], [z_{m-3}, z_{m-2}], ... and, when m
/// is odd, [floor, z_1]. floor = 0, or the top of an obstacle whose x-y footprint holds the
/// line; wet parts below the floor are cut. h(cell) = mean over the lines of the wet length.
DepthMap depthFromSurface(const DepthGrid& g, vtkPolyData* surface, const std::vector<Box>& obstacles, int sub = 4);

/// a - b cell by cell (NaN where either is NaN); grids must be equal.
DepthMap difference(const DepthMap& a, const DepthMap& b);

/// mean over the finite cells of |h|, and the max; count of finite cells.
struct DepthDiffStats {
  double mean_abs = 0, max_abs = 0;
  std::size_t cells = 0;
};
DepthDiffStats diffStats(const DepthMap& d);

/// Water volume of a depth map: sum h * area over finite cells.
double volume(const DepthMap& m);

}  // namespace overmps::compare
