// What the VTK writer writes reads back through VTK's own reader with the same values.
#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>
#include <random>

#include "output/VtkSeries.hpp"
#include "support/support.hpp"

using namespace overmps;
namespace fs = std::filesystem;

TEST(VtkSeries, RoundTripThroughVtksReader) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles coarse, fine;
  for (int i = 0; i < 500; ++i) {
    coarse.add(Vec3(u(rng), u(rng), u(rng)), Kind(i % 3), Vec3(u(rng), u(rng), u(rng)));
    coarse.p.back() = 1000 * u(rng);
    coarse.n.back() = 10 + u(rng);
    coarse.surface.back() = i % 5 == 0;
  }
  for (int i = 0; i < 50; ++i) fine.add(Vec3(u(rng), u(rng), u(rng)), Kind::Fluid);
  const support::TempDir scratch("overmps_vtk");
  const fs::path dir = scratch / "series";
  VtkSeries series(dir);
  series.write(0.0, {&coarse});
  series.write(0.25, {&coarse, &fine});
  ASSERT_TRUE(fs::exists(dir / "particles.pvd"));
  const std::string pvd = support::slurp(dir / "particles.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.25\""), std::string::npos);
  EXPECT_NE(pvd.find("vtk/particles_00001.vtu"), std::string::npos);

  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName((dir / "vtk/particles_00001.vtu").c_str());
  r->Update();
  auto* g = r->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 550);
  auto* pd = g->GetPointData();
  for (const char* name : {"pressure", "velocity", "type", "free_surface", "number_density", "level"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  for (vtkIdType i = 0; i < 500; ++i) {
    double x[3];
    g->GetPoint(i, x);
    EXPECT_EQ(Vec3(x[0], x[1], x[2]), coarse.pos[i]);
    EXPECT_EQ(pd->GetArray("pressure")->GetTuple1(i), coarse.p[i]);
    EXPECT_EQ(pd->GetArray("number_density")->GetTuple1(i), coarse.n[i]);
    EXPECT_EQ(pd->GetArray("type")->GetTuple1(i), double(int(coarse.kind[i])));
    EXPECT_EQ(pd->GetArray("free_surface")->GetTuple1(i), double(coarse.surface[i]));
    EXPECT_EQ(pd->GetArray("level")->GetTuple1(i), 0.0);
    const double* v = pd->GetArray("velocity")->GetTuple3(i);
    EXPECT_EQ(Vec3(v[0], v[1], v[2]), coarse.vel[i]);
  }
  EXPECT_EQ(pd->GetArray("level")->GetTuple1(520), 1.0);
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// Each frame carries its time (field data TimeValue); the options choose the kinds, the arrays
// and the precision, and a frame holds just those.
TEST(VtkSeries, TimeValueAndChosenKindsArraysAndPrecision) {
  Particles p;
  for (int i = 0; i < 30; ++i) p.add(Vec3(0.01 * i, 0.5, 0.1 + 1e-9 * i), Kind(i % 3), Vec3(i, 0, 0));
  for (int i = 0; i < 30; ++i) p.p[i] = 100.0 * i;
  const support::TempDir scratch("overmps_vtk_opt");
  const fs::path dir = scratch / "series";
  auto read = [&](const VtkOptions& o, double t) {
    fs::remove_all(dir);
    VtkSeries(dir, o).write(t, {&p});
    vtkNew<vtkXMLUnstructuredGridReader> r;
    r->SetFileName((dir / "vtk/particles_00000.vtu").c_str());
    r->Update();
    vtkSmartPointer<vtkUnstructuredGrid> g = r->GetOutput();
    return g;
  };
  // The default of the scene: fluid only, every array, float32.
  Scene s;
  auto g = read(VtkOptions::of(s), 0.56);
  ASSERT_EQ(g->GetNumberOfPoints(), 10);  // the fluid tenth of 30 (i % 3 == 0)
  ASSERT_NE(g->GetFieldData()->GetArray("TimeValue"), nullptr);
  EXPECT_EQ(g->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), 0.56);
  EXPECT_EQ(g->GetPoints()->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(g->GetPointData()->GetArray("pressure")->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(g->GetPointData()->GetArray("pressure")->GetTuple1(3), 900.0);  // particle 9
  for (vtkIdType i = 0; i < 10; ++i) EXPECT_EQ(g->GetPointData()->GetArray("type")->GetTuple1(i), 0.0);
  EXPECT_FLOAT_EQ(float(g->GetPoint(3)[0]), float(0.09));

  // Walls and dummies, two arrays, float64: the positions to the last bit.
  auto h = read({kVtkPressure | kVtkLevel, vtkTypeBit(Kind::Wall) | vtkTypeBit(Kind::Dummy), false}, 1.0);
  ASSERT_EQ(h->GetNumberOfPoints(), 20);
  EXPECT_EQ(h->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(h->GetPoint(0)[2], p.pos[1].z());
  EXPECT_EQ(h->GetPointData()->GetNumberOfArrays(), 2);
  EXPECT_NE(h->GetPointData()->GetArray("level"), nullptr);
  EXPECT_EQ(h->GetPointData()->GetArray("velocity"), nullptr);
  EXPECT_EQ(h->GetPointData()->GetArray("pressure")->GetTuple1(0), 100.0);
}
