#pragma once
#include <memory>

#include "level/Level.hpp"
#include "overlap/OverlapStepper.hpp"
#include "scene/Scene.hpp"

namespace overmps {

/// Wires a level from the scene: its particles, the PPE and surface strategies. The fluid is the
/// scene's boxes unless `fluid` names others.
std::unique_ptr<Level> makeLevel(const Scene& scene, double spacing, const std::optional<Box>& clip,
                                 const std::vector<Box>* fluid = nullptr);

/// Wires the overlap of a scene with one: the fine level (walls and dummies a few layers
/// beyond the region, fluid only inside it) and its stepper.
std::unique_ptr<OverlapStepper> makeOverlap(const Scene& scene, const Level& coarse);

/// The box a level's cell list covers: the tank with its wall layers.
Box levelBounds(const Scene& scene, double spacing);

}  // namespace overmps
