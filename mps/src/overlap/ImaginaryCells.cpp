#include "overlap/ImaginaryCells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/ParticleGenerator.hpp"
#include "output/Checkpoint.hpp"
#include "overlap/CoveredLength.hpp"

namespace overmps {

ImaginaryCells::ImaginaryCells(const Scene& scene, const Level& coarse)
    : coarse_(coarse),
      region_(scene.overlap->region),
      shell_(scene.tank),
      l_f_(scene.overlap->spacing),
      chi0_(scene.overlap->chi0),
      depth_(scene.overlap->band_layers * scene.overlap->spacing),
      origin_(scene.tank.min),
      rho_g_(scene.density * scene.gravity),
      hydrostatic_sampling_(scene.overlap->hydrostatic_sampling),
      cube_crossing_(scene.overlap->crossing == OverlapCrossing::Cube) {
  const double eps = 1e-9;
  shell_.min.array() -= scene.numerics.wall_layers * l_f_;
  shell_.max.array() += scene.numerics.wall_layers * l_f_;
  for (int a = 0; a < 3; ++a) {
    lo_[a] = long(std::ceil((region_.min[a] - origin_[a]) / l_f_ - eps));
    hi_[a] = long(std::floor((region_.max[a] - origin_[a]) / l_f_ + eps));  // exclusive
  }
  // Truncated faces: region faces that are not on the tank's boundary.
  for (int a = 0; a < 3; ++a) {
    if (region_.min[a] > scene.tank.min[a] + eps) faces_.push_back({a, region_.min[a], -1});
    if (region_.max[a] < scene.tank.max[a] - eps) faces_.push_back({a, region_.max[a], +1});
  }
  GeometrySpec g{scene.tank, scene.open_top, scene.obstacles, {}, l_f_, 0, {}};
  const long nx = hi_[0] - lo_[0], ny = hi_[1] - lo_[1], nz = hi_[2] - lo_[2];
  index_.assign(std::size_t(std::max(0L, nx * ny * nz)), -1);
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Vec3 c = origin_ + Vec3(lo_[0] + i + 0.5, lo_[1] + j + 0.5, lo_[2] + k + 0.5) * l_f_;
        if (!inFluidDomain(g, c)) continue;
        double d = std::numeric_limits<double>::infinity();
        int nearest = -1;
        for (std::size_t f = 0; f < faces_.size(); ++f) {
          const double df = std::abs(c[faces_[f].axis] - faces_[f].at);
          if (df < d) d = df, nearest = int(f);
        }
        if (d >= depth_) continue;
        index_[std::size_t((k * ny + j) * nx + i)] = std::int32_t(centre_.size());
        centre_.push_back(c);
        outer_.push_back(d < l_f_);
        face_.push_back(std::int8_t(nearest));
      }
  for (int s = 0; s < 2; ++s) {
    p_[s].assign(centre_.size(), 0.0);
    chi_[s].assign(centre_.size(), 0.0);
    u_[s].assign(centre_.size(), Vec3::Zero());
  }
}

std::size_t ImaginaryCells::inflowCells() const {
  std::size_t n = 0;
  for (auto o : outer_) n += o;
  return n;
}

std::int64_t ImaginaryCells::cellOf(const Vec3& x) const {
  std::array<long, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double v = std::floor((x[a] - origin_[a]) / l_f_);
    if (!std::isfinite(v)) return -1;
    c[a] = long(v);
    if (c[a] < lo_[a] || c[a] >= hi_[a]) return -1;
  }
  const long nx = hi_[0] - lo_[0], ny = hi_[1] - lo_[1];
  return index_[std::size_t(((c[2] - lo_[2]) * ny + (c[1] - lo_[1])) * nx + (c[0] - lo_[0]))];
}

bool ImaginaryCells::nearTruncatedFace(const Vec3& x) const {
  for (const auto& f : faces_)
    if (std::abs(x[f.axis] - f.at) < depth_) return true;
  return false;
}

bool ImaginaryCells::inside(const Vec3& x) const {
  for (const auto& f : faces_)
    if (f.side * (x[f.axis] - f.at) > 0) return false;
  return true;
}

int ImaginaryCells::sideBeyond(const Vec3& x) const {
  double beyond = 0;
  int side = int(faces_.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const double d = faces_[f].side * (x[faces_[f].axis] - faces_[f].at);
    if (d > beyond) beyond = d, side = int(f);
  }
  return side;
}

void ImaginaryCells::sampleCoarse(int s) {
  const auto& parts = coarse_.particles();
  const double re = coarse_.constants().w_n.re;
  const Kernel w{re};
  const double R = 0.5 * coarse_.spacing(), r = 0.5 * l_f_;
  const double reach = std::sqrt(3.0) * (R + r);  // the farthest coarse centre whose cube touches the cell
  const double re2 = re * re, reach2 = reach * reach;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < centre_.size(); ++k) {
    const Vec3& c = centre_[k];
    double sw = 0, swp = 0, swu = 0, cover = 0;
    Vec3 su = Vec3::Zero();
    coarse_.cells().forEachWithin(parts.pos, c, std::max(re, reach), [&](std::int32_t j) {
      const double d2 = (parts.pos[j] - c).squaredNorm();
      if (d2 < re2 && parts.kind[j] != Kind::Dummy) {
        const double wj = w((parts.pos[j] - c).norm());
        sw += wj;
        swp += wj * (parts.p[j] + hydrostatic(parts.p[j], c - parts.pos[j]));
        if (parts.kind[j] == Kind::Fluid) swu += wj, su += wj * parts.vel[j];
      }
      if (d2 < reach2 && parts.kind[j] == Kind::Fluid) {
        double v = 1;
        for (int a = 0; a < 3 && v > 0; ++a) v *= coveredLength(c[a] - r, c[a] + r, parts.pos[j][a], R);
        cover += v;
      }
    });
    p_[s][k] = sw > 0 ? swp / sw : 0.0;
    u_[s][k] = swu > 0 ? Vec3(su / swu) : Vec3::Zero();
    chi_[s][k] = cover / (l_f_ * l_f_ * l_f_);
  }
}

double ImaginaryCells::coarsePressureAt(const Vec3& x) const {
  const auto& parts = coarse_.particles();
  const Kernel w{coarse_.constants().w_n.re};
  double sw = 0, swp = 0;
  coarse_.cells().forEachWithin(parts.pos, x, w.re, [&](std::int32_t j) {
    if (parts.kind[j] == Kind::Dummy) return;
    const double wj = w((parts.pos[j] - x).norm());
    sw += wj;
    swp += wj * (parts.p[j] + hydrostatic(parts.p[j], x - parts.pos[j]));
  });
  return sw > 0 ? swp / sw : 0.0;
}

double ImaginaryCells::insideFraction(const Vec3& x, double edge, int* face) const {
  double f = 1, least = 1;
  int cut = int(faces_.size());
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const auto& F = faces_[k];
    const double part = std::clamp(0.5 - F.side * (x[F.axis] - F.at) / edge, 0.0, 1.0);
    f *= part;
    if (part < least) least = part, cut = int(k);
  }
  if (face) *face = cut;
  return f;
}

double ImaginaryCells::coarseInRegion() const {
  const auto& p = coarse_.particles();
  const double lc = coarse_.spacing();
  double n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid) n += cube_crossing_ ? insideFraction(p.pos[i], lc) : double(inside(p.pos[i]));
  return n;
}

double ImaginaryCells::coarseVolumeInRegion() const { return coarseInRegion() * std::pow(coarse_.spacing(), 3); }

void ImaginaryCells::save(CheckpointWriter& w) const {
  w.tag("OVLP");
  w.put(std::uint64_t(centre_.size()));
  for (int s = 0; s < 2; ++s) {
    w.put(p_[s]);
    w.put(chi_[s]);
    w.put(u_[s]);
  }
  w.put(theta_);
}

void ImaginaryCells::load(CheckpointReader& r) {
  r.tag("OVLP");
  std::uint64_t cells;
  r.get(cells);
  r.require(cells == centre_.size(),
            std::to_string(cells) + " imaginary cells, this region has " + std::to_string(centre_.size()));
  for (int s = 0; s < 2; ++s) {
    r.get(p_[s]);
    r.get(chi_[s]);
    r.get(u_[s]);
    r.require(p_[s].size() == cells && chi_[s].size() == cells && u_[s].size() == cells,
              "imaginary-cell samples of the wrong length");
  }
  r.get(theta_);
}

}  // namespace overmps
