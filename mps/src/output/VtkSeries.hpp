#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "level/Particles.hpp"

namespace overmps {

/// The particle snapshots of a run: DIR/vtk/particles_NNNNN.vtu (VTK XML, binary, zlib) and
/// DIR/particles.pvd listing them with their times, which ParaView opens as a time series.
/// Point arrays: pressure, velocity, type (0 fluid, 1 wall, 2 dummy), free_surface,
/// number_density, level (0 coarse, 1 fine).
class VtkSeries {
 public:
  explicit VtkSeries(std::filesystem::path dir);
  /// One frame from one or more levels (level index = position in the list).
  void write(double time, const std::vector<const Particles*>& levels);
  /// A restart continues the series after `frames`: the .pvd lists only them again, and the
  /// frames and temporary files a killed run wrote after them are removed.
  void resume(const std::vector<std::pair<double, std::string>>& frames);
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }

 private:
  void writePvd() const;
  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> frames_;
};

/// Writes one .vtu file (atomically).
void writeVtu(const std::filesystem::path& file, const std::vector<const Particles*>& levels);

}  // namespace overmps
