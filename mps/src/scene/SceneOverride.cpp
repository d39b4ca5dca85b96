#include "scene/SceneOverride.hpp"

#include <sstream>
#include <vector>

#include "scene/SceneError.hpp"

namespace overmps {

std::string applyOverride(YAML::Node root, const std::string& spec, const std::string& file) {
  const std::string where = file + " (--set " + spec + ")";
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError(where, 0, "", "expected key.path=value");
  const std::string path = spec.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw SceneError(where, 0, path, "value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw SceneError(where, 0, path, "empty part in the key path");
    parts.push_back(p);
  }
  std::string key;
  YAML::Node node = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      if (p.find_first_not_of("0123456789") != std::string::npos || p.size() > 9)
        throw SceneError(where, 0, path, "'" + p + "' indexes a list: use a number");
      const std::size_t idx = std::stoul(p);
      if (idx >= node.size()) throw SceneError(where, 0, path, "index " + p + " out of range");
      key += "[" + p + "]";
      if (last)
        node[idx] = value;
      else
        node.reset(node[idx]);
    } else if (node.IsMap() || node.IsNull()) {
      key += (key.empty() ? "" : ".") + p;
      if (last)
        node[p] = value;
      else {
        if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
        node.reset(node[p]);
      }
    } else {
      throw SceneError(where, 0, path, "'" + key + "' is a value, it has no key '" + p + "'");
    }
  }
  return key;
}

}  // namespace overmps
