#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "scene/Scene.hpp"

namespace overmps {

// What the key table (scene/SceneKeys.cpp) says, for people and editors.

/// JSON Schema (draft-07) of a scene file: `overmps schema`, for editors that check YAML.
nlohmann::ordered_json sceneSchema();

/// docs/scene-keys.md: `overmps schema --markdown`.
std::string sceneKeysMarkdown();

/// A resolved scene key by key with units and meaning, marking values that are not the
/// default: `overmps check SCENE --explain`.
std::string explainScene(const Scene& s);

}  // namespace overmps
