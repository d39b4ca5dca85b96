#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "core/Types.hpp"
#include "scene/SceneError.hpp"

namespace overmps {

/// Reads typed values from a scene's YAML tree with the file name and the key path at hand, so
/// that every error names file, line and key. A value that a `--set` override put there is
/// blamed on the override, not on a line of the file.
class SceneReader {
 public:
  explicit SceneReader(std::string file) : file_(std::move(file)) {}

  /// Records that `key` (scene spelling: fluid[0].max) was set by `--set spec`.
  void overridden(const std::string& key, const std::string& spec) { set_.emplace_back(key, spec); }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& msg) const;
  /// `line` 1-based; 0 when unknown.
  [[noreturn]] void failAt(int line, const std::string& key, const std::string& msg) const;

  /// Rejects keys of `map` that are not in `allowed` (suggesting the nearest allowed one),
  /// keys given twice and keys that are not plain names.
  void checkKeys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed) const;
  void require(const YAML::Node& map, const std::string& path, const std::string& key) const;

  double number(const YAML::Node& n, const std::string& key) const;  ///< finite
  double positive(const YAML::Node& n, const std::string& key) const;
  double nonNegative(const YAML::Node& n, const std::string& key) const;
  double inRange(const YAML::Node& n, const std::string& key, double lo, double hi) const;  ///< [lo, hi]
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const;
  bool boolean(const YAML::Node& n, const std::string& key) const;
  std::string string(const YAML::Node& n, const std::string& key) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, std::size_t count) const;
  Vec3 vec3(const YAML::Node& n, const std::string& key) const;
  /// {min: [x, y, z], max: [x, y, z]} with max > min on every axis; `extra`: other keys the
  /// mapping may hold (read by the caller).
  Box box(const YAML::Node& n, const std::string& key, const std::vector<std::string>& extra = {}) const;

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::pair<std::string, std::string>> set_;  // (key, --set spec)
};

}  // namespace overmps
