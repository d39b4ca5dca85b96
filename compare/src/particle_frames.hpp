#pragma once
// The particle output of an `overmps run`: particles.pvd (a ParaView collection listing
// vtk/particles_NNNNN.vtu with `timestep` attributes) and the .vtu frames themselves
// (vtkUnstructuredGrid; point arrays type (0 fluid, 1 wall, 2 dummy), free_surface (0/1),
// level (0 coarse, 1 fine; absent -> 0), pressure, velocity, number_density).
#include <filesystem>
#include <vector>

#include "box.hpp"

namespace overmps::compare {

struct PvdEntry {
  double time = 0;
  std::filesystem::path file;  ///< resolved against the .pvd's directory
};

/// Parses the <DataSet timestep="..." file="..."/> elements; sorted by time.
/// Throws InputError on a missing file or a DataSet without timestep/file.
std::vector<PvdEntry> readPvd(const std::filesystem::path& file);

/// The entry whose time is nearest `time` (first one on ties); entries must not be empty.
const PvdEntry& nearestFrame(const std::vector<PvdEntry>& entries, double time);

struct ParticleFrame {
  std::vector<Vec3> position;
  std::vector<int> type;          ///< 0 fluid, 1 wall, 2 dummy
  std::vector<int> free_surface;  ///< 0/1 (all 0 if the array is absent)
  std::vector<int> level;         ///< 0 coarse, 1 fine (all 0 if the array is absent)
  std::size_t size() const { return position.size(); }
};

/// Reads a .vtu frame. Throws InputError if the file is missing or unreadable or has no
/// `type` array, unless `fluid_only`: the run wrote fluid particles only (its scene's
/// output.vtk_types is [fluid]), so that a missing `type` means 0 (fluid) everywhere.
ParticleFrame readVtu(const std::filesystem::path& file, bool fluid_only = false);

/// Which particles of a frame represent the fluid at the finest available level:
/// fluid particles (type 0) of level 1 inside `overlap` and of level 0 outside it; with no
/// overlap region (or no level-1 particle at all) every fluid particle.
std::vector<bool> compositeFluidMask(const ParticleFrame& f, const Box* overlap);

}  // namespace overmps::compare
