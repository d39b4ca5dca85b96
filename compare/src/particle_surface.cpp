#include "particle_surface.hpp"

#include <algorithm>
#include <cmath>

#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStaticPointLocator.h>

namespace overmps::compare {

namespace {

constexpr double kRadius = 2.0;         // kernel radius R over the spacing
constexpr double kCellsPerSpacing = 3;  // grid cells per spacing

double weight(double r2, double R2) {
  if (r2 >= R2) return 0;
  double q = 1 - r2 / R2;
  return q * q * q;
}

/// c0: the colour function's sum at a point of a full lattice of spacing 1.
double latticeSum() {
  const int n = static_cast<int>(std::ceil(kRadius));
  double s = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) s += weight(i * i + j * j + k * k, kRadius * kRadius);
  return s;
}

Box grown(const Box& b, double d) {
  Box g = b;
  for (int a = 0; a < 3; ++a) g.min[a] -= d, g.max[a] += d;
  return g;
}

/// p and its mirror images across the solids' faces within R of it: across the tank's walls
/// (every combination, for the edges and corners) and, with those, across the face of an
/// obstacle p lies outside of, within R, over the face's extent.
void withImages(const Vec3& p, double R, const Solids& s, std::vector<Vec3>& out) {
  out.assign(1, p);
  if (s.tank)
    for (int a = 0; a < 3; ++a) {
      const std::size_t n = out.size();
      for (double wall : {s.tank->min[a], s.tank->max[a]})
        if (std::abs(p[a] - wall) < R)
          for (std::size_t k = 0; k < n; ++k) {
            Vec3 q = out[k];
            q[a] = 2 * wall - q[a];
            out.push_back(q);
          }
    }
  for (const auto& o : s.obstacles)
    for (int a = 0; a < 3; ++a) {
      bool over = true;  // within the face's extent on the other axes
      for (int b = 0; b < 3; ++b)
        if (b != a) over = over && p[b] >= o.min[b] && p[b] <= o.max[b];
      double face;
      if (!over) continue;
      if (p[a] < o.min[a] && o.min[a] - p[a] < R)
        face = o.min[a];
      else if (p[a] > o.max[a] && p[a] - o.max[a] < R)
        face = o.max[a];
      else
        continue;
      const std::size_t n = out.size();  // p and its images in the tank's walls
      for (std::size_t k = 0; k < n; ++k) {
        Vec3 q = out[k];
        q[a] = 2 * face - q[a];
        out.push_back(q);
      }
    }
}

}  // namespace

vtkSmartPointer<vtkPolyData> particleSurface(const std::vector<Vec3>& fluid, double spacing, const Box& drawn,
                                             const Solids& solids) {
  Box bounds = drawn;
  if (solids.tank)  // the mirrored water outside the tank is not drawn
    for (int a = 0; a < 3; ++a)
      bounds.min[a] = std::max(bounds.min[a], solids.tank->min[a]),
      bounds.max[a] = std::min(bounds.max[a], solids.tank->max[a]);
  const double h = spacing / kCellsPerSpacing, R = kRadius * spacing, R2 = R * R;
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(2, static_cast<int>(std::ceil((bounds.max[a] - bounds.min[a]) / h)) + 1);
  vtkNew<vtkImageData> img;
  img->SetDimensions(n[0], n[1], n[2]);
  img->SetOrigin(bounds.min[0], bounds.min[1], bounds.min[2]);
  img->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> c;
  c->SetName("colour");
  c->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  c->FillValue(0.0);
  const double inv_c0 = 1.0 / latticeSum();
  auto splat = [&](const Vec3& p) {
    int lo[3], hi[3];
    bool out = false;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, static_cast<int>(std::ceil((p[a] - R - bounds.min[a]) / h)));
      hi[a] = std::min(n[a] - 1, static_cast<int>(std::floor((p[a] + R - bounds.min[a]) / h)));
      out = out || lo[a] > hi[a];
    }
    if (out) return;
    for (int k = lo[2]; k <= hi[2]; ++k) {
      const double dz = bounds.min[2] + k * h - p[2];
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const double dy = bounds.min[1] + j * h - p[1];
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const double dx = bounds.min[0] + i * h - p[0];
          const double w = weight(dx * dx + dy * dy + dz * dz, R2);
          if (w == 0) continue;
          const vtkIdType id = i + static_cast<vtkIdType>(n[0]) * (j + static_cast<vtkIdType>(n[1]) * k);
          c->SetValue(id, c->GetValue(id) + w * inv_c0);
        }
      }
    }
  };
  std::vector<Vec3> images;
  for (const auto& particle : fluid) {
    withImages(particle, R, solids, images);
    for (const auto& p : images) splat(p);
  }
  img->GetPointData()->SetScalars(c);
  vtkNew<vtkFlyingEdges3D> fe;
  fe->SetInputData(img);
  fe->SetValue(0, 0.5);
  fe->ComputeNormalsOff();
  fe->ComputeGradientsOff();
  fe->ComputeScalarsOff();
  fe->Update();
  vtkSmartPointer<vtkPolyData> pd = fe->GetOutput();
  return pd;
}

namespace {

/// Distances from the counted vertices of surface `from` to surface `to`.
std::vector<double> vertexDistances(vtkPolyData* from, const ParticleSurfaceInput& own, const SurfaceDistance* to,
                                    const Box& keep, const Solids& solids) {
  std::vector<double> d;
  if (!to || own.free_surface.empty() || from->GetNumberOfPoints() == 0) return d;
  vtkNew<vtkPoints> fs;
  for (const auto& p : own.free_surface) fs->InsertNextPoint(p[0], p[1], p[2]);
  vtkNew<vtkPolyData> fsd;
  fsd->SetPoints(fs);
  vtkNew<vtkStaticPointLocator> loc;
  loc->SetDataSet(fsd);
  loc->BuildLocator();
  const double near2 = std::pow(1.5 * own.spacing, 2);
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i) {
    double x[3];
    from->GetPoint(i, x);
    const Vec3 v{x[0], x[1], x[2]};
    if (!keep.contains(v) ||
        std::any_of(solids.obstacles.begin(), solids.obstacles.end(), [&](const Box& o) { return o.contains(v); }))
      continue;  // the mirrored water inside an obstacle is not a surface
    double q[3];
    fs->GetPoint(loc->FindClosestPoint(x), q);
    if ((x[0] - q[0]) * (x[0] - q[0]) + (x[1] - q[1]) * (x[1] - q[1]) + (x[2] - q[2]) * (x[2] - q[2]) > near2) continue;
    d.push_back(to->distance(v));
  }
  return d;
}

}  // namespace

SurfaceGap surfaceGap(const ParticleSurfaceInput& a, const ParticleSurfaceInput& b, const Box& keep,
                      const Solids& solids) {
  auto draw = [&](const ParticleSurfaceInput& s) {
    return particleSurface(s.fluid, s.spacing, grown(keep, 3 * kRadius * s.spacing), solids);
  };
  auto sa = draw(a), sb = draw(b);
  std::unique_ptr<SurfaceDistance> da, db;
  if (sa->GetNumberOfCells() > 0) da = std::make_unique<SurfaceDistance>(sa);
  if (sb->GetNumberOfCells() > 0) db = std::make_unique<SurfaceDistance>(sb);
  auto ab = vertexDistances(sa, a, db.get(), keep, solids), ba = vertexDistances(sb, b, da.get(), keep, solids);
  SurfaceGap g;
  g.a_to_b = distanceStats(ab);
  g.b_to_a = distanceStats(ba);
  ab.insert(ab.end(), ba.begin(), ba.end());
  g.both = distanceStats(std::move(ab));
  return g;
}

}  // namespace overmps::compare
