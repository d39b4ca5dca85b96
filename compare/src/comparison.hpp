#pragma once
// The comparison itself: loads the inputs (MPS runs, VOF case, experiment), computes every
// metric into one JSON document (the content of metrics.json) and draws the plots.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <memory>

#include "depth_map.hpp"
#include "particle_frames.hpp"
#include "run_info_reader.hpp"
#include "signal_metrics.hpp"
#include "surface_distance.hpp"
#include "time_series.hpp"
#include "vof_case_reader.hpp"

namespace overmps::compare {

struct MpsRunSpec {
  std::filesystem::path dir;
  std::string label;  ///< empty: scene name, else directory name
};

/// Parses `DIR[:LABEL]` (split at the last ':' when what follows holds no '/'); --mps and --vof.
MpsRunSpec parseMpsSpec(const std::string& arg);

struct CompareOptions {
  std::vector<MpsRunSpec> mps;
  std::optional<std::filesystem::path> vof;  ///< the VOF reference (vs_vof)
  std::vector<MpsRunSpec> more_vof;          ///< further VOF cases: vs the experiment only
  std::optional<std::filesystem::path> exp;
  std::filesystem::path out;
  std::vector<double> surface_times{0.56};
  double depth_cell = 0.04;
  MetricParams params;
  bool plots = true;
  nlohmann::json provenance;  ///< of this invocation (metrics.json `provenance`); null: left out
};

struct MpsRun {
  std::string label;
  std::filesystem::path dir;
  RunInfo info;
  std::map<std::string, TimeSeries> probes;
  std::vector<PvdEntry> frames;
  std::vector<std::string> missing;
};

struct PlotRef {
  std::string section;  ///< "pressure", "height", "depth", "runtime"
  std::string title;
  std::string file;  ///< relative to the report directory
};

class Comparison {
 public:
  explicit Comparison(CompareOptions opt);

  /// Reads every input; throws InputError on a bad one (missing --mps directory or run files,
  /// malformed files). A missing experiment file or VOF output is noted, not an error.
  void load();

  /// Computes metrics.json's content (after load()).
  const nlohmann::json& compute();

  /// Writes the gnuplot data, scripts and PNGs into out/plots (after compute()).
  void plot();

  const nlohmann::json& metrics() const { return metrics_; }
  const std::vector<PlotRef>& plots() const { return plots_; }
  const std::vector<MpsRun>& runs() const { return runs_; }
  const std::optional<VofCase>& vof() const { return vof_; }
  const std::optional<std::map<std::string, TimeSeries>>& experiment() const { return exp_; }

 private:
  void surfaceMetrics(MpsRun& run, nlohmann::json& out);
  ParticleFrame readRunFrame(const MpsRun& run, const PvdEntry& frame) const;
  /// `vs_reference` of a surface time: the distance between this run's free surface (its fine
  /// level's) and the uniform fine run's inside `region` (particleSurface, surfaceGap).
  nlohmann::json referenceGap(const MpsRun& run, const ParticleFrame& f, const Box& region, const MpsRun& owner,
                              double t);
  CompareOptions opt_;
  std::vector<MpsRun> runs_;
  std::optional<VofCase> vof_;
  std::map<std::string, VofCase> vof_more_;  ///< by label
  std::optional<std::map<std::string, TimeSeries>> exp_;
  std::string exp_sha256_;
  nlohmann::json metrics_;
  std::vector<PlotRef> plots_;
  struct DepthSet {
    std::string key, label;
    DepthMap mps, vof, diff;
  };
  std::vector<DepthSet> depth_;
  struct VofSurf {
    vtkSmartPointer<vtkPolyData> pd;
    std::shared_ptr<SurfaceDistance> dist;
  };
  std::map<std::string, VofSurf> surf_cache_;                         ///< per isosurface file
  std::map<std::string, std::shared_ptr<ParticleFrame>> ref_frames_;  ///< reference frames, per file
};

/// Names of pressure (P<digits>) and height (H<digits>) probes.
bool isPressureProbe(const std::string& name);
bool isHeightProbe(const std::string& name);

/// Key of a surface time in metrics.json ("0.56").
std::string timeKey(double t);

}  // namespace overmps::compare
