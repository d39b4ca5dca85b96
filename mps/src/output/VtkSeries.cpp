#include "output/VtkSeries.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "output/AtomicFile.hpp"

namespace overmps {

void writeVtu(const std::filesystem::path& file, const std::vector<const Particles*>& levels) {
  std::size_t n = 0;
  for (auto* l : levels) n += l->size();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(vtkIdType(n));
  auto mk = [](const char* name, auto arr, int comps) {
    arr->SetName(name);
    arr->SetNumberOfComponents(comps);
    return arr;
  };
  vtkNew<vtkDoubleArray> pressure, velocity, density;
  vtkNew<vtkIntArray> type, level;
  vtkNew<vtkUnsignedCharArray> surface;
  mk("pressure", pressure.Get(), 1)->SetNumberOfTuples(vtkIdType(n));
  mk("velocity", velocity.Get(), 3)->SetNumberOfTuples(vtkIdType(n));
  mk("number_density", density.Get(), 1)->SetNumberOfTuples(vtkIdType(n));
  mk("type", type.Get(), 1)->SetNumberOfTuples(vtkIdType(n));
  mk("level", level.Get(), 1)->SetNumberOfTuples(vtkIdType(n));
  mk("free_surface", surface.Get(), 1)->SetNumberOfTuples(vtkIdType(n));
  vtkNew<vtkCellArray> verts;
  vtkIdType k = 0;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const auto& p = *levels[l];
    for (std::size_t i = 0; i < p.size(); ++i, ++k) {
      pts->SetPoint(k, p.pos[i].data());
      pressure->SetValue(k, p.p[i]);
      velocity->SetTuple(k, p.vel[i].data());
      density->SetValue(k, p.n[i]);
      type->SetValue(k, int(p.kind[i]));
      level->SetValue(k, int(l));
      surface->SetValue(k, p.surface[i]);
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  // One vertex cell per particle, so ParaView shows the points without a glyph filter.
  vtkNew<vtkIdTypeArray> conn;
  conn->SetNumberOfValues(vtkIdType(n));
  for (vtkIdType i = 0; i < vtkIdType(n); ++i) conn->SetValue(i, i);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(vtkIdType(n) + 1);
  for (vtkIdType i = 0; i <= vtkIdType(n); ++i) offsets->SetValue(i, i);
  verts->SetData(offsets, conn);
  grid->SetCells(VTK_VERTEX, verts);
  auto* pd = grid->GetPointData();
  pd->AddArray(pressure);
  pd->AddArray(velocity);
  pd->AddArray(type);
  pd->AddArray(surface);
  pd->AddArray(density);
  pd->AddArray(level);
  pd->SetActiveScalars("pressure");

  const auto tmp = temporaryPath(file);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(tmp.string().c_str());
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw std::runtime_error("VTK could not write " + tmp.string());
  std::filesystem::rename(tmp, file);
}

VtkSeries::VtkSeries(std::filesystem::path dir) : dir_(std::move(dir)) {}

void VtkSeries::write(double time, const std::vector<const Particles*>& levels) {
  std::filesystem::create_directories(dir_ / "vtk");
  char name[64];
  std::snprintf(name, sizeof name, "vtk/particles_%05zu.vtu", frames_.size());
  writeVtu(dir_ / name, levels);
  frames_.emplace_back(time, name);
  writePvd();
}

void VtkSeries::resume(const std::vector<std::pair<double, std::string>>& frames) {
  frames_ = frames;
  std::set<std::string> keep;
  for (const auto& f : frames_) keep.insert(std::filesystem::path(f.second).filename().string());
  std::error_code ec;
  if (std::filesystem::is_directory(dir_ / "vtk", ec))
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "vtk")) {
      const auto name = e.path().filename().string();
      const bool frame = name.rfind("particles_", 0) == 0 && e.path().extension() == ".vtu";
      const bool temporary = name.front() == '.' && e.path().extension() == ".tmp";
      if ((frame && !keep.count(name)) || temporary) std::filesystem::remove(e.path(), ec);
    }
  writePvd();
}

void VtkSeries::writePvd() const {
  std::ostringstream s;
  s.precision(10);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, f] : frames_)
    s << "  <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << f << "\"/>\n";
  s << "</Collection>\n</VTKFile>\n";
  writeFileAtomically(dir_ / "particles.pvd", s.str());
}

}  // namespace overmps
