#pragma once
#include <nlohmann/json.hpp>

#include "scene/Scene.hpp"

namespace overmps {

/// The resolved scene (defaults filled in), as printed by `overmps check` and kept in run.json.
nlohmann::ordered_json sceneToJson(const Scene& s);

}  // namespace overmps
