#pragma once
// Readers of OpenFOAM function-object output: postProcessing/<name>/<startTime>/<file>, where
// <file> holds '#' comment lines and rows of whitespace-separated numbers (vector values in
// parentheses are flattened). After a restart there are several <startTime> directories; they
// are merged in order of start time, a later directory overriding the times it overlaps.
#include <filesystem>
#include <string>
#include <vector>

#include "box.hpp"

namespace overmps::compare {

struct FoamTable {
  std::vector<std::string> comments;      ///< the '#' lines, as read
  std::vector<std::vector<double>> rows;  ///< first column is time
};

/// Reads one file. Throws InputError on a non-number or a row whose length differs from the
/// first row's (naming the line).
FoamTable readFoamTable(const std::filesystem::path& file);

/// Sub-directories of `dir` whose names are numbers (start times), sorted by that number.
std::vector<std::pair<double, std::filesystem::path>> timeDirectories(const std::filesystem::path& dir);

/// Merges `<dir>/<t0>/<file_name>` over every start-time directory t0 holding that file:
/// rows of an earlier directory with time >= the first time of a later one are dropped.
/// `used` (optional) receives the files read. An empty table if no directory has the file.
FoamTable readMergedFoamTable(const std::filesystem::path& dir, const std::string& file_name,
                              std::vector<std::filesystem::path>* used = nullptr);

/// Probe locations from the header lines `# Probe N (x y z)`, in the order of N.
std::vector<Vec3> probeLocations(const FoamTable& t);

}  // namespace overmps::compare
