#pragma once
// Metric paths: the keys from the root of metrics.json to a value, joined with '.', e.g.
// `runs.kleefsman-uni-coarse.P1.vs_exp.peak_rel_error`. Keys may themselves contain dots
// (surface times such as `t=0.56`): at each level the longest key of the object that matches
// the next part of the path is taken. A part that is exactly `*` matches every key of that
// object (e.g. `runs.*.H2.vs_exp.nmae`).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace overmps::compare {

struct PathMatch {
  std::string path;  ///< concrete path (with `*` replaced by the key)
  const nlohmann::json* value = nullptr;
};

/// All values the path names (empty if none exists).
std::vector<PathMatch> resolvePath(const nlohmann::json& root, const std::string& path);

}  // namespace overmps::compare
