#pragma once
// Reader of the OpenFOAM interFoam case (the VOF reference). What it reads, relative to the
// case directory (each may be absent: it is then listed in VofCase::missing):
//   postProcessing/probes/<t0>/p                 P1..P8, in probe order (Pa; p, not p_rgh)
//   postProcessing/heightH1..heightH4/<t0>/alpha.water
//        alpha.water probes along the gauge's vertical line: h = sum_i(alpha_i) * dz,
//        dz = (z_last - z_first) / (n - 1) from the probe coordinates of the header
//   postProcessing/freeSurface/<time>/*.vtk|*.vtp  alpha.water = 0.5 isosurface
//   postProcessing/waterVolume/<t0>/volFieldValue.dat   time, water volume
//   postProcessing/solverInfo/<t0>/solverInfo.dat   per time step: the first p_rgh solve's
//        iterations (columns by the header's names); the steps and the last time
//   constant/polyMesh/owner   the cell count, from the header's note "... nCells:N ..."
//   log.interFoam   wall time = ClockTime of the last `ExecutionTime = A s  ClockTime = B s`
//        (v1912 has no function object that writes it: timeInfo came with v2006); the last
//        `Time =` when there is no solverInfo
// Restart directories are merged (see foam_table_reader.hpp).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "time_series.hpp"

namespace overmps::compare {

struct VofCase {
  std::filesystem::path dir;
  std::map<std::string, TimeSeries> pressure;                      ///< P1..
  std::map<std::string, TimeSeries> height;                        ///< H1..H4
  std::vector<std::pair<double, std::filesystem::path>> surfaces;  ///< time -> isosurface file
  std::optional<TimeSeries> water_volume;
  std::optional<double> wall_time_s;            ///< ClockTime
  std::optional<double> execution_time_s;       ///< ExecutionTime (CPU)
  std::optional<double> end_time;               ///< last time of solverInfo (or of the log)
  std::optional<long> steps;                    ///< time steps: rows of solverInfo
  std::optional<double> p_rgh_iterations_mean;  ///< of the first p_rgh solve of each step
  std::optional<long> p_rgh_iterations_max;
  std::optional<long> cells;         ///< of the mesh
  std::vector<std::string> missing;  ///< inputs not found, as relative paths
  std::vector<std::filesystem::path> files_read;
};

/// Throws InputError if `dir` is not a directory or a present file is malformed.
VofCase readVofCase(const std::filesystem::path& dir);

/// Height of water from a column of alpha probes (see above); empty if fewer than 2 probes.
TimeSeries heightFromAlphaProbes(const struct FoamTable& t, const std::filesystem::path& file);

/// Parses an interFoam log (wall/CPU time, last time step). Missing values stay empty.
void readInterfoamLog(const std::filesystem::path& file, VofCase& c);

/// Reads postProcessing/solverInfo (`dir`): steps, end time, p_rgh iterations. Returns the
/// files read (none: the values stay empty). Throws InputError on a malformed row.
std::vector<std::filesystem::path> readSolverInfo(const std::filesystem::path& dir, VofCase& c);

/// The cell count in the header note of an OpenFOAM polyMesh/owner file (empty if none).
std::optional<long> readMeshCells(const std::filesystem::path& owner);

/// The isosurface whose time is nearest `time` (nullptr if there is none).
const std::pair<double, std::filesystem::path>* nearestSurface(const VofCase& c, double time);

}  // namespace overmps::compare
