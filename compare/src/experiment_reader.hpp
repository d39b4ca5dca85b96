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

/// Where the series comes from, for the report and --help: the tool does not ship the data.
inline constexpr const char* kExperimentSource =
    "SPHERIC Test 2 (MARIN 3-D dam break, Kleefsman et al. 2005, J. Comput. Phys. 206, 363-393): "
    "test_case_2_exp_data.dat, from the SPHERIC test-case page https://www.spheric-sph.org/tests/test-02";
/// sha256 of the file the comparison and the CI criteria were set with (1 139 690 bytes, 7395
/// rows); another file is still read, and the report says that it differs.
inline constexpr const char* kExperimentSha256 = "427f4f3952b0dfccbf8c2687148fdc83b3b9579421805935f4e872a5bbe6403e";

/// Probe name (P1..P8, H1..H4, true positions) -> series. Blank lines are skipped; a row of
/// another length or a non-number throws InputError naming the line.
std::map<std::string, TimeSeries> readExperiment(const std::filesystem::path& file);

}  // namespace overmps::compare
