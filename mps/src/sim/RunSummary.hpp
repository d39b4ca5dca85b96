#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace overmps {

class Simulation;

/// run.json: what a run did (status, steps, times, particles, PPE, extremes, where the water
/// is, phase times, the overlap's figures) and the resolved scene. status: "ok", "diverged"
/// or "interrupted"; wall_s and cpu_s include a restarted run's predecessors.
nlohmann::ordered_json runSummary(const Simulation& sim, const std::string& status, double wall_s, double cpu_s,
                                  double end_time);

}  // namespace overmps
