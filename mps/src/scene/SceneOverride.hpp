#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

namespace overmps {

/// Applies one `--set key.path=value` override to the scene tree (value parsed as YAML; a
/// number in the path indexes a list: fluid.0.max). Returns the key path as the scene's errors
/// spell it (fluid[0].max). Throws SceneError naming the override.
std::string applyOverride(YAML::Node root, const std::string& spec, const std::string& file);

}  // namespace overmps
