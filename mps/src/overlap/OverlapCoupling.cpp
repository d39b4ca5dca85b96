#include "overlap/OverlapCoupling.hpp"

#include <cmath>
#include <limits>

#include "geometry/ParticleGenerator.hpp"
#include "output/Checkpoint.hpp"
#include "overlap/CoveredLength.hpp"

namespace overmps {

OverlapCoupling::OverlapCoupling(const Scene& scene, const Level& coarse)
    : coarse_(coarse),
      region_(scene.overlap->region),
      l_f_(scene.overlap->spacing),
      chi0_(scene.overlap->chi0),
      clearance_(scene.overlap->birth_clearance),
      difference_gradient_(scene.overlap->gradient == BandGradient::Difference),
      virtual_at_centroid_(scene.overlap->virtual_neighbour == VirtualNeighbour::Centroid),
      buffer_(scene.overlap->band == Band::Buffer),
      depth_(scene.overlap->band_layers * scene.overlap->spacing),
      origin_(scene.tank.min),
      rho_g_(scene.density * scene.gravity),
      hydrostatic_sampling_(scene.overlap->hydrostatic_sampling),
      band_shift_(scene.density * scene.gravity.norm() * scene.overlap->band_pressure_shift) {
  const double eps = 1e-9;
  for (int a = 0; a < 3; ++a) {
    lo_[a] = long(std::ceil((region_.min[a] - origin_[a]) / l_f_ - eps));
    hi_[a] = long(std::floor((region_.max[a] - origin_[a]) / l_f_ + eps));  // exclusive
  }
  // Truncated faces: region faces that are not on the tank's boundary.
  std::vector<std::pair<int, double>> faces;  // (axis, coordinate)
  for (int a = 0; a < 3; ++a) {
    if (region_.min[a] > scene.tank.min[a] + eps) faces.emplace_back(a, region_.min[a]);
    if (region_.max[a] < scene.tank.max[a] - eps) faces.emplace_back(a, region_.max[a]);
  }
  faces_ = faces;
  GeometrySpec g{scene.tank, scene.open_top, scene.obstacles, {}, l_f_, 0, {}};
  const long nx = hi_[0] - lo_[0], ny = hi_[1] - lo_[1], nz = hi_[2] - lo_[2];
  band_.assign(std::size_t(std::max(0L, nx * ny * nz)), -1);
  const double depth = depth_;
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i) {
        const Vec3 c = origin_ + Vec3(lo_[0] + i + 0.5, lo_[1] + j + 0.5, lo_[2] + k + 0.5) * l_f_;
        if (!inFluidDomain(g, c)) continue;
        double d = std::numeric_limits<double>::infinity();
        for (const auto& [a, x] : faces) d = std::min(d, std::abs(c[a] - x));
        if (d >= depth) continue;
        band_[std::size_t((k * ny + j) * nx + i)] = std::int32_t(centre_.size());
        centre_.push_back(c);
        outer_.push_back(d < l_f_);
      }
  for (int s = 0; s < 2; ++s) {
    p_[s].assign(centre_.size(), 0.0);
    chi_[s].assign(centre_.size(), 0.0);
    u_[s].assign(centre_.size(), Vec3::Zero());
  }
}

std::size_t OverlapCoupling::inflowCells() const {
  std::size_t n = 0;
  for (auto o : outer_) n += o;
  return n;
}

std::int64_t OverlapCoupling::cellOf(const Vec3& x) const {
  std::array<long, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double v = std::floor((x[a] - origin_[a]) / l_f_);
    if (!std::isfinite(v)) return -1;
    c[a] = long(v);
    if (c[a] < lo_[a] || c[a] >= hi_[a]) return -1;
  }
  const long nx = hi_[0] - lo_[0], ny = hi_[1] - lo_[1];
  return band_[std::size_t(((c[2] - lo_[2]) * ny + (c[1] - lo_[1])) * nx + (c[0] - lo_[0]))];
}

double OverlapCoupling::coveredFraction(const Level& coarse, const Vec3& c, double l_f) {
  const auto& parts = coarse.particles();
  const double R = 0.5 * coarse.spacing(), r = 0.5 * l_f;
  double cover = 0;
  coarse.cells().forEachWithin(parts.pos, c, std::sqrt(3.0) * (R + r), [&](std::int32_t j) {
    if (parts.kind[j] != Kind::Fluid) return;
    double v = 1;
    for (int a = 0; a < 3 && v > 0; ++a) v *= coveredLength(c[a] - r, c[a] + r, parts.pos[j][a], R);
    cover += v;
  });
  return cover / (l_f * l_f * l_f);
}

void OverlapCoupling::sampleCoarse(int s) {
  const auto& parts = coarse_.particles();
  const double re = coarse_.constants().w_n.re;
  const Kernel w{re};
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < centre_.size(); ++k) {
    const Vec3& c = centre_[k];
    double sw = 0, swp = 0, swu = 0;
    Vec3 su = Vec3::Zero();
    coarse_.cells().forEachWithin(parts.pos, c, re, [&](std::int32_t j) {
      if (parts.kind[j] == Kind::Dummy) return;
      const double wj = w((parts.pos[j] - c).norm());
      sw += wj;
      swp += wj * (parts.p[j] + hydrostatic(parts.p[j], c - parts.pos[j]));
      if (parts.kind[j] == Kind::Fluid) swu += wj, su += wj * parts.vel[j];
    });
    p_[s][k] = sw > 0 ? swp / sw : 0.0;
    u_[s][k] = swu > 0 ? Vec3(su / swu) : Vec3::Zero();
    chi_[s][k] = coveredFraction(coarse_, c, l_f_);
  }
}

int OverlapCoupling::removal(Level& fine) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> out(p.size(), 0);
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && !region_.contains(p.pos[i])) out[i] = 1, ++n;
  if (n > 0) p.erase(out);
  return n;
}

int OverlapCoupling::birth(Level& fine) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> occupied(centre_.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto c = cellOf(p.pos[i]);
    if (c >= 0) occupied[std::size_t(c)] = 1;
  }
  // A birth also needs clearance: no fine fluid particle nearer than clearance * l_f to the
  // cell centre (a particle just across the cell's face would otherwise get a twin).
  const double clear = clearance_ * l_f_;
  int n = 0;
  const std::size_t before = p.size();
  for (std::size_t k = 0; k < centre_.size(); ++k) {
    if (!outer_[k] || occupied[k] || !(chi(k) > chi0_)) continue;
    bool near = false;
    if (clear > 0) {
      fine.cells().forEachWithin(p.pos, centre_[k], clear, [&](std::int32_t j) {
        near = near || (std::size_t(j) < before && p.kind[j] == Kind::Fluid);
      });
      for (std::size_t j = before; j < p.size() && !near; ++j) near = (p.pos[j] - centre_[k]).norm() < clear;
    }
    if (near) continue;
    p.add(centre_[k], Kind::Fluid, (1 - theta_) * u_[0][k] + theta_ * u_[1][k]);
    p.p.back() = pCell(k);
    ++n;
  }
  return n;
}

/// Buffer band: a fluid particle that started the step at x^n = r* - dt u* in a covered cell
/// k moves with that cell's coarse velocity instead: u = u_k, r = x^n + dt u_k.
void OverlapCoupling::afterNeighbors(Level& level, double dt) {
  if (!buffer_) return;
  auto& p = level.particles();
  moved_.assign(p.size(), -1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const Vec3 start = p.pos[i] - dt * p.vel[i];
    const auto k = cellOf(start);
    if (k < 0 || !(chi(std::size_t(k)) > chi0_)) continue;
    p.vel[i] = (1 - theta_) * u_[0][std::size_t(k)] + theta_ * u_[1][std::size_t(k)];
    p.pos[i] = start + dt * p.vel[i];
    moved_[i] = std::int32_t(k);
  }
}

void OverlapCoupling::afterSurface(Level& level) {
  auto& p = level.particles();
  const auto& active = level.active();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!active[i] || p.kind[i] == Kind::Dummy) continue;
    if (buffer_ && moved_[i] >= 0) {
      p.surface[i] = 0;
      continue;
    }
    const auto c = cellOf(p.pos[i]);
    if (c >= 0) p.surface[i] = !(chi(std::size_t(c)) > chi0_);
  }
}

bool OverlapCoupling::prescribedPressure(const Level& level, std::vector<std::uint8_t>& fixed,
                                         std::vector<double>& value) {
  if (!buffer_) return false;
  const auto& p = level.particles();
  const auto& active = level.active();
  fixed.assign(p.size(), 0);
  value.assign(p.size(), 0.0);
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == Kind::Fluid && moved_[i] >= 0) {
      const auto k = std::size_t(moved_[i]);
      const double pc = pCell(k);
      value[i] = bandValue(pc + hydrostatic(pc, p.pos[i] - centre_[k]));
      fixed[i] = 1;
      any = true;
    } else if (p.kind[i] == Kind::Wall && active[i]) {
      // A fine wall within the band's depth of a truncated face misses the fluid beyond it.
      bool near = false;
      for (const auto& [a, x] : faces_) near = near || std::abs(p.pos[i][a] - x) < depth_;
      if (!near) continue;
      value[i] = bandValue(coarsePressureAt(p.pos[i]));
      fixed[i] = 1;
      any = true;
    }
  }
  return any;
}

double OverlapCoupling::coarsePressureAt(const Vec3& x) const {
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

/// The missing part of particle i's neighbourhood under kernel w: its weight n0 - sum_j W_ij
/// and its weighted centroid, offset delta = -sum_j r_ij W_ij / (n0 - sum_j W_ij) from x_i
/// (a full lattice has sum_j r_ij W_ij = 0).
static double missingPart(const Particles& p, const NeighborList& nl, const Kernel& w, double n0,
                          std::size_t i, Vec3& delta) {
  double n = 0;
  Vec3 s = Vec3::Zero();
  for (auto j : nl.of(i)) {
    const Vec3 r = p.pos[j] - p.pos[i];
    const double wj = w(r.norm());
    n += wj;
    s += wj * r;
  }
  const double m = n0 - n;
  delta = m > 1e-9 * n0 ? Vec3(-s / m) : Vec3::Zero();
  return std::max(0.0, m);
}

bool OverlapCoupling::ppeCorrection(const Level& level, std::vector<double>& weight,
                                    std::vector<double>& p_cell) {
  if (buffer_) return false;
  const auto& p = level.particles();
  const auto& nl = level.neighbors();
  const auto& c = level.constants();
  weight.assign(p.size(), 0.0);
  p_cell.assign(p.size(), 0.0);
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid || p.surface[i]) continue;
    const auto k = cellOf(p.pos[i]);
    if (k < 0) continue;
    Vec3 delta;
    weight[i] = missingPart(p, nl, c.w_lap, c.n0_lap, i, delta);
    // (16) puts the virtual neighbour at the cell centre; at the centroid of the missing part
    // of the kernel it makes the corrected Laplacian exact for a linear pressure.
    p_cell[i] = virtual_at_centroid_ ? coarsePressureAt(p.pos[i] + delta) : pCell(std::size_t(k));
    any = true;
  }
  return any;
}

bool OverlapCoupling::gradientReference(const Level& level, std::vector<double>& p_self,
                                        std::vector<Vec3>& extra) {
  if (buffer_) return false;
  const auto& p = level.particles();
  const auto& nl = level.neighbors();
  const auto& c = level.constants();
  p_self.assign(p.size(), std::numeric_limits<double>::quiet_NaN());
  extra.assign(p.size(), Vec3::Zero());
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto k = cellOf(p.pos[i]);
    if (k < 0) continue;
    any = true;
    if (!virtual_at_centroid_) {
      // (18): p_j + p_cell; (17): p_j - p_cell, i.e. p_self = -p_cell in the conservative form.
      p_self[i] = difference_gradient_ ? -pCell(std::size_t(k)) : pCell(std::size_t(k));
      continue;
    }
    // (4) over the neighbours present, plus the missing part as one virtual neighbour at its
    // centroid carrying the coarse pressure there: first-order along the cut's normal.
    p_self[i] = -p.p[i];
    Vec3 delta;
    const double m = missingPart(p, nl, c.w_n, c.n0, i, delta);
    const double d2 = delta.squaredNorm();
    if (m > 0 && d2 > 0)
      extra[i] = LevelConstants::d / c.n0 * (coarsePressureAt(p.pos[i] + delta) - p.p[i]) / d2 * m * delta;
  }
  return any;
}

double OverlapCoupling::coarseVolumeInRegion() const {
  const auto& p = coarse_.particles();
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::Fluid && region_.contains(p.pos[i])) ++n;
  return double(n) * std::pow(coarse_.spacing(), 3);
}

void OverlapCoupling::save(CheckpointWriter& w) const {
  w.tag("OVLP");
  w.put(std::uint64_t(centre_.size()));
  for (int s = 0; s < 2; ++s) {
    w.put(p_[s]);
    w.put(chi_[s]);
    w.put(u_[s]);
  }
  w.put(theta_);
}

void OverlapCoupling::load(CheckpointReader& r) {
  r.tag("OVLP");
  std::uint64_t cells;
  r.get(cells);
  r.require(cells == centre_.size(), std::to_string(cells) + " imaginary cells, this region has " +
                                         std::to_string(centre_.size()));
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
