#include "json_path.hpp"

namespace overmps::compare {

namespace {
void walk(const nlohmann::json& node, const std::string& rest, const std::string& done, std::vector<PathMatch>& out) {
  if (rest.empty()) {
    out.push_back({done, &node});
    return;
  }
  if (!node.is_object()) return;
  auto join = [&](const std::string& k) { return done.empty() ? k : done + "." + k; };
  if (rest == "*" || rest.rfind("*.", 0) == 0) {
    std::string tail = rest.size() > 1 ? rest.substr(2) : std::string();
    for (auto it = node.begin(); it != node.end(); ++it) walk(it.value(), tail, join(it.key()), out);
    return;
  }
  // longest key k with rest == k or rest starting with k + "."
  const std::string* best = nullptr;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string& k = it.key();
    if (rest.size() < k.size() || rest.compare(0, k.size(), k) != 0) continue;
    if (rest.size() != k.size() && rest[k.size()] != '.') continue;
    if (!best || k.size() > best->size()) best = &k;
  }
  if (!best) return;
  std::string tail = rest.size() == best->size() ? std::string() : rest.substr(best->size() + 1);
  walk(node[*best], tail, join(*best), out);
}
}  // namespace

std::vector<PathMatch> resolvePath(const nlohmann::json& root, const std::string& path) {
  std::vector<PathMatch> out;
  if (path.empty()) return out;
  walk(root, path, "", out);
  return out;
}

}  // namespace overmps::compare
