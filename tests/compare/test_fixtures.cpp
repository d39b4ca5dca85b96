#include "test_fixtures.hpp"

#include <cmath>
#include <fstream>
#include <random>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace overmps::compare::testing {

namespace fs = std::filesystem;

void writeVtu(const fs::path& file, const std::vector<FixtureParticle>& p, bool with_level) {
  fs::create_directories(file.parent_path());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> pressure, velocity, nd;
  vtkNew<vtkIntArray> type, level;
  vtkNew<vtkUnsignedCharArray> fsur;
  pressure->SetName("pressure");
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  nd->SetName("number_density");
  type->SetName("type");
  level->SetName("level");
  fsur->SetName("free_surface");
  for (const auto& q : p) {
    pts->InsertNextPoint(q.x.data());
    pressure->InsertNextValue(0.0);
    double v[3] = {0, 0, 0};
    velocity->InsertNextTuple(v);
    nd->InsertNextValue(1.0);
    type->InsertNextValue(q.type);
    level->InsertNextValue(q.level);
    fsur->InsertNextValue(static_cast<unsigned char>(q.free_surface));
  }
  vtkNew<vtkUnstructuredGrid> g;
  g->SetPoints(pts);
  auto* pd = g->GetPointData();
  pd->AddArray(pressure);
  pd->AddArray(velocity);
  pd->AddArray(nd);
  pd->AddArray(type);
  pd->AddArray(fsur);
  if (with_level) pd->AddArray(level);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(file.c_str());
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->Write();
}

namespace {
void writePoly(const fs::path& file, vtkPolyData* pd) {
  fs::create_directories(file.parent_path());
  if (file.extension() == ".vtp") {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(file.c_str());
    w->SetInputData(pd);
    w->Write();
  } else {
    vtkNew<vtkPolyDataWriter> w;
    w->SetFileName(file.c_str());
    w->SetInputData(pd);
    w->Write();
  }
}
}  // namespace

void writePlane(const fs::path& file, double z0, double x0, double x1, double y0, double y1, int n) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) pts->InsertNextPoint(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n, z0);
  auto id = [&](int i, int j) { return static_cast<vtkIdType>(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {  // quads: the reader triangulates
      vtkIdType q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      polys->InsertNextCell(4, q);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  writePoly(file, pd);
}

void writeSphere(const fs::path& file, const Vec3& c, double r, int n) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> polys;
  const double pi = std::acos(-1.0);
  // rings k = 0..n (theta), segments m = 0..2n-1 (phi); poles repeated for simplicity
  for (int k = 0; k <= n; ++k)
    for (int m = 0; m < 2 * n; ++m) {
      double th = pi * k / n, ph = pi * m / n;
      pts->InsertNextPoint(c[0] + r * std::sin(th) * std::cos(ph), c[1] + r * std::sin(th) * std::sin(ph),
                           c[2] + r * std::cos(th));
    }
  auto id = [&](int k, int m) { return static_cast<vtkIdType>((m % (2 * n)) + 2 * n * k); };
  for (int k = 0; k < n; ++k)
    for (int m = 0; m < 2 * n; ++m) {
      vtkIdType t1[3] = {id(k, m), id(k + 1, m), id(k + 1, m + 1)};
      vtkIdType t2[3] = {id(k, m), id(k + 1, m + 1), id(k, m + 1)};
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  writePoly(file, pd);
}

void writeMpsRun(const fs::path& dir, const std::string& probes_csv, const std::string& run_json,
                 const std::vector<std::pair<double, std::vector<FixtureParticle>>>& frames) {
  writeFile(dir / "probes.csv", probes_csv);
  writeFile(dir / "run.json", run_json);
  if (frames.empty()) return;
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "vtk/particles_%05zu.vtu", k);
    writeVtu(dir / name, frames[k].second);
    pvd += "    <DataSet timestep=\"" + std::to_string(frames[k].first) + "\" group=\"\" part=\"0\" file=\"" + name +
           "\"/>\n";
  }
  pvd += "  </Collection>\n</VTKFile>\n";
  writeFile(dir / "particles.pvd", pvd);
}

}  // namespace overmps::compare::testing
