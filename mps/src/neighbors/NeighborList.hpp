#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace overmps {

/// Neighbour lists in compressed rows: the neighbours of particle i are
/// index[start[i] .. start[i+1]). A particle that needs none has an empty row.
struct NeighborList {
  std::vector<std::int64_t> start;
  std::vector<std::int32_t> index;
  std::span<const std::int32_t> of(std::size_t i) const {
    return {index.data() + start[i], std::size_t(start[i + 1] - start[i])};
  }
  bool empty(std::size_t i) const { return start[i + 1] == start[i]; }
};

}  // namespace overmps
