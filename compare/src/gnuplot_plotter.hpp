#pragma once
// PNG plots drawn by gnuplot run as a subprocess on generated scripts. Every plot `NAME`
// leaves NAME.gp, its data files NAME*.dat and NAME.png in the plot directory.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "depth_map.hpp"
#include "time_series.hpp"

namespace overmps::compare {

class GnuplotPlotter {
 public:
  explicit GnuplotPlotter(std::filesystem::path dir);

  /// Several signals on one axis (one data file each). Returns the PNG file name.
  std::string timeHistory(const std::string& name, const std::string& title, const std::string& ylabel,
                          const std::vector<std::pair<std::string, const TimeSeries*>>& series,
                          std::optional<std::pair<double, double>> xrange = std::nullopt);

  /// A depth map (or difference) as an image; `symmetric` centres the colour range on 0.
  std::string depthMap(const std::string& name, const std::string& title, const DepthMap& m, bool symmetric);

  struct Point {
    std::string label;
    double x, y;
  };
  /// Labelled points, x on a log axis when `logx`, with their Pareto front (NAME-front.dat).
  std::string scatter(const std::string& name, const std::string& title, const std::string& xlabel,
                      const std::string& ylabel, const std::vector<Point>& pts, bool logx);

  /// Runs gnuplot on every script written so far. False (with errors()) if gnuplot is missing
  /// or a script failed; the scripts and data stay.
  bool render();
  const std::vector<std::string>& errors() const { return errors_; }
  const std::filesystem::path& dir() const { return dir_; }

  /// The points no other point beats in both x and y (smaller is better), by increasing x.
  static std::vector<Point> paretoFront(std::vector<Point> pts);

  /// A label made safe for file names.
  static std::string safe(const std::string& s);

 private:
  std::string terminal();
  std::filesystem::path dir_;
  std::vector<std::string> scripts_;
  std::vector<std::string> errors_;
};

}  // namespace overmps::compare
