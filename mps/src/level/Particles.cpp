#include "level/Particles.hpp"

#include <algorithm>

#include "output/Checkpoint.hpp"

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

void Particles::save(CheckpointWriter& w) const {
  w.tag("PART");
  w.put(pos);
  w.put(vel);
  w.put(p);
  w.put(n);
  w.put(kind);
  w.put(surface);
  w.put(wall_ref);
}

void Particles::load(CheckpointReader& r) {
  r.tag("PART");
  r.get(pos);
  r.get(vel);
  r.get(p);
  r.get(n);
  r.get(kind);
  r.get(surface);
  r.get(wall_ref);
  const std::size_t m = pos.size();
  r.require(vel.size() == m && p.size() == m && n.size() == m && kind.size() == m && surface.size() == m &&
                wall_ref.size() == m,
            "particle arrays of unequal length");
  for (auto k : kind) r.require(std::uint8_t(k) <= std::uint8_t(Kind::Dummy), "a particle of unknown kind");
  for (auto w : wall_ref) r.require(w >= -1 && w < std::int32_t(m), "a dummy refers to a particle that does not exist");
}

}  // namespace overmps
