#pragma once
// Reader of the OpenFOAM interFoam case (the VOF reference). What it reads, relative to the
// case directory (each may be absent: it is then listed in VofCase::missing):
//   postProcessing/probes/<t0>/p                 P1..P8, in probe order (Pa; p, not p_rgh)
//   postProcessing/heightH1..heightH4/<t0>/alpha.water
//        alpha.water probes along the gauge's vertical line: h = sum_i(alpha_i) * dz,
//        dz = (z_last - z_first) / (n - 1) from the probe coordinates of the header
//   postProcessing/freeSurface/<time>/*.vtk|*.vtp  alpha.water = 0.5 isosurface
//   postProcessing/waterVolume/<t0>/volFieldValue.dat   time, water volume
//   log.interFoam   wall time = ClockTime of the last `ExecutionTime = A s  ClockTime = B s`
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
  std::map<std::string, TimeSeries> pressure;  ///< P1..
  std::map<std::string, TimeSeries> height;    ///< H1..H4
  std::vector<std::pair<double, std::filesystem::path>> surfaces;  ///< time -> isosurface file
  std::optional<TimeSeries> water_volume;
  std::optional<double> wall_time_s;       ///< ClockTime
  std::optional<double> execution_time_s;  ///< ExecutionTime (CPU)
  std::optional<double> end_time;          ///< last `Time = ` in the log
  std::vector<std::string> missing;        ///< inputs not found, as relative paths
  std::vector<std::filesystem::path> files_read;
};

/// Throws InputError if `dir` is not a directory or a present file is malformed.
VofCase read_vof_case(const std::filesystem::path& dir);

/// Height of water from a column of alpha probes (see above); empty if fewer than 2 probes.
TimeSeries height_from_alpha_probes(const struct FoamTable& t, const std::filesystem::path& file);

/// Parses an interFoam log (wall/CPU time, last time step). Missing values stay empty.
void read_interfoam_log(const std::filesystem::path& file, VofCase& c);

/// The isosurface whose time is nearest `time` (nullptr if there is none).
const std::pair<double, std::filesystem::path>* nearest_surface(const VofCase& c, double time);

}  // namespace overmps::compare
