#include "particle_frames.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "input_error.hpp"
#include "text_table.hpp"

namespace overmps::compare {

namespace {
std::string attribute(const std::string& element, const std::string& name) {
  std::regex re("\\b" + name + "\\s*=\\s*\"([^\"]*)\"");
  std::smatch m;
  if (std::regex_search(element, m, re)) return m[1];
  return {};
}
}  // namespace

std::vector<PvdEntry> readPvd(const std::filesystem::path& file) {
  auto lines = readLines(file);
  std::string text;
  std::vector<long> line_of_char;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    text += lines[i] + "\n";
    line_of_char.resize(text.size(), static_cast<long>(i + 1));
  }
  std::vector<PvdEntry> out;
  std::size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    auto end = text.find('>', pos);
    if (end == std::string::npos) throw InputError(file, "unterminated <DataSet", line_of_char[pos]);
    std::string el = text.substr(pos, end - pos + 1);
    std::string ts = attribute(el, "timestep"), f = attribute(el, "file");
    if (ts.empty() || f.empty())
      throw InputError(file, "<DataSet> without timestep or file attribute", line_of_char[pos]);
    PvdEntry e;
    e.time = parseNumber(ts, file, line_of_char[pos]);
    std::filesystem::path p(f);
    e.file = p.is_absolute() ? p : file.parent_path() / p;
    out.push_back(e);
    pos = end;
  }
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.time < b.time; });
  return out;
}

const PvdEntry& nearestFrame(const std::vector<PvdEntry>& entries, double time) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < entries.size(); ++i)
    if (std::abs(entries[i].time - time) < std::abs(entries[best].time - time)) best = i;
  return entries[best];
}

ParticleFrame readVtu(const std::filesystem::path& file, bool fluid_only) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "file not found");
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  if (!g || reader->GetErrorCode() != 0 || !g->GetPoints())
    throw InputError(file, "cannot read as a VTK XML unstructured grid");
  ParticleFrame f;
  vtkIdType n = g->GetNumberOfPoints();
  f.position.resize(n);
  for (vtkIdType i = 0; i < n; ++i) g->GetPoint(i, f.position[i].data());
  auto ints = [&](const char* name, bool required) {
    std::vector<int> v(n, 0);
    vtkDataArray* a = g->GetPointData()->GetArray(name);
    if (!a) {
      if (required) throw InputError(file, std::string("no point array `") + name + "`");
      return v;
    }
    for (vtkIdType i = 0; i < n; ++i) v[i] = static_cast<int>(std::lround(a->GetTuple1(i)));
    return v;
  };
  f.type = ints("type", !fluid_only);  // absent in a fluid-only frame: every point is fluid (0)
  f.free_surface = ints("free_surface", false);
  f.level = ints("level", false);
  return f;
}

std::vector<bool> compositeFluidMask(const ParticleFrame& f, const Box* overlap) {
  std::vector<bool> m(f.size(), false);
  bool any_fine = std::any_of(f.level.begin(), f.level.end(), [](int l) { return l == 1; });
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.type[i] != 0) continue;
    if (!overlap || !any_fine) {
      m[i] = true;
    } else {
      bool inside = overlap->contains(f.position[i]);
      m[i] = inside ? f.level[i] == 1 : f.level[i] == 0;
    }
  }
  return m;
}

}  // namespace overmps::compare
