#include "geometry/ParticleGenerator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace overmps {

std::vector<Box> latticeCells(const std::vector<Box>& boxes, const Box& tank, double h) {
  std::vector<Box> out;
  for (const auto& b : boxes) {
    Box c;
    bool holds = true;
    for (int a = 0; a < 3; ++a) {
      // The points min + (i + 1/2) h that generateParticles puts in b: b.min - eps <= x < b.max - eps.
      const double lo = std::ceil((b.min[a] - tank.min[a]) / h - 0.5 - 1e-9);
      const double hi = std::ceil((b.max[a] - tank.min[a]) / h - 0.5 - 1e-9) - 1;
      holds = holds && hi >= lo;
      c.min[a] = tank.min[a] + lo * h;
      c.max[a] = tank.min[a] + (hi + 1) * h;
    }
    if (holds) out.push_back(c);
  }
  return out;
}

bool inFluidDomain(const GeometrySpec& spec, const Vec3& x) {
  const double eps = 1e-9 * spec.spacing;
  for (int a = 0; a < 3; ++a)
    if (!(x[a] > spec.tank.min[a] + eps && x[a] < spec.tank.max[a] - eps)) return false;
  for (const auto& o : spec.obstacles)
    if (o.containsOpen(x)) return false;
  return true;
}

namespace {

/// The wall and dummy layers of an obstacle on its own lattice (obstacle_faces; the header).
void addObstacleLayers(const GeometrySpec& spec, const Box& o, Particles& out) {
  const double eps = 1e-9 * spec.spacing;
  std::array<int, 3> n{};
  Vec3 h;
  std::array<bool, 3> lowOpen{}, highOpen{};
  for (int a = 0; a < 3; ++a) {
    const double w = o.max[a] - o.min[a];
    n[a] = std::max(1, int(std::lround(w / spec.spacing)));
    h[a] = w / n[a];
    lowOpen[a] = o.min[a] > spec.tank.min[a] + eps;
    highOpen[a] = o.max[a] < spec.tank.max[a] - eps;
  }
  // Depth of a point: 1 + its layers to the nearest face the fluid can touch, and that face.
  auto depth = [&](const std::array<int, 3>& c, int& axis, int& layer) {
    int d = std::numeric_limits<int>::max();
    for (int a = 0; a < 3; ++a) {
      if (lowOpen[a] && c[a] + 1 < d) d = c[a] + 1, axis = a, layer = 0;
      if (highOpen[a] && n[a] - c[a] < d) d = n[a] - c[a], axis = a, layer = n[a] - 1;
    }
    return d;
  };
  auto index = [&](const std::array<int, 3>& c) { return (std::size_t(c[2]) * n[1] + c[1]) * n[0] + c[0]; };
  std::vector<std::int32_t> particleAt(std::size_t(n[0]) * n[1] * n[2], -1);
  std::vector<std::pair<std::size_t, std::size_t>> refs;  // (dummy, the lattice index of its wall)
  std::array<int, 3> c{};
  for (c[2] = 0; c[2] < n[2]; ++c[2])
    for (c[1] = 0; c[1] < n[1]; ++c[1])
      for (c[0] = 0; c[0] < n[0]; ++c[0]) {
        const Vec3 x = o.min + Vec3(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5).cwiseProduct(h);
        int axis = 0, layer = 0;
        const int d = depth(c, axis, layer);
        if (d > spec.wall_layers || !spec.tank.containsOpen(x) || (spec.clip && !spec.clip->contains(x))) continue;
        out.add(x, d == 1 ? Kind::Wall : Kind::Dummy);
        particleAt[index(c)] = std::int32_t(out.size() - 1);
        if (d == 1) continue;
        auto w = c;
        w[axis] = layer;
        refs.emplace_back(out.size() - 1, index(w));
      }
  for (const auto& [dummy, wall] : refs) out.wall_ref[dummy] = particleAt[wall];
}

}  // namespace

Particles generateParticles(const GeometrySpec& spec) {
  const double h = spec.spacing;
  const int L = spec.wall_layers;
  std::array<int, 3> cnt{};
  for (int a = 0; a < 3; ++a) cnt[a] = int(std::ceil((spec.tank.max[a] - spec.tank.min[a]) / h - 1e-9)) + 2 * L;
  const std::size_t total = std::size_t(cnt[0]) * cnt[1] * cnt[2];
  auto index = [&](int i, int j, int k) { return (std::size_t(k) * cnt[1] + j) * cnt[0] + i; };
  auto point = [&](int i, int j, int k) {
    return Vec3(spec.tank.min.x() + (i - L + 0.5) * h, spec.tank.min.y() + (j - L + 0.5) * h,
                spec.tank.min.z() + (k - L + 0.5) * h);
  };
  // With obstacle_faces the obstacles' insides are left to addObstacleLayers.
  auto insideObstacle = [&](const Vec3& x) {
    return spec.obstacle_faces &&
           std::any_of(spec.obstacles.begin(), spec.obstacles.end(), [&](const Box& o) { return o.containsOpen(x); });
  };
  constexpr std::uint8_t kFar = std::numeric_limits<std::uint8_t>::max();
  std::vector<std::uint8_t> dist(total, kFar);
  for (int k = 0; k < cnt[2]; ++k)
    for (int j = 0; j < cnt[1]; ++j)
      for (int i = 0; i < cnt[0]; ++i)
        if (inFluidDomain(spec, point(i, j, k))) dist[index(i, j, k)] = 0;
  // Chebyshev dilation, one layer at a time.
  for (int layer = 1; layer <= L; ++layer) {
    for (int k = 0; k < cnt[2]; ++k)
      for (int j = 0; j < cnt[1]; ++j)
        for (int i = 0; i < cnt[0]; ++i) {
          auto& d = dist[index(i, j, k)];
          if (d != kFar) continue;
          if (insideObstacle(point(i, j, k))) continue;
          if (spec.open_top && point(i, j, k).z() >= spec.tank.max.z() - 1e-9 * h) continue;
          bool touch = false;
          for (int dk = -1; dk <= 1 && !touch; ++dk)
            for (int dj = -1; dj <= 1 && !touch; ++dj)
              for (int di = -1; di <= 1 && !touch; ++di) {
                int a = i + di, b = j + dj, c = k + dk;
                if (a < 0 || b < 0 || c < 0 || a >= cnt[0] || b >= cnt[1] || c >= cnt[2]) continue;
                touch = dist[index(a, b, c)] == layer - 1;
              }
          if (touch) d = std::uint8_t(layer);
        }
  }
  auto inFluidBlock = [&](const Vec3& x) {
    const double eps = 1e-9 * h;
    return std::any_of(spec.fluid.begin(), spec.fluid.end(), [&](const Box& b) {
      return (x.array() >= b.min.array() - eps).all() && (x.array() < b.max.array() - eps).all();
    });
  };
  auto clipped = [&](const Vec3& x) { return spec.clip && !spec.clip->contains(x); };

  Particles out;
  std::vector<std::int32_t> particleAt(total, -1);
  for (int k = 0; k < cnt[2]; ++k)
    for (int j = 0; j < cnt[1]; ++j)
      for (int i = 0; i < cnt[0]; ++i) {
        const auto id = index(i, j, k);
        const Vec3 x = point(i, j, k);
        if (dist[id] == kFar || clipped(x)) continue;
        if (dist[id] == 0) {
          if (!inFluidBlock(x)) continue;
          out.add(x, Kind::Fluid);
        } else {
          out.add(x, dist[id] == 1 ? Kind::Wall : Kind::Dummy);
        }
        particleAt[id] = std::int32_t(out.size() - 1);
      }
  // Each dummy takes the pressure of its nearest wall particle.
  for (int k = 0; k < cnt[2]; ++k)
    for (int j = 0; j < cnt[1]; ++j)
      for (int i = 0; i < cnt[0]; ++i) {
        const auto id = index(i, j, k);
        if (particleAt[id] < 0 || dist[id] < 2 || dist[id] == kFar) continue;
        double best = std::numeric_limits<double>::max();
        std::int32_t ref = -1;
        for (int dk = -L; dk <= L; ++dk)
          for (int dj = -L; dj <= L; ++dj)
            for (int di = -L; di <= L; ++di) {
              int a = i + di, b = j + dj, c = k + dk;
              if (a < 0 || b < 0 || c < 0 || a >= cnt[0] || b >= cnt[1] || c >= cnt[2]) continue;
              const auto q = index(a, b, c);
              if (dist[q] != 1 || particleAt[q] < 0) continue;
              double d2 = double(di * di + dj * dj + dk * dk);
              if (d2 < best) best = d2, ref = particleAt[q];
            }
        out.wall_ref[particleAt[id]] = ref;
      }
  if (spec.obstacle_faces)
    for (const auto& o : spec.obstacles) addObstacleLayers(spec, o, out);
  return out;
}

}  // namespace overmps
