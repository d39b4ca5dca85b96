#include "scene/SceneReader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace overmps {
namespace {

/// Edit distance, for "did you mean" suggestions on misspelt keys.
int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = int(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = int(i);
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// True when `key` is `path` or lies below it (path.x, path[i]).
bool within(const std::string& key, const std::string& path) {
  return key.compare(0, path.size(), path) == 0 &&
         (key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[');
}

/// True when s is well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool validUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (n < 0 || i + n >= s.size()) return false;
    unsigned cp = n == 0 ? c : c & (0x3f >> n);
    for (int k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d >> 6) != 0x2) return false;
      cp = (cp << 6) | (d & 0x3f);
    }
    static const unsigned least[] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n + 1;
  }
  return true;
}

int lineOf(const YAML::Node& node) { return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

}  // namespace

void SceneReader::failAt(int line, const std::string& key, const std::string& msg) const {
  for (const auto& [path, spec] : set_)
    if (within(key, path)) throw SceneError(file_ + " (--set " + spec + ")", 0, key, msg);
  // The value is the file's, but an override below it may be what made it wrong.
  std::string m = msg;
  for (const auto& [path, spec] : set_)
    if (within(path, key)) m += " (after --set " + spec + ")";
  throw SceneError(line > 0 ? file_ : file_ + " (or a --set override)", line, key, m);
}

void SceneReader::fail(const YAML::Node& node, const std::string& key, const std::string& msg) const {
  failAt(lineOf(node), key, msg);
}

void SceneReader::checkKeys(const YAML::Node& map, const std::string& path,
                            const std::vector<std::string>& allowed) const {
  if (!map.IsMap()) fail(map, path, "expected a mapping");
  std::map<std::string, int> seen;  // key -> line
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int line = lineOf(it->first);
    if (!it->first.IsScalar()) failAt(line, path, "a key must be a plain name");
    const auto& key = it->first.Scalar();
    if (auto [at, fresh] = seen.emplace(key, line); !fresh)
      failAt(line, join(path, key), "given twice (first at line " + std::to_string(at->second) + ")");
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string best;
    int bestD = 3;
    for (const auto& a : allowed) {
      int d = editDistance(key, a);
      if (d < bestD) bestD = d, best = a;
    }
    std::string msg = "unknown key";
    if (!best.empty()) {
      msg += " (did you mean '" + best + "'?)";
    } else {
      msg += "; allowed here:";
      for (const auto& a : allowed) msg += " " + a;
    }
    failAt(line, join(path, key), msg);
  }
}

void SceneReader::require(const YAML::Node& map, const std::string& path, const std::string& key) const {
  if (!map[key]) fail(map, join(path, key), "missing required key");
}

double SceneReader::number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, key, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(n, key, "must be finite, got '" + n.Scalar() + "'");
  return v;
}

double SceneReader::positive(const YAML::Node& n, const std::string& key) const {
  double v = number(n, key);
  if (!(v > 0)) fail(n, key, "must be positive, got " + n.Scalar());
  return v;
}

double SceneReader::nonNegative(const YAML::Node& n, const std::string& key) const {
  double v = number(n, key);
  if (v < 0) fail(n, key, "must not be negative, got " + n.Scalar());
  return v;
}

double SceneReader::inRange(const YAML::Node& n, const std::string& key, double lo, double hi) const {
  const double v = number(n, key);
  if (!(v >= lo && v <= hi)) {
    std::ostringstream m;
    m << "must be in [" << lo << ", " << hi << "], got " << n.Scalar();
    fail(n, key, m.str());
  }
  return v;
}

int SceneReader::integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
  if (!n.IsScalar()) fail(n, key, "expected an integer");
  int v;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    fail(n, key, "expected an integer, got '" + n.Scalar() + "'");
  }
  if (v < lo || v > hi) fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

bool SceneReader::boolean(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, key, "expected true or false, got '" + n.Scalar() + "'");
  }
}

std::string SceneReader::string(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected a string");
  const std::string& v = n.Scalar();
  // Names end up in run.json, probes.csv and the log: text on one line.
  if (!validUtf8(v)) fail(n, key, "is not valid UTF-8 text");
  if (std::any_of(v.begin(), v.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
    fail(n, key, "must be one line without control characters");
  return v;
}

std::vector<double> SceneReader::numbers(const YAML::Node& n, const std::string& key, std::size_t count) const {
  if (!n.IsSequence() || n.size() != count) fail(n, key, "expected a list of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], key + "[" + std::to_string(i) + "]"));
  return v;
}

Vec3 SceneReader::vec3(const YAML::Node& n, const std::string& key) const {
  auto v = numbers(n, key, 3);
  return {v[0], v[1], v[2]};
}

Box SceneReader::box(const YAML::Node& n, const std::string& key, const std::vector<std::string>& extra) const {
  std::vector<std::string> allowed{"min", "max"};
  allowed.insert(allowed.end(), extra.begin(), extra.end());
  checkKeys(n, key, allowed);
  require(n, key, "min");
  require(n, key, "max");
  Box b{vec3(n["min"], key + ".min"), vec3(n["max"], key + ".max")};
  for (int a = 0; a < 3; ++a)
    if (!(b.max[a] > b.min[a])) fail(n, key, "max must exceed min on every axis");
  return b;
}

}  // namespace overmps
