#pragma once
// Distance from points (the MPS free-surface particles) to a surface (the VOF alpha = 0.5
// isosurface, a vtkPolyData).
#include <filesystem>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>

#include "box.hpp"

namespace overmps::compare {

/// Reads a surface: legacy VTK (.vtk, polydata as OpenFOAM writes it) or XML (.vtp), and
/// triangulates it. Throws InputError if unreadable or without cells.
vtkSmartPointer<vtkPolyData> readSurface(const std::filesystem::path& file);

/// Unsigned distance to the closest point of any cell of the surface (vtkStaticCellLocator).
class SurfaceDistance {
 public:
  explicit SurfaceDistance(vtkSmartPointer<vtkPolyData> surface);
  double distance(const Vec3& p) const;

 private:
  vtkSmartPointer<vtkPolyData> surface_;
  vtkSmartPointer<vtkStaticCellLocator> locator_;
};

/// Summary of a set of distances d_1..d_n:
///  mean = (1/n) sum d_i;  max = max d_i;
///  p95 = the 95th percentile with linear interpolation between order statistics:
///        sorted d_(0..n-1), position q = 0.95 (n - 1), p95 = d_floor(q) + frac(q) (d_ceil(q) - d_floor(q))
/// All zero with count = 0 for an empty set.
struct DistanceStats {
  std::size_t count = 0;
  double mean = 0, p95 = 0, max = 0;
};
DistanceStats distanceStats(std::vector<double> d);

}  // namespace overmps::compare
