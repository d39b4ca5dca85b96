#include "overlap/OverlapStepper.hpp"

#include <algorithm>
#include <cmath>

#include "core/Stopwatch.hpp"
#include "output/Checkpoint.hpp"

namespace overmps {

OverlapStepper::OverlapStepper(const Scene& scene, const Level& coarse, std::unique_ptr<Level> fine)
    : coarse_(coarse),
      fine_(std::move(fine)),
      cells_(scene, coarse),
      band_(makeBand(scene, cells_)),
      exchange_(scene, cells_, coarse),
      dt_cap_(scene.overlap->max_dt > 0 ? scene.overlap->max_dt
                                        : scene.max_dt * scene.overlap->spacing / scene.spacing),
      courant_(scene.courant),
      max_speed_(scene.numerics.max_speed) {
  exchange_.trim(*fine_);
  fine_->setHooks(band_.get());
  cells_.sampleCoarse(1);
  fine_->prepare();
  stats_.fluid_max = stats_.fluid_initial = fine_->particles().count(Kind::Fluid);
}

OverlapStepper::Advanced OverlapStepper::advance(double dt) {
  Advanced a;
  auto t0 = Clock::now();
  cells_.keepStart();  // the values sampled at the end of the last step are this one's start
  cells_.sampleCoarse(1);
  exchange_.countCoarse(dt);
  stats_.times.sample_s += since(t0);
  const double umax = fine_->maxFluidSpeed();
  double dtf = std::min(dt, dt_cap_);
  if (umax > 0) dtf = std::min(dtf, courant_ * cells_.spacing() / umax);
  const int sub = std::max(1, int(std::ceil(dt / dtf - 1e-9)));
  for (int k = 1; k <= sub; ++k) {
    cells_.setTheta(double(k) / sub);
    t0 = Clock::now();
    const int born = exchange_.birth(*fine_, dt / sub);
    stats_.times.births_s += since(t0);
    stats_.births += born;
    // A dry region costs nothing: no fine water, nothing to step (its walls stand still).
    if (born == 0 && fine_->particles().count(Kind::Fluid) == 0) {
      ++stats_.substeps;
      continue;
    }
    fine_->step(dt / sub);
    t0 = Clock::now();
    stats_.removals += exchange_.removal(*fine_);
    stats_.times.removals_s += since(t0);
    ++stats_.substeps;
    a.particle_steps += double(fine_->particles().size());
    if (!(fine_->maxFluidSpeed() <= max_speed_)) {
      a.ok = false;
      break;
    }
  }
  return a;
}

double OverlapStepper::volumeDrift() const { return driftAgainst(cells_.coarseVolumeInRegion()); }

double OverlapStepper::driftAgainst(double vc) const {
  const double vf = double(fine_->particles().count(Kind::Fluid)) * std::pow(cells_.spacing(), 3);
  return vc > 0 ? (vf - vc) / vc : 0.0;
}

void OverlapStepper::record(double time) {
  const auto t0 = Clock::now();
  const auto nf = fine_->particles().count(Kind::Fluid);
  stats_.fluid_max = std::max(stats_.fluid_max, nf);
  // One pass over the coarse particles per step (record runs after every coarse step).
  const double coarse_volume = cells_.coarseVolumeInRegion();
  const double drift = driftAgainst(coarse_volume);
  // While only a trickle has entered the region the ratio means little: counted while the fine
  // level holds kDriftCountFrom particles, as issue 13's target and tools/run-figures count it
  // (a threshold on the tank's water would never count in a small region).
  if (nf >= kDriftCountFrom) stats_.drift_max = std::max(stats_.drift_max, std::abs(drift));
  if (stats_.history.empty() || time >= stats_.history.back()[0] + 0.01 - 1e-12) {
    stats_.history.push_back({time, double(nf), double(stats_.births), double(stats_.removals), drift});
    const double vc = std::pow(coarse_.spacing(), 3), vf = std::pow(cells_.spacing(), 3);
    const auto flux = exchange_.takeInterval();
    for (std::size_t s = 0; s < flux.size(); ++s)
      stats_.sides.push_back({time, double(s), double(flux[s].coarse_in) * vc, double(flux[s].coarse_out) * vc,
                              double(flux[s].fine_in) * vf, double(flux[s].fine_out) * vf, exchange_.owed()[s] * vf});
  }
  stats_.times.record_s += since(t0);
}

void OverlapStats::save(CheckpointWriter& w) const {
  w.tag("OVST");
  w.put(substeps);
  w.put(births);
  w.put(removals);
  w.put(fluid_initial);
  w.put(fluid_max);
  w.put(drift_max);
  w.put(history);
  w.put(sides);
  w.put(times);
}

void OverlapStats::load(CheckpointReader& r) {
  r.tag("OVST");
  r.get(substeps);
  r.get(births);
  r.get(removals);
  r.get(fluid_initial);
  r.get(fluid_max);
  r.get(drift_max);
  r.get(history);
  r.get(sides);
  r.get(times);
}

void OverlapStepper::save(CheckpointWriter& w) const {
  fine_->save(w);
  cells_.save(w);
  exchange_.save(w);
  stats_.save(w);
}

void OverlapStepper::load(CheckpointReader& r) {
  fine_->load(r);
  cells_.load(r);
  exchange_.load(r);
  stats_.load(r);
}

}  // namespace overmps
