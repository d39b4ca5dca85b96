#include "surface_distance.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <vtkGenericCell.h>
#include <vtkPolyDataReader.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include "input_error.hpp"

namespace overmps::compare {

vtkSmartPointer<vtkPolyData> readSurface(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "file not found");
  vtkSmartPointer<vtkPolyData> pd;
  if (file.extension() == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(file.c_str());
    r->Update();
    if (r->GetErrorCode() != 0) throw InputError(file, "cannot read as VTK XML polydata");
    pd = r->GetOutput();
  } else {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(file.c_str());
    r->ReadAllScalarsOn();
    r->Update();
    if (!r->IsFilePolyData()) throw InputError(file, "not a legacy VTK polydata file");
    pd = r->GetOutput();
  }
  if (!pd || pd->GetNumberOfCells() == 0) throw InputError(file, "surface has no cells");
  auto tf = vtkSmartPointer<vtkTriangleFilter>::New();
  tf->SetInputData(pd);
  tf->PassLinesOff();
  tf->PassVertsOff();
  tf->Update();
  vtkSmartPointer<vtkPolyData> out = tf->GetOutput();
  if (out->GetNumberOfCells() == 0) throw InputError(file, "surface has no polygons");
  return out;
}

SurfaceDistance::SurfaceDistance(vtkSmartPointer<vtkPolyData> surface) : surface_(surface) {
  locator_ = vtkSmartPointer<vtkStaticCellLocator>::New();
  locator_->SetDataSet(surface_);
  locator_->BuildLocator();
}

double SurfaceDistance::distance(const Vec3& p) const {
  double x[3] = {p[0], p[1], p[2]}, closest[3];
  vtkIdType cell;
  int sub;
  double d2;
  auto gc = vtkSmartPointer<vtkGenericCell>::New();
  locator_->FindClosestPoint(x, closest, gc, cell, sub, d2);
  return std::sqrt(d2);
}

DistanceStats distanceStats(std::vector<double> d) {
  DistanceStats s;
  s.count = d.size();
  if (d.empty()) return s;
  std::sort(d.begin(), d.end());
  s.mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
  s.max = d.back();
  double q = 0.95 * static_cast<double>(d.size() - 1);
  std::size_t lo = static_cast<std::size_t>(std::floor(q));
  std::size_t hi = std::min(lo + 1, d.size() - 1);
  s.p95 = d[lo] + (q - static_cast<double>(lo)) * (d[hi] - d[lo]);
  return s;
}

}  // namespace overmps::compare
