#pragma once
// Reader of the run.json an `overmps run` writes (status, end_time, steps, wall_time_s,
// particles, ppe_iterations, fluid_volume, and the resolved scene).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "box.hpp"

namespace overmps::compare {

struct RunInfo {
  nlohmann::json raw;      ///< the whole file
  std::string status;      ///< "" when absent
  std::string scene_name;  ///< scene.name, "" when absent
  std::optional<double> end_time;
  std::optional<double> wall_time_s;
  std::optional<long> steps;
  std::optional<double> spacing;          ///< scene.resolution.spacing (coarse / uniform level)
  std::optional<Box> overlap_region;      ///< scene.overlap.region
  std::optional<double> overlap_spacing;  ///< scene.overlap.spacing (fine level)
  std::vector<Box> obstacles;             ///< scene.geometry.obstacles[] {min, max}
};

/// Throws InputError on a missing file, malformed JSON (with the line of the error) or a
/// top level that is not an object. Absent fields stay empty; they are not errors.
RunInfo readRunInfo(const std::filesystem::path& file);

/// Reads {min: [x,y,z], max: [x,y,z]}; empty when the shape does not fit.
std::optional<Box> boxFromJson(const nlohmann::json& j);

}  // namespace overmps::compare
