#include "run_info_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "input_error.hpp"

namespace overmps::compare {

namespace {
std::optional<double> numberAt(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* cur = &j;
  for (const char* k : path) {
    if (!cur->is_object() || !cur->contains(k)) return std::nullopt;
    cur = &(*cur)[k];
  }
  if (!cur->is_number()) return std::nullopt;
  return cur->get<double>();
}
}  // namespace

std::optional<Box> boxFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("min") || !j.contains("max")) return std::nullopt;
  const auto &a = j["min"], &b = j["max"];
  if (!a.is_array() || !b.is_array() || a.size() != 3 || b.size() != 3) return std::nullopt;
  Box box;
  for (int k = 0; k < 3; ++k) {
    if (!a[k].is_number() || !b[k].is_number()) return std::nullopt;
    box.min[k] = a[k].get<double>();
    box.max[k] = b[k].get<double>();
  }
  return box;
}

RunInfo readRunInfo(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  RunInfo r;
  try {
    r.raw = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + upto, '\n'));
    throw InputError(file, std::string("malformed JSON: ") + e.what(), line);
  }
  if (!r.raw.is_object()) throw InputError(file, "top level is not a JSON object");
  const auto& j = r.raw;
  if (j.contains("status") && j["status"].is_string()) r.status = j["status"].get<std::string>();
  r.end_time = numberAt(j, {"end_time"});
  r.wall_time_s = numberAt(j, {"wall_time_s"});
  if (auto s = numberAt(j, {"steps"})) r.steps = static_cast<long>(*s);
  if (j.contains("scene") && j["scene"].is_object()) {
    const auto& sc = j["scene"];
    if (sc.contains("name") && sc["name"].is_string()) r.scene_name = sc["name"].get<std::string>();
    r.spacing = numberAt(sc, {"resolution", "spacing"});
    if (sc.contains("overlap") && sc["overlap"].is_object()) {
      r.overlap_spacing = numberAt(sc, {"overlap", "spacing"});
      if (sc["overlap"].contains("region")) r.overlap_region = boxFromJson(sc["overlap"]["region"]);
    }
    if (sc.contains("geometry") && sc["geometry"].is_object() && sc["geometry"].contains("obstacles") &&
        sc["geometry"]["obstacles"].is_array())
      for (const auto& o : sc["geometry"]["obstacles"])
        if (auto b = boxFromJson(o)) r.obstacles.push_back(*b);
  }
  return r;
}

}  // namespace overmps::compare
