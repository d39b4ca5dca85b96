#pragma once
#include <string>
#include <vector>

#include "scene/Scene.hpp"
#include "scene/SceneError.hpp"

namespace overmps {

/// Reads a scene file, applies `--set key.path=value` overrides, validates everything and fills
/// in defaults. Throws SceneError naming the file, the line and the key path.
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from YAML text (for tests); `file` is the name used in messages.
Scene loadSceneFromString(const std::string& yaml, const std::string& file,
                          const std::vector<std::string>& overrides = {});

}  // namespace overmps
