// Surface distances between analytic surfaces, and depth maps.
#include <cmath>

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include "depth_map.hpp"
#include "particle_surface.hpp"
#include "surface_distance.hpp"
#include "test_fixtures.hpp"

using namespace overmps::compare;
using namespace overmps::compare::testing;

TEST(SurfaceDistance, ParallelPlanesPointOneApart) {
  TempDir d;
  writePlane(d / "plane.vtk", 0.5, 0.0, 3.22, 0.0, 1.0, 40);
  auto pd = readSurface(d / "plane.vtk");
  SurfaceDistance sd(pd);
  std::vector<double> dist;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 10; ++j) dist.push_back(sd.distance({0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.6}));
  auto st = distanceStats(dist);
  EXPECT_EQ(st.count, 300u);
  EXPECT_NEAR(st.mean, 0.1, 1e-9);
  EXPECT_NEAR(st.p95, 0.1, 1e-9);
  EXPECT_NEAR(st.max, 0.1, 1e-9);
}

TEST(SurfaceDistance, ConcentricSpheresVtp) {
  TempDir d;
  writeSphere(d / "s.vtp", {1, 0.5, 0.5}, 0.3, 48);
  SurfaceDistance sd(readSurface(d / "s.vtp"));
  std::vector<double> dist;
  const double pi = std::acos(-1.0);
  for (int k = 1; k < 12; ++k)
    for (int m = 0; m < 24; ++m) {
      double th = pi * (k + 0.37) / 12.5, ph = 2 * pi * (m + 0.21) / 24;
      double r = 0.4;
      dist.push_back(sd.distance(
          {1 + r * std::sin(th) * std::cos(ph), 0.5 + r * std::sin(th) * std::sin(ph), 0.5 + r * std::cos(th)}));
    }
  auto st = distanceStats(dist);
  // the polygonal sphere lies inside the true one by at most r (1 - cos(pi/48)) ~ 6.4e-4
  EXPECT_NEAR(st.mean, 0.1, 1e-3);
  EXPECT_NEAR(st.max, 0.1, 1e-3);
  EXPECT_GE(st.max, st.p95);
}

TEST(SurfaceDistance, PercentileInterpolates) {
  std::vector<double> d;
  for (int i = 0; i <= 100; ++i) d.push_back(i);  // 0..100
  auto st = distanceStats(d);
  EXPECT_DOUBLE_EQ(st.p95, 95.0);
  EXPECT_DOUBLE_EQ(st.mean, 50.0);
  EXPECT_DOUBLE_EQ(st.max, 100.0);
  EXPECT_EQ(distanceStats({}).count, 0u);
}

TEST(DepthMap, ParticlesGiveVolumePerArea) {
  DepthGrid g{.x0 = 0, .y0 = 0, .x1 = 1, .y1 = 1, .cell = 0.5};
  // a block of particles at spacing 0.05 filling x,y in [0,0.5], z in [0,0.2]: h = 0.2
  std::vector<Vec3> pos;
  std::vector<double> spc;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 4; ++k) {
        pos.push_back({0.025 + 0.05 * i, 0.025 + 0.05 * j, 0.025 + 0.05 * k});
        spc.push_back(0.05);
      }
  auto m = depthFromParticles(g, pos, spc);
  ASSERT_EQ(g.nx(), 2);
  EXPECT_NEAR(m.at(0, 0), 0.2, 1e-12);
  EXPECT_NEAR(m.at(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(volume(m), 0.05, 1e-12);
}

TEST(DepthMap, ParticleFootprintIsSharedByArea) {
  // one particle of spacing 0.1 centred on the corner of four 0.1 cells: a quarter each
  DepthGrid g{.x0 = 0, .y0 = 0, .x1 = 0.4, .y1 = 0.4, .cell = 0.1};
  auto m = depthFromParticles(g, {{0.2, 0.2, 0.05}}, {0.1});
  const double q = 0.1 * 0.1 * 0.1 / 4 / (0.1 * 0.1);
  EXPECT_NEAR(m.at(1, 1), q, 1e-12);
  EXPECT_NEAR(m.at(2, 2), q, 1e-12);
  EXPECT_NEAR(m.at(0, 0), 0.0, 1e-12);
  // a lattice of spacing 0.04 filling the tank footprint [0, 3.2] x [0, 1] one layer deep,
  // on the tank grid (81 x 25 cells of 0.03975 x 0.04): depth 0.04 except the last column,
  // which [3.2, 3.22] leaves partly empty
  DepthGrid t;
  EXPECT_EQ(t.nx(), 81);
  EXPECT_NEAR(t.dx(), 3.22 / 81, 1e-15);
  std::vector<Vec3> pos;
  std::vector<double> spc;
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 25; ++j) {
      pos.push_back({0.02 + 0.04 * i, 0.02 + 0.04 * j, 0.02});
      spc.push_back(0.04);
    }
  auto u = depthFromParticles(t, pos, spc);
  EXPECT_NEAR(u.at(0, 0), 0.04, 1e-12);
  EXPECT_NEAR(u.at(40, 10), 0.04, 1e-12);
  EXPECT_NEAR(u.at(80, 3), 0.04 * (3.2 - 80 * t.dx()) / t.dx(), 1e-12);
  EXPECT_NEAR(volume(u), 3.2 * 1.0 * 0.04, 1e-12);
}

TEST(DepthMap, SurfaceDepthPlaneObstacleAndDifference) {
  TempDir d;
  writePlane(d / "p.vtp", 0.3, -0.1, 3.4, -0.1, 1.1, 35);
  auto pd = readSurface(d / "p.vtp");
  DepthGrid g;  // tank footprint, 0.04 cells (last column partial)
  Box box{{0.6635, 0.295, 0}, {0.8245, 0.698, 0.161}};
  auto m = depthFromSurface(g, pd, {box});
  EXPECT_EQ(g.nx(), 81);
  // (VTK stores the points as float: 1e-6 tolerance)
  EXPECT_NEAR(m.at(0, 0), 0.3, 1e-6);  // one crossing: wet from the floor
  EXPECT_NEAR(m.at(80, 24), 0.3, 1e-6);
  int i = static_cast<int>(0.74 / g.dx()), j = static_cast<int>(0.5 / g.dy());
  EXPECT_NEAR(m.at(i, j), 0.3 - 0.161, 1e-6);  // over the box: from its top
  // legacy .vtk plane at 0.5 against a flat map of 0.45: mean |difference| = 0.05
  writePlane(d / "q.vtk", 0.5, -0.1, 3.4, -0.1, 1.1, 17);
  auto a = depthFromSurface(g, readSurface(d / "q.vtk"), {});
  EXPECT_NEAR(a.at(40, 12), 0.5, 1e-6);
  DepthMap flat = a;
  for (auto& h : flat.h) h = 0.45;
  auto diff = difference(a, flat);
  auto ds = diffStats(diff);
  EXPECT_NEAR(ds.mean_abs, 0.05, 1e-6);
  EXPECT_EQ(ds.cells, 81u * 25u);
}

TEST(DepthMap, TwoLayersAreOneWetLayer) {
  TempDir d;
  // one polydata holding two planes z = 0.3 and z = 0.5: two crossings, the floor is dry,
  // the wet layer is [0.3, 0.5]
  writePlane(d / "a.vtk", 0.3, 0, 1, 0, 1, 4);
  writePlane(d / "b.vtk", 0.5, 0, 1, 0, 1, 4);
  auto pa = readSurface(d / "a.vtk"), pb = readSurface(d / "b.vtk");
  vtkNew<vtkPolyData> both;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (vtkPolyData* p : {pa.Get(), pb.Get()}) {
    vtkIdType off = pts->GetNumberOfPoints();
    for (vtkIdType k = 0; k < p->GetNumberOfPoints(); ++k) pts->InsertNextPoint(p->GetPoint(k));
    for (vtkIdType c = 0; c < p->GetNumberOfCells(); ++c) {
      auto* cell = p->GetCell(c);
      vtkIdType ids[3] = {cell->GetPointId(0) + off, cell->GetPointId(1) + off, cell->GetPointId(2) + off};
      cells->InsertNextCell(3, ids);
    }
  }
  both->SetPoints(pts);
  both->SetPolys(cells);
  DepthGrid g{.x0 = 0, .y0 = 0, .x1 = 1, .y1 = 1, .cell = 0.25};
  auto m = depthFromSurface(g, both, {});
  EXPECT_NEAR(m.at(1, 2), 0.2, 1e-6);
}

namespace {

/// A block of particles on the lattice of spacing l filling [x0, x1] x [y0, y1] x [0, top],
/// raised by `lift`; its top layer is the free surface.
ParticleSurfaceInput block(double l, double x0, double x1, double y0, double y1, double top, double lift = 0) {
  ParticleSurfaceInput s;
  s.spacing = l;
  const int nx = static_cast<int>(std::lround((x1 - x0) / l)), ny = static_cast<int>(std::lround((y1 - y0) / l)),
            nz = static_cast<int>(std::lround(top / l));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        Vec3 p{x0 + (i + 0.5) * l, y0 + (j + 0.5) * l, (k + 0.5) * l + lift};
        s.fluid.push_back(p);
        if (k == nz - 1) s.free_surface.push_back(p);
      }
  return s;
}

}  // namespace

TEST(ParticleSurface, LiesAtTheWatersEdgeAtEverySpacing) {
  // the top layer's centres at 0.2 - l/2: the surface at 0.2 whatever l
  for (double l : {0.02, 0.04}) {
    auto s = block(l, 0, 0.4, 0, 0.4, 0.2);
    auto pd = particleSurface(s.fluid, l, {{-0.1, -0.1, -0.1}, {0.5, 0.5, 0.4}});
    ASSERT_GT(pd->GetNumberOfPoints(), 0);
    int top = 0;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
      double x[3];
      pd->GetPoint(i, x);
      if (x[0] < 0.1 || x[0] > 0.3 || x[1] < 0.1 || x[1] > 0.3 || x[2] < 0.1) continue;
      ++top;
      EXPECT_NEAR(x[2], 0.2, 0.05 * l) << "l = " << l;
    }
    EXPECT_GT(top, 100);
    // drawn against the tank the block fills, a wetted wall or floor is no surface: every
    // vertex is the top's
    const Solids tank{Box{{0, 0, 0}, {0.4, 0.4, 1.0}}, {}};
    auto walled = particleSurface(s.fluid, l, {{-0.1, -0.1, -0.1}, {0.5, 0.5, 0.4}}, tank);
    ASSERT_GT(walled->GetNumberOfPoints(), 0);
    double zmin = 1, zmax = 0;
    for (vtkIdType i = 0; i < walled->GetNumberOfPoints(); ++i) {
      double x[3];
      walled->GetPoint(i, x);
      zmin = std::min(zmin, x[2]), zmax = std::max(zmax, x[2]);
    }
    EXPECT_NEAR(zmin, 0.2, 0.05 * l) << "l = " << l;
    EXPECT_NEAR(zmax, 0.2, 0.05 * l) << "l = " << l;
    // water against an obstacle's face (x = 0.3, the obstacle taller than the water): the face
    // is no surface either, outside the obstacle
    auto part = block(l, 0, 0.3, 0, 0.4, 0.2);
    const Solids box{Box{{0, 0, 0}, {0.4, 0.4, 1.0}}, {Box{{0.3, 0, 0}, {0.4, 0.4, 0.5}}}};
    auto beside = particleSurface(part.fluid, l, {{-0.1, -0.1, -0.1}, {0.5, 0.5, 0.4}}, box);
    int outside = 0;
    for (vtkIdType i = 0; i < beside->GetNumberOfPoints(); ++i) {
      double x[3];
      beside->GetPoint(i, x);
      if (x[0] > 0.3 + 1e-9) continue;
      ++outside;
      EXPECT_NEAR(x[2], 0.2, 0.05 * l) << "l = " << l << " at x = " << x[0];
    }
    EXPECT_GT(outside, 100);
  }
}

TEST(ParticleSurface, GapBetweenTwoRunsIsTheirSurfacesDistance) {
  const Box keep{{0.1, 0.1, 0.0}, {0.3, 0.3, 0.4}};
  auto a = block(0.02, 0, 0.4, 0, 0.4, 0.2);
  // the same water: no gap
  auto same = surfaceGap(a, a, keep);
  EXPECT_GT(same.both.count, 100u);
  EXPECT_NEAR(same.both.max, 0.0, 1e-6);
  // raised by 0.3 l: the gap is 0.006 m both ways; the sides and the floor, where the colour
  // function also falls to 1/2, are not free surface and are not counted
  auto b = block(0.02, 0, 0.4, 0, 0.4, 0.2, 0.006);
  auto g = surfaceGap(a, b, keep);
  EXPECT_GT(g.a_to_b.count, 100u);
  EXPECT_GT(g.b_to_a.count, 100u);
  EXPECT_NEAR(g.a_to_b.mean, 0.006, 3e-4);
  EXPECT_NEAR(g.b_to_a.mean, 0.006, 3e-4);
  EXPECT_NEAR(g.both.max, 0.006, 6e-4);
  // a coarser run of the same water is drawn at the same surface: within a tenth of the fine
  // spacing, where the particles' own surfaces lie 0.01 m apart
  auto c = block(0.04, 0, 0.4, 0, 0.4, 0.2);
  auto gc = surfaceGap(a, c, keep);
  EXPECT_GT(gc.both.count, 100u);
  EXPECT_LT(gc.both.mean, 0.002);
  // no free-surface particle: nothing counted
  auto wet = a;
  wet.free_surface.clear();
  EXPECT_EQ(surfaceGap(wet, b, keep).a_to_b.count, 0u);
}
