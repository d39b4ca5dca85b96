#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "level/Particles.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// What a frame holds (scene keys output.vtk_fields, vtk_types, vtk_precision).
struct VtkOptions {
  unsigned fields = kVtkAllFields;  ///< VtkField bits
  unsigned types = vtkTypeBit(Kind::Fluid) | vtkTypeBit(Kind::Wall) | vtkTypeBit(Kind::Dummy);
  bool float32 = false;  ///< positions and real arrays as float32
  static VtkOptions of(const Scene& s) { return {s.vtk_fields, s.vtk_types, s.vtk_precision == VtkPrecision::Float32}; }
};

/// The particle snapshots of a run: DIR/vtk/particles_NNNNN.vtu (VTK XML, binary, zlib) and
/// DIR/particles.pvd listing them with their times, which ParaView opens as a time series.
/// Each frame carries its time as field data TimeValue (ParaView reads it, so a frame opened
/// alone knows its time). Point arrays, as chosen: pressure, velocity, type (0 fluid, 1 wall,
/// 2 dummy), free_surface, number_density, level (0 coarse, 1 fine); only the kinds chosen.
class VtkSeries {
 public:
  explicit VtkSeries(std::filesystem::path dir, VtkOptions options = {});
  /// One frame from one or more levels (level index = position in the list).
  void write(double time, const std::vector<const Particles*>& levels);
  /// A restart continues the series after `frames`: the .pvd lists only them again, and the
  /// frames and temporary files a killed run wrote after them are removed.
  void resume(const std::vector<std::pair<double, std::string>>& frames);
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }

 private:
  void writePvd() const;
  std::filesystem::path dir_;
  VtkOptions options_;
  std::vector<std::pair<double, std::string>> frames_;
};

/// Writes one .vtu file (atomically).
void writeVtu(const std::filesystem::path& file, double time, const std::vector<const Particles*>& levels,
              const VtkOptions& options = {});

}  // namespace overmps
