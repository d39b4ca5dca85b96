#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace overmps {

using Vec3 = Eigen::Vector3d;

/// What a particle is. Fluid particles move; wall particles sit on the solid surface and take
/// part in the PPE; dummy particles fill the layers behind the wall so that the wall particles'
/// number density is complete (Koshizuka & Oka 1996).
enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2 };

/// Axis-aligned box [min, max].
struct Box {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  bool contains(const Vec3& p) const { return (p.array() >= min.array()).all() && (p.array() <= max.array()).all(); }
  bool containsOpen(const Vec3& p) const { return (p.array() > min.array()).all() && (p.array() < max.array()).all(); }
  Vec3 size() const { return max - min; }
  double volume() const { return size().prod(); }
};

}  // namespace overmps
