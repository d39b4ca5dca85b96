#include "scene/SceneJson.hpp"

#include <type_traits>
#include <variant>

#include "scene/SceneKeys.hpp"

namespace overmps {
namespace {
nlohmann::ordered_json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::ordered_json box(const Box& b) { return {{"min", vec(b.min)}, {"max", vec(b.max)}}; }

/// The JSON at the dotted `path` below j (created on the way).
nlohmann::ordered_json& at(nlohmann::ordered_json& j, const std::string& path) {
  nlohmann::ordered_json* p = &j;
  for (std::size_t from = 0;;) {
    const auto dot = path.find('.', from);
    p = &(*p)[path.substr(from, dot - from)];
    if (dot == std::string::npos) return *p;
    from = dot + 1;
  }
}
}  // namespace

nlohmann::ordered_json sceneKeyValue(const SceneKey& k, const Scene& scene) {
  // The accessors hand out references into a Scene for the loader to fill; here they are only read.
  Scene& s = const_cast<Scene&>(scene);
  return std::visit(
      [&](const auto& v) -> nlohmann::ordered_json {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, Section>) {
          return nlohmann::ordered_json::object();
        } else if constexpr (std::is_same_v<V, Choice>) {
          return v.choices.at(std::size_t(v.get(s)));
        } else if constexpr (std::is_same_v<V, ChoiceSet>) {
          auto a = nlohmann::ordered_json::array();
          for (std::size_t i = 0; i < v.choices.size(); ++i)
            if (v.field(s) & (1u << i)) a.push_back(v.choices[i]);
          return a;
        } else if constexpr (std::is_same_v<V, Field<Vec3>>) {
          return vec(v(s));
        } else if constexpr (std::is_same_v<V, Field<Box>>) {
          return box(v(s));
        } else if constexpr (std::is_same_v<V, Field<std::vector<std::string>>>) {
          auto a = nlohmann::ordered_json::array();
          for (const auto& w : v(s)) a.push_back(w);
          return a;
        } else if constexpr (std::is_same_v<V, Field<std::vector<Box>>>) {
          auto a = nlohmann::ordered_json::array();
          for (const auto& b : v(s)) a.push_back(box(b));
          return a;
        } else if constexpr (std::is_same_v<V, Field<std::vector<PressureProbe>>>) {
          auto o = nlohmann::ordered_json::object();
          for (const auto& p : v(s)) o[p.name] = vec(p.position);
          return o;
        } else if constexpr (std::is_same_v<V, Field<std::vector<HeightProbe>>>) {
          auto o = nlohmann::ordered_json::object();
          for (const auto& h : v(s)) o[h.name] = {h.x, h.y};
          return o;
        } else {
          return v(s);  // number, integer, boolean, string
        }
      },
      k.value);
}

nlohmann::ordered_json sceneToJson(const Scene& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["file"] = s.file;
  std::string absent;  // a section not in this scene: its keys are skipped
  for (const auto& k : sceneKeys()) {
    if (!absent.empty() && k.path.compare(0, absent.size() + 1, absent + ".") == 0) continue;
    if (const auto* sec = std::get_if<Section>(&k.value); sec && sec->present && !sec->present(s)) {
      absent = k.path;
      continue;
    }
    at(j, k.path) = sceneKeyValue(k, s);
  }
  return j;
}

}  // namespace overmps
