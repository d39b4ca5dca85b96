#pragma once
// Reader of the probes.csv an `overmps run` writes: header `time,<probe names>`, one row per
// time step (uneven dt). Pressure probes in Pa gauge (P1..P8), height probes in m (H1..H4).
#include <filesystem>
#include <map>
#include <string>

#include "time_series.hpp"

namespace overmps::compare {

/// Probe name -> series. Throws InputError naming file and line on a missing header, a first
/// column not called `time`, a row with the wrong number of fields or a non-number.
/// Rows are sorted by time; equal times keep the last row.
std::map<std::string, TimeSeries> readProbesCsv(const std::filesystem::path& file);

}  // namespace overmps::compare
