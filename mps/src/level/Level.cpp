#include "level/Level.hpp"

#include <algorithm>
#include <cmath>

#include "core/Stopwatch.hpp"
#include "operators/Operators.hpp"
#include "output/Checkpoint.hpp"
#include "viscosity/WallSlip.hpp"

namespace overmps {

Level::Level(Particles particles, double spacing, const Physics& physics, const Numerics& numerics, const Box& bounds,
             Methods methods)
    : parts_(std::move(particles)),
      c_(LevelConstants::make(spacing, numerics.re_number_density, numerics.re_laplacian)),
      phys_(physics),
      num_(numerics),
      // A small skin: the lists built at r* also serve the next step's viscous term.
      cells_(bounds, std::max(c_.w_n.re, c_.w_lap.re) * 1.05),
      m_(std::move(methods)) {}

void Level::prepare() {
  rebuildNeighbors();
  densityAndSurface();
}

void Level::rebuildNeighbors() {
  list_pos_ = parts_.pos;
  list_kind_ = parts_.kind;
  indexNeighbors();
}

void Level::removeParticles(const std::vector<std::uint8_t>& remove) {
  const std::size_t n = parts_.size();
  const std::size_t rows = nl_.start.empty() ? 0 : nl_.start.size() - 1;  // the last build's particles
  renumber_.assign(n, -1);
  std::int32_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!remove[i]) renumber_[i] = kept++;
  std::size_t keptRows = 0;
  for (std::size_t i = 0; i < rows; ++i) keptRows += !remove[i];
  // The kept rows in order, each without the removed entries: sizes, their running sum, fill.
  auto& out = spareList_;
  out.start.assign(keptRows + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < rows; ++i) {
    if (remove[i]) continue;
    std::int64_t size = 0;
    for (auto j : nl_.of(i)) size += renumber_[std::size_t(j)] >= 0;
    out.start[std::size_t(renumber_[i]) + 1] = size;
  }
  for (std::size_t r = 0; r < keptRows; ++r) out.start[r + 1] += out.start[r];
  out.index.resize(std::size_t(out.start[keptRows]));
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < rows; ++i) {
    if (remove[i]) continue;
    auto w = out.start[std::size_t(renumber_[i])];
    for (auto j : nl_.of(i))
      if (renumber_[std::size_t(j)] >= 0) out.index[std::size_t(w++)] = renumber_[std::size_t(j)];
  }
  std::swap(nl_, out);
  std::size_t r = 0;
  for (std::size_t i = 0; i < rows; ++i)
    if (!remove[i]) list_pos_[r] = list_pos_[i], list_kind_[r] = list_kind_[i], need_[r] = need_[i], ++r;
  list_pos_.resize(r), list_kind_.resize(r), need_.resize(r);
  parts_.erase(remove);
  need_.resize(parts_.size(), 0);
  cells_.bin(list_pos_);
}

double Level::listDisplacement() const {
  double d2 = 0;
  const std::size_t n = std::min(list_pos_.size(), parts_.size());
  for (std::size_t i = 0; i < n; ++i) d2 = std::max(d2, (parts_.pos[i] - list_pos_[i]).squaredNorm());
  return std::sqrt(d2);
}

void Level::indexNeighbors() {
  const std::size_t n = list_pos_.size();
  cells_.bin(list_pos_);
  // Rows for the fluid and for the wall particles within reach of some fluid particle. Dry
  // walls and all dummies get no row: nothing of theirs enters the step. One build over the
  // walls of cells next to fluid, then the walls that found no fluid are dropped.
  auto& fluid = fluid_;
  auto& wall = wall_;
  fluid.resize(n);
  wall.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    fluid[i] = list_kind_[i] == Kind::Fluid;
    wall[i] = list_kind_[i] == Kind::Wall;
  }
  need_ = fluid;
  cells_.markNearSeeds(fluid, wall, need_);
  cells_.build(list_pos_, need_, nl_);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!wall[i] || !need_[i]) continue;
    bool wet = false;
    for (auto j : nl_.of(i)) wet = wet || fluid[j];
    // A dry wall keeps its (unused) row; every later loop skips particles with need_ == 0.
    if (!wet) need_[i] = 0;
  }
  listParticles(true);
}

/// The loops below run over these lists rather than over all particles with a test: a static
/// schedule then gives each thread the same number of rows, wherever the water is.
/// (After a checkpoint load the particles may outnumber the lists' build, when births came
/// after it: the rows are those of need_, and the next step lists everything again.)
void Level::listParticles(bool rows) {
  fluidIdx_.clear();
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (parts_.kind[i] == Kind::Fluid) fluidIdx_.push_back(std::int32_t(i));
  if (!rows) return;
  rowIdx_.clear();
  for (std::size_t i = 0; i < need_.size(); ++i)
    if (need_[i]) rowIdx_.push_back(std::int32_t(i));
}

StepStats Level::step(double dt) {
  StepStats st;
  auto t0 = Clock::now();
  const auto [viscous, gravity] = explicitStep(dt);
  st.energy.viscous = viscous;
  times_.explicit_s += since(t0);

  t0 = Clock::now();
  if (num_.sort_interval > 0 && steps_ % num_.sort_interval == 0) {
    cells_.bin(parts_.pos);
    parts_.permute(cells_.sortedIndices(), spare_);
  }
  rebuildNeighbors();
  times_.neighbors_s += since(t0);
  if (hooks_) hooks_->afterNeighbors(*this, dt);

  t0 = Clock::now();
  const auto before = regularise(Regulariser::Stage::BeforeDensity, dt);
  st.collisions = int(before.events);
  st.energy.collisions = before.energy;
  densityAndSurface();
  if (hooks_) hooks_->afterSurface(*this);
  times_.density_surface_s += since(t0);

  t0 = Clock::now();
  st.ppe = solvePressure(dt);
  times_.ppe_assembly_s += st.ppe.assembly_s;
  times_.ppe_solve_s += st.ppe.solve_s;
  times_.ppe_setup_s += since(t0) - st.ppe.assembly_s - st.ppe.solve_s;

  t0 = Clock::now();
  // The explicit step's O(dt^2) change under gravity is undone by the correction in still
  // water: counted with it, the pressure's share is zero at rest.
  st.energy.pressure = gravity + correct(dt);
  times_.correction_s += since(t0);

  t0 = Clock::now();
  const auto after = regularise(Regulariser::Stage::AfterCorrection, dt);
  st.regularised = after.events;
  st.energy.regularisation = after.energy;
  times_.regularisation_s += since(t0);
  ++steps_;
  return st;
}

/// Returns the viscous work, sum_i m (u_i + dv_i/2) . dv_visc,i, and the rest of the change of
/// kinetic plus potential energy (O(dt^2) per particle under gravity).
std::pair<double, double> Level::explicitStep(double dt) {
  const std::size_t n = parts_.size();
  listParticles(false);  // births and removals since the last build change the indices
  dv_.resize(n);
  // Artificial viscosity on the scale of the particles, nu_a = alpha l0 sqrt(|g| l0): a form
  // of its own (m_.viscosity, with its wall terms) and/or the Laplacian (7), the latter with
  // the walls, along their normal only, or among fluid particles only.
  const auto nuOf = [&](double alpha) { return alpha * c_.l0 * std::sqrt(phys_.gravity.norm() * c_.l0); };
  const bool ownForm = m_.viscosity != nullptr;
  const double nuLap = (ownForm ? 0.0 : nuOf(num_.artificial_viscosity)) + nuOf(num_.artificial_viscosity_laplacian);
  const bool slip = num_.artificial_viscosity_at_walls && num_.artificial_viscosity_wall_slip;
  const bool atWalls = num_.artificial_viscosity_at_walls && !slip;
  const double nu = phys_.viscosity + (atWalls ? nuLap : 0.0);
  const bool viscous = nu > 0 || nuLap > 0 || ownForm;
  // Particles born since the last build have no row yet (removeParticles).
  const std::size_t rows = nl_.start.empty() ? 0 : nl_.start.size() - 1;
  const long nf = long(fluidIdx_.size());
  double work = 0, de = 0;
#pragma omp parallel for schedule(static) reduction(+ : work)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(fluidIdx_[f]);
    Vec3 a = phys_.gravity;
    if (viscous && i < rows) {
      Vec3 av = nu * ops::laplacian(parts_.pos, parts_.vel, nl_, c_, i);
      if (ownForm) av += m_.viscosity->accel(parts_, nl_, c_, i);
      if (nuLap > 0 && !atWalls) av += nuLap * ops::laplacianAmongFluid(parts_, parts_.vel, nl_, c_, i);
      if (slip && nuLap > 0) av += nuLap * viscosity::wallSlipTerm(parts_, nl_, c_, i);
      a += av;
      work += (parts_.vel[i] + 0.5 * dt * a).dot(dt * av);
    }
    dv_[i] = dt * a;
  }
#pragma omp parallel for schedule(static) reduction(+ : de)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(fluidIdx_[f]);
    const Vec3 v1 = parts_.vel[i] + dv_[i];
    de += 0.5 * (v1.squaredNorm() - parts_.vel[i].squaredNorm()) - phys_.gravity.dot(dt * v1);
    parts_.vel[i] = v1;
    parts_.pos[i] += dt * parts_.vel[i];
  }
  return {mass() * work, mass() * (de - work)};
}

RegulariseStats Level::regularise(Regulariser::Stage stage, double dt) {
  RegulariseStats total;
  dv_.resize(parts_.size());
  dx_.resize(parts_.size());
  const std::vector<std::uint8_t>* fixed =
      stage == Regulariser::Stage::AfterCorrection && has_fixed_ ? &fixed_ : nullptr;
  for (const auto& r : m_.regularisers) {
    if (r->stage() != stage) continue;
    RegulariseContext ctx{parts_, nl_, c_, fluidIdx_, fixed, dt, mass(), phys_.gravity, dv_, dx_};
    const auto st = r->apply(ctx);
    total.events += st.events;
    total.energy += st.energy;
  }
  return total;
}

void Level::densityAndSurface() {
  // n_i = sum_j W(|r_j - r_i|), keeping each W: the positions stay put until the correction,
  // so the divergence, the PPE and the gradient read them instead of evaluating (3) again.
  pairw_.resize(nl_.index.size());
  std::fill(parts_.n.begin(), parts_.n.end(), 0.0);
  const long rows = long(rowIdx_.size());
#pragma omp parallel for schedule(static)
  for (long q = 0; q < rows; ++q) {
    const std::size_t i = std::size_t(rowIdx_[q]);
    const auto row = nl_.of(i);
    double* w = pairw_.data() + nl_.start[i];
    double s = 0;
    for (std::size_t k = 0; k < row.size(); ++k) {
      w[k] = c_.w_n((parts_.pos[row[k]] - parts_.pos[i]).norm());
      s += w[k];
    }
    parts_.n[i] = s;
  }
  std::fill(parts_.surface.begin(), parts_.surface.end(), std::uint8_t(0));
  m_.surface->detect(parts_, nl_, c_, need_);
}

PpeStats Level::solvePressure(double dt) {
  const std::size_t n = parts_.size();
  unknown_.assign(n, 0);
  source_.assign(n, 0.0);
  const bool wallRows = m_.wall->wallsAreUnknowns();
  const bool spp = num_.free_surface == FreeSurface::SpacePotential;
  for (auto i : rowIdx_)
    if ((spp || !parts_.surface[i]) && (wallRows || parts_.kind[i] == Kind::Fluid)) unknown_[i] = 1;
  // Time-scale correction: the source acts over max(dt, l0/c) (numerics.pressure_wave_speed c),
  // so that the pressure answering a velocity jump does not grow as 1/dt.
  double dtSource = dt;
  if (num_.pressure_wave_speed > 0) dtSource = std::max(dt, c_.l0 / num_.pressure_wave_speed);
  m_.source->compute(SourceInput{parts_, nl_, c_, pairw_, rowIdx_, unknown_, dtSource, phys_.density, spp}, source_);
  PpeProblem pb{parts_, nl_, c_, dt, phys_.density, unknown_, source_};
  pb.mirror_solids = m_.wall->mirrorsSolids();
  pb.hydrostatic_dummies = num_.dummies_in_ppe;
  pb.space_potential = spp ? num_.space_potential_scale : 0.0;
  pb.gravity = phys_.gravity;
  if (c_.w_lap.re == c_.w_n.re) pb.pair_weights = &pairw_;
  if (hooks_ && hooks_->ppeCorrection(*this, vweight_, vpressure_)) {
    pb.virtual_weight = &vweight_;
    pb.virtual_pressure = &vpressure_;
  }
  has_fixed_ = hooks_ && hooks_->prescribedPressure(*this, fixed_, vpressure_);
  if (has_fixed_) {
    for (std::size_t i = 0; i < n; ++i)
      if (fixed_[i]) unknown_[i] = 0, parts_.p[i] = vpressure_[i];
    pb.fixed = &fixed_;
  }
  PpeStats st = m_.pressure->solve(pb, parts_.p);
  const bool clamp = num_.clamp_negative_pressure;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (has_fixed_ && fixed_[i]) continue;
    if (!unknown_[i])
      parts_.p[i] = 0.0;
    else if (clamp && parts_.p[i] < 0)
      parts_.p[i] = 0.0;
  }
  m_.wall->assign(parts_, nl_, cells_, c_, need_, phys_.density, phys_.gravity);
  return st;
}

/// Returns the change of the fluid's kinetic plus potential energy by the correction.
double Level::correct(double dt) {
  const std::size_t n = parts_.size();
  const bool withRef = hooks_ && hooks_->gradientReference(*this, pself_, gextra_);
  const double k = dt / phys_.density;
  dv_.resize(n);
  m_.gradient->prepare(parts_, nl_, c_, pairw_, fluidIdx_);
  const long nf = long(fluidIdx_.size());
#pragma omp parallel for schedule(static)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(fluidIdx_[f]);
    if (has_fixed_ && fixed_[i]) {  // moved by the hook, not by this level's pressure
      dv_[i] = Vec3::Zero();
      continue;
    }
    const double* w = pairw_.data() + nl_.start[i];
    Vec3 g;
    if (withRef && !std::isnan(pself_[i])) {
      // A truncated boundary gives the value of the p_i slot of (5) itself: p_cell for (18),
      // -p_cell for (17).
      g = m_.gradient->withReference(parts_, nl_, c_, w, i, -pself_[i]) + gextra_[i];
    } else {
      g = m_.gradient->at(parts_, nl_, c_, w, i);
    }
    dv_[i] = -k * g;
  }
  // Applied after all gradients are known: they read the neighbours' positions.
  double de = 0;
#pragma omp parallel for schedule(static) reduction(+ : de)
  for (long f = 0; f < nf; ++f) {
    const std::size_t i = std::size_t(fluidIdx_[f]);
    const Vec3 v1 = parts_.vel[i] + dv_[i];
    de += 0.5 * (v1.squaredNorm() - parts_.vel[i].squaredNorm()) - phys_.gravity.dot(dt * dv_[i]);
    parts_.vel[i] = v1;
    parts_.pos[i] += dt * dv_[i];
  }
  return mass() * de;
}

double Level::maxFluidSpeed() const {
  double m = 0;
  const std::size_t n = parts_.size();
#pragma omp parallel for schedule(static) reduction(max : m)
  for (std::size_t i = 0; i < n; ++i)
    if (parts_.kind[i] == Kind::Fluid) {
      const double s = parts_.vel[i].squaredNorm();
      m = std::isnan(s) ? INFINITY : std::max(m, s);
    }
  return std::sqrt(m);
}

void Level::save(CheckpointWriter& w) const {
  w.tag("LEVL");
  w.put(c_.l0);
  parts_.save(w);
  w.put(steps_);
  w.put(times_);
  w.put(list_pos_);
  w.put(list_kind_);
}

void Level::load(CheckpointReader& r) {
  r.tag("LEVL");
  double l0;
  r.get(l0);
  r.require(l0 == c_.l0, "a level of spacing " + std::to_string(l0) + " m, this one has " + std::to_string(c_.l0));
  parts_.load(r);
  r.get(steps_);
  r.get(times_);
  r.get(list_pos_);
  r.get(list_kind_);
  r.require(list_kind_.size() == list_pos_.size(), "neighbour-list positions and kinds of unequal length");
  indexNeighbors();
}

}  // namespace overmps
