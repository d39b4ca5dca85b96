#pragma once
// report.md: tables built from the metrics JSON, and the plots embedded with relative links.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "comparison.hpp"
#include "criteria.hpp"

namespace overmps::compare {

/// Writes the Markdown report. `criteria` may be empty (no --criteria).
void writeReport(const std::filesystem::path& file, const nlohmann::json& metrics, const std::vector<PlotRef>& plots,
                 const std::vector<CriterionResult>& criteria, bool criteria_given);

}  // namespace overmps::compare
