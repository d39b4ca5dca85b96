#pragma once
#include <cstdint>
#include <vector>

#include "core/Types.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// The particles of one resolution level, as structure of arrays.
struct Particles {
  std::vector<Vec3> pos;
  std::vector<Vec3> vel;
  std::vector<double> p;  ///< pressure, Pa (gauge)
  std::vector<double> n;  ///< particle number density
  std::vector<Kind> kind;
  std::vector<std::uint8_t> surface;   ///< 1: free-surface particle (Dirichlet p = 0)
  std::vector<std::int32_t> wall_ref;  ///< dummy: index of the wall particle whose pressure it takes

  std::size_t size() const { return pos.size(); }
  void add(const Vec3& x, Kind k, const Vec3& v = Vec3::Zero());
  /// Reorders every array so that new index i holds old index order[i]; fixes wall_ref.
  void permute(const std::vector<std::int32_t>& order);
  /// The same, with `spare` as scratch: its arrays keep their storage for the next call.
  void permute(const std::vector<std::int32_t>& order, Particles& spare);
  /// Removes the particles flagged in `remove` (keeps order of the rest); fixes wall_ref.
  void erase(const std::vector<std::uint8_t>& remove);
  std::size_t count(Kind k) const;
  /// Every array, for a checkpoint; load() refuses arrays of unequal lengths.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);
};

}  // namespace overmps
