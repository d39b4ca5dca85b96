#pragma once
#include <nlohmann/json.hpp>

#include "scene/Scene.hpp"

namespace overmps {

/// The resolved scene (defaults filled in), as printed by `overmps check` and kept in run.json.
nlohmann::ordered_json sceneToJson(const Scene& s);

struct SceneKey;
/// One key's value in `s`, as run.json prints it (a section: an empty object).
nlohmann::ordered_json sceneKeyValue(const SceneKey& k, const Scene& s);

}  // namespace overmps
