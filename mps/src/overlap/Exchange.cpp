#include "overlap/Exchange.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "output/Checkpoint.hpp"

namespace overmps {

Exchange::Exchange(const Scene& scene, const ImaginaryCells& cells, const Level& coarse)
    : cells_(cells),
      coarse_(coarse),
      clearance_(scene.overlap->birth_clearance),
      clear_placement_(scene.overlap->birth_placement == BirthPlacement::Clear),
      flux_(scene.overlap->exchange == OverlapExchange::Flux),
      band_cells_(scene.overlap->exchange_cells == ExchangeCells::Band),
      ratio_(std::pow(scene.spacing / scene.overlap->spacing, 3)),
      owed_(cells.faces().size() + 1, 0.0),
      total_(owed_.size()),
      interval_(owed_.size()),
      inflow_(cells.size(), 0.0),
      coarse_in_region_(cells.coarseInRegion()) {}

void Exchange::book(int side, long FaceFlux::*what, double owed_change) {
  const auto s = std::size_t(side < 0 ? int(owed_.size()) - 1 : side);
  ++(total_[s].*what);
  ++(interval_[s].*what);
  owed_[s] += owed_change;
}

void Exchange::bookCoarse(int side, double parts) {
  const auto s = std::size_t(side < 0 ? int(owed_.size()) - 1 : side);
  auto what = parts > 0 ? &FaceFlux::coarse_in : &FaceFlux::coarse_out;
  total_[s].*what += std::abs(parts);
  interval_[s].*what += std::abs(parts);
  owed_[s] += ratio_ * parts;
}

std::vector<FaceFlux> Exchange::takeInterval() {
  std::vector<FaceFlux> v(interval_.size());
  std::swap(v, interval_);
  return v;
}

void Exchange::countCoarse(double dt) {
  const auto& p = coarse_.particles();
  const double lc = coarse_.spacing();
  const bool cube = cells_.cubeCrossing();
  double net = 0, now = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const Vec3 before = p.pos[i] - dt * p.vel[i];
    if (cube) {
      int faceBefore = 0, faceNow = 0;
      const double was = cells_.insideFraction(before, lc, &faceBefore);
      const double is = cells_.insideFraction(p.pos[i], lc, &faceNow);
      now += is;
      if (is == was) continue;
      bookCoarse(is > was ? faceBefore : faceNow, is - was);  // the face the cube is cut by
      net += is - was;
      continue;
    }
    const bool in = cells_.inside(p.pos[i]);
    const bool wasIn = cells_.inside(before);
    now += in;
    if (in && !wasIn) bookCoarse(cells_.sideBeyond(before), 1.0), net += 1;
    if (!in && wasIn) bookCoarse(cells_.sideBeyond(p.pos[i]), -1.0), net -= 1;
  }
  unattributed_ += (now - coarse_in_region_) - net;
  coarse_in_region_ = now;
}

namespace {
/// The 27 points of a 3 x 3 x 3 grid over a cell, l / 4 apart, the centre first, then by their
/// distance from it (overlap.birth_placement: clear).
const std::array<Vec3, 27>& placementOffsets() {
  static const auto offsets = [] {
    std::array<Vec3, 27> o;
    std::size_t n = 0;
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) o[n++] = 0.25 * Vec3(a, b, c);
    std::stable_sort(o.begin(), o.end(),
                     [](const Vec3& x, const Vec3& y) { return x.squaredNorm() < y.squaredNorm(); });
    return o;
  }();
  return offsets;
}
}  // namespace

int Exchange::birth(Level& fine, double dt) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> occupied(cells_.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    const auto c = cells_.cellOf(p.pos[i]);
    if (c >= 0) occupied[std::size_t(c)] = 1;
  }
  // The clearance: a particle just across the cell's face would otherwise get a twin.
  const double clear = clearance_ * cells_.spacing(), clear2 = clear * clear;
  const std::size_t before = p.size();
  const auto& offsets = placementOffsets();
  const std::size_t tries = clear_placement_ ? offsets.size() : 1;
  const double reach = clear + (tries > 1 ? offsets.back().norm() * cells_.spacing() : 0.0);
  // The fine bins are the last neighbour build's: particles moved since (the pressure step's
  // correction) and those added since are searched for beyond them.
  const std::size_t listed = std::min(fine.listedParticles(), before);
  const double moved = fine.listDisplacement();
  std::vector<Vec3> near;
  Vec3 at;
  // Cell k can take a birth: then `at` is where (its centre, or the first clear grid point).
  auto eligible = [&](std::size_t k) {
    if (occupied[k]) return false;
    if (!flux_ && (!cells_.outer(k) || !cells_.covered(k))) return false;
    const Vec3 centre = cells_.centre(k);
    at = centre;
    if (clear <= 0) return true;
    near.clear();
    fine.cells().forEachWithin(p.pos, centre, reach + moved, [&](std::int32_t j) {
      if (std::size_t(j) < listed && p.kind[j] == Kind::Fluid) near.push_back(p.pos[j]);
    });
    for (std::size_t j = listed; j < p.size(); ++j)
      if (p.kind[j] == Kind::Fluid && (p.pos[j] - centre).norm() < reach) near.push_back(p.pos[j]);
    for (std::size_t t = 0; t < tries; ++t) {
      const Vec3 x = centre + cells_.spacing() * offsets[t];
      if (std::none_of(near.begin(), near.end(), [&](const Vec3& y) { return (y - x).squaredNorm() < clear2; })) {
        at = x;
        return true;
      }
    }
    return false;
  };
  auto bear = [&](std::size_t k) {
    p.add(at, Kind::Fluid, cells_.uCell(k));
    p.p.back() = cells_.pCell(k);
    book(cells_.face(k), &FaceFlux::fine_in, -1.0);
  };
  int n = 0;
  if (!flux_) {
    for (std::size_t k = 0; k < cells_.size(); ++k)
      if (eligible(k)) bear(k), ++n;
    return n;
  }
  const auto& faces = cells_.faces();
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    if (!cells_.outer(k)) continue;
    const auto& f = faces[std::size_t(cells_.face(k))];
    const double inward = -f.side * cells_.uCell(k)[f.axis];
    inflow_[k] = std::clamp(inflow_[k] + cells_.chi(k) * std::max(0.0, inward) * dt / cells_.spacing(), -1.0, 2.0);
  }
  std::vector<std::size_t> order, inner;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (owed_[f] < 0.5) continue;
    order.clear(), inner.clear();
    for (std::size_t k = 0; k < cells_.size(); ++k)
      if (std::size_t(cells_.face(k)) == f && !occupied[k]) {
        const bool anyCover = cells_.outer(k) || band_cells_;  // else only covered band holes
        if (anyCover ? cells_.chi(k) > 0 : cells_.covered(k)) (cells_.outer(k) ? order : inner).push_back(k);
      }
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return inflow_[a] > inflow_[b]; });
    // What the inflow cells cannot take (a sparse coarse front covers few of them) goes into
    // the holes of the band behind them, nearest to F first.
    const auto& face = faces[f];
    auto depth = [&](std::size_t k) { return std::abs(cells_.centre(k)[face.axis] - face.at); };
    std::stable_sort(inner.begin(), inner.end(), [&](auto a, auto b) { return depth(a) < depth(b); });
    order.insert(order.end(), inner.begin(), inner.end());
    for (auto k : order) {
      if (owed_[f] < 0.5) break;
      if (!eligible(k)) continue;
      bear(k);
      if (cells_.outer(k)) inflow_[k] -= 1.0;
      ++n;
    }
  }
  return n;
}

int Exchange::removal(Level& fine) {
  auto& p = fine.particles();
  std::vector<std::uint8_t> out(p.size(), 0);
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::Fluid) continue;
    // flux: a particle in a wall stays the fine level's to push back (as a uniform run's does)
    // unless it went through; cells, the method before: every particle outside the box goes.
    if (flux_ ? cells_.inside(p.pos[i]) && !cells_.pastWalls(p.pos[i]) : cells_.region().contains(p.pos[i])) continue;
    out[i] = 1, ++n;
    book(cells_.sideBeyond(p.pos[i]), &FaceFlux::fine_out, 1.0);
  }
  if (flux_) {
    // The fine level holds more than the coarse flux through F brought: the particles in F's
    // band go, nearest to F first (exchange_cells: inflow, only those in F's covered inflow
    // cells, which a thin coarse layer leaving through F does not cover).
    const auto& faces = cells_.faces();
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (owed_[f] > -0.5) continue;
      near.clear();
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.kind[i] != Kind::Fluid || out[i]) continue;
        const auto c = cells_.cellOf(p.pos[i]);
        if (c < 0) continue;
        const auto k = std::size_t(c);
        if (std::size_t(cells_.face(k)) != f || (!band_cells_ && !(cells_.outer(k) && cells_.covered(k)))) continue;
        near.emplace_back(std::abs(p.pos[i][faces[f].axis] - faces[f].at), i);
      }
      std::sort(near.begin(), near.end());
      for (const auto& [d, i] : near) {
        if (owed_[f] > -0.5) break;
        out[i] = 1, ++n;
        book(int(f), &FaceFlux::fine_out, 1.0);
      }
    }
  }
  if (n > 0) fine.removeParticles(out);
  return n;
}

void Exchange::trim(Level& fine) {
  removal(fine);
  std::fill(owed_.begin(), owed_.end(), 0.0);
  std::fill(total_.begin(), total_.end(), FaceFlux{});
  std::fill(interval_.begin(), interval_.end(), FaceFlux{});
}

void Exchange::save(CheckpointWriter& w) const {
  w.tag("EXCH");
  w.put(owed_);
  w.put(total_);
  w.put(interval_);
  w.put(inflow_);
  w.put(coarse_in_region_);
  w.put(unattributed_);
}

void Exchange::load(CheckpointReader& r) {
  r.tag("EXCH");
  const std::size_t sides = owed_.size(), cells = inflow_.size();
  r.get(owed_);
  r.get(total_);
  r.get(interval_);
  r.get(inflow_);
  r.get(coarse_in_region_);
  r.get(unattributed_);
  r.require(owed_.size() == sides && total_.size() == sides && interval_.size() == sides && inflow_.size() == cells,
            "the exchange's books are for another region");
}

}  // namespace overmps
