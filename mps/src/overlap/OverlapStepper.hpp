#pragma once
#include <array>
#include <memory>
#include <vector>

#include "level/Level.hpp"
#include "overlap/BandModel.hpp"
#include "overlap/Exchange.hpp"
#include "overlap/ImaginaryCells.hpp"
#include "scene/Scene.hpp"

namespace overmps {

class CheckpointWriter;
class CheckpointReader;

/// Fine fluid particles from which the volume drift counts toward OverlapStats::drift_max.
inline constexpr std::size_t kDriftCountFrom = 200;

/// Wall-clock seconds of the overlap's own work per coarse step, summed over the run
/// (run.json phase_times_s.overlap; the fine level's step has its own, phase_times_s.fine).
struct OverlapTimes {
  double sample_s = 0;    ///< the coarse values at the imaginary cells, the coarse flux count
  double births_s = 0;    ///< births (the newborn get their rows at the fine step's own build)
  double removals_s = 0;  ///< removals, and the neighbour lists pruned of them
  double record_s = 0;    ///< the coarse water in the region, the history rows
};

/// The fine level's figures over a run (run.json "overlap").
struct OverlapStats {
  long substeps = 0;
  long births = 0, removals = 0;
  std::size_t fluid_initial = 0, fluid_max = 0;
  /// max |V_fine - V_coarse,region| / V_coarse,region after a coarse step, over the steps at
  /// which the fine level holds at least kDriftCountFrom fluid particles
  double drift_max = 0;
  std::vector<std::array<double, 5>> history;  ///< t, fine fluid, births, removals, drift
  /// Per history row and side of the region (Exchange): t, side, the coarse water in and out
  /// and the fine water born and removed since the last row (m3), what the fine level owes
  /// there (m3).
  std::vector<std::array<double, 7>> sides;
  OverlapTimes times;
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);
};

/// The overlapping particle technique (section 3 of the paper): a fine level in a region of the
/// tank, one-way coupled to the coarse level that fills the whole tank. The coarse level never
/// sees the fine one; after each coarse step, advance() takes the fine level over the same
/// time in sub-steps, with the coarse values at the imaginary cells (ImaginaryCells), the band
/// model (BandModel, overlap.band) in the fine step and the births and removals (Exchange)
/// around each sub-step.
class OverlapStepper {
 public:
  /// fine: the fine level, its fluid only inside the region (sim/Factory makes it).
  OverlapStepper(const Scene& scene, const Level& coarse, std::unique_ptr<Level> fine);

  struct Advanced {
    bool ok = true;             ///< false: a fine fluid speed above numerics.max_speed
    double particle_steps = 0;  ///< fine particles summed over the sub-steps
  };
  /// The fine level over the coarse step of length dt the coarse level has just taken: as many
  /// sub-steps as the fine level's Courant limit and its cap (overlap.max_dt; default
  /// time.max_dt l_f / l_c) need, the coarse values at the imaginary cells interpolated
  /// linearly in time between the start and the end of the coarse step; before each
  /// sub-step births, after it removals.
  Advanced advance(double dt);
  /// After a step that held: the fine fluid count, the drift and the history row (every
  /// 0.01 s). The largest drift is taken while the fine level holds kDriftCountFrom particles.
  void record(double time);

  const Level& fine() const { return *fine_; }
  const ImaginaryCells& cells() const { return cells_; }
  const OverlapStats& stats() const { return stats_; }
  const Exchange& exchange() const { return exchange_; }
  /// Fine water volume against the coarse water volume in the region: (V_f - V_c) / V_c.
  double volumeDrift() const;

  /// The fine level, the coarse samples and the figures.
  void save(CheckpointWriter& w) const;
  void load(CheckpointReader& r);

 private:
  /// volumeDrift() against a coarse volume already summed.
  double driftAgainst(double coarse_volume) const;
  const Level& coarse_;
  std::unique_ptr<Level> fine_;
  ImaginaryCells cells_;
  std::unique_ptr<BandModel> band_;
  Exchange exchange_;
  OverlapStats stats_;
  double dt_cap_, courant_, max_speed_;
};

}  // namespace overmps
