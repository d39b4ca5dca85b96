#pragma once
#include <memory>

#include "level/Level.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// Wires a level from the scene: its particles, the PPE and surface strategies.
std::unique_ptr<Level> makeLevel(const Scene& scene, double spacing, const std::optional<Box>& clip);

/// The box a level's cell list covers: the tank with its wall layers.
Box levelBounds(const Scene& scene, double spacing);

}  // namespace overmps
