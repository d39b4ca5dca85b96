#pragma once
// Acceptance criteria: a YAML map from metric path (see json_path.hpp) to bounds,
//   runs.kleefsman-uni-coarse.P1.vs_exp.peak_rel_error: {max: 0.5}
//   runs.*.H2.vs_exp.nmae: {min: 0.0, max: 0.2}
// A criterion passes when every value it names is a number within [min, max] (either bound
// may be left out). It fails when a value is out of bounds, is not a number (e.g. null: not
// available), or when the path names no metric at all.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace overmps::compare {

struct Criterion {
  std::string path;
  std::optional<double> min, max;
  long line = 0;  ///< line in the criteria file (1-based)
};

/// Throws InputError(file, line, "key ...") when the file is missing, is not valid YAML, is
/// not a map, or an entry is not a map of `min`/`max` numbers with at least one of them.
std::vector<Criterion> readCriteria(const std::filesystem::path& file);

struct CriterionResult {
  std::string name;  ///< concrete metric path
  bool pass = false;
  std::optional<double> value;  ///< empty if missing or not a number
  std::string message;          ///< e.g. "0.62 > max 0.5", "no such metric"
};

/// One result per concrete metric named (a `*` expands); one failing result for a criterion
/// that names nothing.
std::vector<CriterionResult> evaluateCriteria(const std::vector<Criterion>& criteria, const nlohmann::json& metrics);

}  // namespace overmps::compare
