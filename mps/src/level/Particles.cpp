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
template <class T>
void gather(std::vector<T>& v, const std::vector<std::int32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = v[order[i]];
  v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::int32_t>& order) {
  std::vector<std::int32_t> newIndex(size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) newIndex[order[i]] = std::int32_t(i);
  gather(pos, order);
  gather(vel, order);
  gather(p, order);
  gather(n, order);
  gather(kind, order);
  gather(surface, order);
  gather(wall_ref, order);
  for (auto& w : wall_ref)
    if (w >= 0) w = newIndex[w];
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
