#include "output/VtkSeries.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "output/AtomicFile.hpp"

namespace overmps {

namespace {

/// A real-valued array of float or double, filled through SetTuple (doubles in).
vtkSmartPointer<vtkDataArray> realArray(bool float32) {
  if (float32) return vtkSmartPointer<vtkFloatArray>::New();
  return vtkSmartPointer<vtkDoubleArray>::New();
}

}  // namespace

void writeVtu(const std::filesystem::path& file, double time, const std::vector<const Particles*>& levels,
              const VtkOptions& opt) {
  auto wanted = [&](const Particles& p, std::size_t i) { return (opt.types & vtkTypeBit(p.kind[i])) != 0; };
  std::size_t n = 0;
  for (auto* l : levels)
    for (std::size_t i = 0; i < l->size(); ++i) n += wanted(*l, i);
  vtkNew<vtkPoints> pts;
  if (opt.float32)
    pts->SetDataTypeToFloat();
  else
    pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(vtkIdType(n));
  auto mk = [&](const char* name, vtkDataArray* arr, int comps) {
    arr->SetName(name);
    arr->SetNumberOfComponents(comps);
    arr->SetNumberOfTuples(vtkIdType(n));
    return arr;
  };
  auto pressure = realArray(opt.float32), velocity = realArray(opt.float32), density = realArray(opt.float32);
  vtkNew<vtkIntArray> type, level;
  vtkNew<vtkUnsignedCharArray> surface;
  mk("pressure", pressure, 1);
  mk("velocity", velocity, 3);
  mk("number_density", density, 1);
  mk("type", type.Get(), 1);
  mk("level", level.Get(), 1);
  mk("free_surface", surface.Get(), 1);
  vtkNew<vtkCellArray> verts;
  vtkIdType k = 0;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const auto& p = *levels[l];
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!wanted(p, i)) continue;
      pts->SetPoint(k, p.pos[i].data());
      pressure->SetTuple1(k, p.p[i]);
      velocity->SetTuple(k, p.vel[i].data());
      density->SetTuple1(k, p.n[i]);
      type->SetValue(k, int(p.kind[i]));
      level->SetValue(k, int(l));
      surface->SetValue(k, p.surface[i]);
      ++k;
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
  const std::pair<unsigned, vtkDataArray*> arrays[] = {{kVtkPressure, pressure},     {kVtkVelocity, velocity},
                                                       {kVtkType, type.Get()},       {kVtkFreeSurface, surface.Get()},
                                                       {kVtkNumberDensity, density}, {kVtkLevel, level.Get()}};
  for (const auto& [bit, arr] : arrays)
    if (opt.fields & bit) pd->AddArray(arr);
  if (opt.fields & kVtkPressure) pd->SetActiveScalars("pressure");
  // The frame's time, where ParaView and VTK's readers look for it (field data TimeValue).
  vtkNew<vtkDoubleArray> timeValue;
  timeValue->SetName("TimeValue");
  timeValue->InsertNextValue(time);
  grid->GetFieldData()->AddArray(timeValue);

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

VtkSeries::VtkSeries(std::filesystem::path dir, VtkOptions options) : dir_(std::move(dir)), options_(options) {}

void VtkSeries::write(double time, const std::vector<const Particles*>& levels) {
  std::filesystem::create_directories(dir_ / "vtk");
  char name[64];
  std::snprintf(name, sizeof name, "vtk/particles_%05zu.vtu", frames_.size());
  writeVtu(dir_ / name, time, levels, options_);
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
