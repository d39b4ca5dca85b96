#pragma once
// Reader of the SPHERIC Test 2 measurement file (Kleefsman et al. 2005): one header line
// (skipped: its names contain spaces), then rows of 13 numbers: time, P1..P8 (Pa, gauge),
// H1..H4 (m). The columns LABELLED H1 and H3 are swapped in the file (the one labelled H1 is
// the gauge at x = 1.488, i.e. H3; the one labelled H3 is at x = 0.496, i.e. H1): this reader
// returns them under their true names.
#include <filesystem>
#include <map>
#include <string>

#include "time_series.hpp"

namespace overmps::compare {

/// Probe name (P1..P8, H1..H4, true positions) -> series. Blank lines are skipped; a row of
/// another length or a non-number throws InputError naming the line.
std::map<std::string, TimeSeries> read_experiment(const std::filesystem::path& file);

}  // namespace overmps::compare
