#include "level/Particles.hpp"

#include <algorithm>

namespace overmps {

void Particles::add(const Vec3& x, Kind k, const Vec3& v) {
  pos.push_back(x);
  vel.push_back(v);
  p.push_back(0.0);
  n.push_back(0.0);
  kind.push_back(k);
  surface.push_back(0);
  wall_ref.push_back(-1);
}

namespace {
/// v = v[order], through `out` (which takes v's old storage, to be reused next time).
template <class T>
void gather(std::vector<T>& v, const std::vector<std::int32_t>& order, std::vector<T>& out) {
  out.resize(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::int32_t>& order, Particles& spare) {
  std::vector<std::int32_t>& newIndex = spare.wall_ref;  // free until wall_ref's own gather
  newIndex.assign(size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) newIndex[order[i]] = std::int32_t(i);
  for (auto& w : wall_ref)
    if (w >= 0) w = newIndex[w];
  gather(pos, order, spare.pos);
  gather(vel, order, spare.vel);
  gather(p, order, spare.p);
  gather(n, order, spare.n);
  gather(kind, order, spare.kind);
  gather(surface, order, spare.surface);
  gather(wall_ref, order, spare.wall_ref);
}

void Particles::permute(const std::vector<std::int32_t>& order) {
  Particles spare;
  permute(order, spare);
}

void Particles::erase(const std::vector<std::uint8_t>& remove) {
  std::vector<std::int32_t> keep;
  keep.reserve(size());
  for (std::size_t i = 0; i < size(); ++i)
    if (!remove[i]) keep.push_back(std::int32_t(i));
  permute(keep);
}

std::size_t Particles::count(Kind k) const { return std::size_t(std::count(kind.begin(), kind.end(), k)); }

}  // namespace overmps
