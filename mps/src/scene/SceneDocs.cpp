#include "scene/SceneDocs.hpp"

#include <algorithm>
#include <sstream>
#include <type_traits>
#include <variant>

#include "scene/SceneJson.hpp"
#include "scene/SceneKeys.hpp"

namespace overmps {
namespace {

using Json = nlohmann::ordered_json;

std::vector<const SceneKey*> children(const std::string& path) {
  std::vector<const SceneKey*> v;
  for (const auto& k : sceneKeys())
    if (k.parent() == path) v.push_back(&k);
  return v;
}

std::string defaultText(const SceneKey& k) {
  if (k.required) return "required";
  if (!k.either.empty()) return "required, or " + k.either;
  if (k.isSection()) return "";
  return sceneKeyValue(k, defaultScene()).dump();
}

Json vecSchema(int n) { return {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", n}, {"maxItems", n}}; }

void addRange(Json& j, const Range& r) {
  using K = Range::Kind;
  switch (r.kind) {
    case K::Positive:
      j["exclusiveMinimum"] = 0;
      break;
    case K::NonNegative:
      j["minimum"] = 0;
      break;
    case K::Closed:
      j["minimum"] = r.lo, j["maximum"] = r.hi;
      break;
    case K::Open:
      j["exclusiveMinimum"] = r.lo, j["exclusiveMaximum"] = r.hi;
      break;
    case K::PositiveAtMost:
      j["exclusiveMinimum"] = 0, j["maximum"] = r.hi;
      break;
    case K::ZeroOrAtLeast:
      j["anyOf"] = Json::array({{{"const", 0}}, {{"minimum", r.lo}}});
      break;
    case K::Any:
    case K::NonEmpty:
      break;
  }
}

Json keySchema(const SceneKey& k);

/// The object schema of the keys below `path`; `base` may already hold properties (a box's).
Json objectSchema(const std::string& path, Json base = {{"type", "object"}}) {
  auto req = Json::array(), either = Json::array();
  for (const auto* c : children(path)) {
    base["properties"][c->name()] = keySchema(*c);
    if (c->required) req.push_back(c->name());
    if (!c->either.empty()) either.push_back({{"anyOf", {{{"required", {c->name()}}}, {{"required", {c->either}}}}}});
  }
  if (!req.empty()) base["required"] = req;
  if (!either.empty()) base["allOf"] = either;
  base["additionalProperties"] = false;
  return base;
}

Json boxSchema(const std::string& path) {
  Json b{{"type", "object"}, {"properties", {{"min", vecSchema(3)}, {"max", vecSchema(3)}}}};
  b = objectSchema(path, b);
  auto req = b.value("required", Json::array());
  req.insert(req.begin(), {"min", "max"});
  b["required"] = req;
  return b;
}

Json probeNames() { return {{"pattern", "^[^,\"]+$"}, {"not", {{"const", "time"}}}}; }

Json keySchema(const SceneKey& k) {
  Json j = std::visit(
      [&](const auto& v) -> Json {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, Section>)
          return objectSchema(k.path);
        else if constexpr (std::is_same_v<V, Field<double>>)
          return {{"type", "number"}};
        else if constexpr (std::is_same_v<V, Field<int>>)
          return {{"type", "integer"}};
        else if constexpr (std::is_same_v<V, Field<bool>>)
          return {{"type", "boolean"}};
        else if constexpr (std::is_same_v<V, Field<std::string>>) {
          Json s{{"type", "string"}};
          if (k.range.kind == Range::Kind::NonEmpty) s["minLength"] = 1;
          return s;
        } else if constexpr (std::is_same_v<V, Choice>)
          return {{"enum", v.choices}};
        else if constexpr (std::is_same_v<V, ChoiceSet>) {
          Json a{{"type", "array"}, {"items", {{"enum", v.choices}}}, {"uniqueItems", true}};
          if (k.range.kind == Range::Kind::NonEmpty) a["minItems"] = 1;
          return a;
        } else if constexpr (std::is_same_v<V, Field<Vec3>>)
          return vecSchema(3);
        else if constexpr (std::is_same_v<V, Field<Box>>)
          return boxSchema(k.path);
        else if constexpr (std::is_same_v<V, Field<std::vector<std::string>>>)
          return {{"type", "array"}, {"items", {{"type", "string"}}}};
        else if constexpr (std::is_same_v<V, Field<std::vector<Box>>>) {
          Json a{{"type", "array"}, {"items", boxSchema(k.path)}};
          if (k.range.kind == Range::Kind::NonEmpty) a["minItems"] = 1;
          return a;
        } else if constexpr (std::is_same_v<V, Field<std::vector<PressureProbe>>>)
          return {{"type", "object"}, {"propertyNames", probeNames()}, {"additionalProperties", vecSchema(3)}};
        else if constexpr (std::is_same_v<V, Field<std::vector<HeightProbe>>>)
          return {{"type", "object"}, {"propertyNames", probeNames()}, {"additionalProperties", vecSchema(2)}};
      },
      k.value);
  addRange(j, k.range);
  std::string d = k.meaning;
  if (!k.units.empty()) d += " [" + k.units + "]";
  j["description"] = d;
  if (!k.required && k.either.empty() && !k.isSection()) j["default"] = sceneKeyValue(k, defaultScene());
  return j;
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

Json sceneSchema() {
  Json j{{"$schema", "http://json-schema.org/draft-07/schema#"},
         {"$id", "https://overmps/scene.schema.json"},
         {"title", "overmps scene"},
         {"description",
          "A scene of the overmps solver (generated by `overmps schema` from mps/src/scene/SceneKeys.cpp)"}};
  Json body = objectSchema("");
  for (auto it = body.begin(); it != body.end(); ++it) j[it.key()] = it.value();
  return j;
}

std::string sceneKeysMarkdown() {
  std::ostringstream o;
  o << "# Scene keys\n\n"
       "<!-- Generated by `build/bin/overmps schema --markdown > docs/scene-keys.md` from the key table\n"
       "     mps/src/scene/SceneKeys.cpp; edit the table, not this file (ctest SceneKeys.DocsAreGenerated). -->\n\n"
       "A scene is a YAML file of the keys below (`mps/cases/` has examples). Any key can be changed\n"
       "for one run with `--set key.path=value`. `overmps check SCENE --explain` prints a scene's\n"
       "values with their units and meanings, `overmps schema` a JSON Schema for editors. A key\n"
       "outside this table, a value of the wrong type or out of its range is refused (exit 2) with\n"
       "the file, the line and the key. Units are SI; \"spacings\" are particle spacings of the level\n"
       "the key applies to. \"required\" means required when its section is given.\n";
  auto row = [&](const SceneKey& k) {
    o << "| `" << k.path << "` | " << cell(k.typeName()) << " | " << cell(defaultText(k)) << " | "
      << cell(k.range.describe()) << " | " << k.units << " | " << cell(k.meaning) << " |\n";
  };
  const char* head = "\n| key | type | default | range | units | meaning |\n|---|---|---|---|---|---|\n";
  o << "\n## The top level\n" << head;
  for (const auto* top : children("")) row(*top);
  for (const auto* top : children("")) {
    if (!top->isSection()) continue;
    o << "\n## `" << top->path << "`: " << top->meaning << "\n" << head;
    for (const auto& k : sceneKeys())
      if (k.path.compare(0, top->path.size() + 1, top->path + ".") == 0) row(k);
  }
  return o.str();
}

std::string explainScene(const Scene& s) {
  struct Row {
    std::string key, value, units, meaning;
  };
  std::vector<Row> rows;
  std::string absent;
  for (const auto& k : sceneKeys()) {
    if (!absent.empty() && k.path.compare(0, absent.size() + 1, absent + ".") == 0) continue;
    if (const auto* sec = std::get_if<Section>(&k.value)) {
      if (sec->present && !sec->present(s)) absent = k.path;
      continue;
    }
    const Json v = sceneKeyValue(k, s);
    std::string meaning = k.meaning;
    if (!k.required && k.either.empty()) {
      const Json d = sceneKeyValue(k, defaultScene());
      if (v != d) meaning += " (default " + d.dump() + ")";
    }
    if ((std::holds_alternative<Field<std::vector<PressureProbe>>>(k.value) ||
         std::holds_alternative<Field<std::vector<HeightProbe>>>(k.value)) &&
        !v.empty()) {
      rows.push_back({k.path, "", "", k.meaning});
      for (auto it = v.begin(); it != v.end(); ++it)
        rows.push_back({k.path + "." + it.key(), it.value().dump(), k.units, ""});
      continue;
    }
    rows.push_back({k.path, v.is_string() ? v.get<std::string>() : v.dump(), k.units, meaning});
  }
  std::size_t wk = 0, wv = 0, wu = 0;
  for (const auto& r : rows)
    wk = std::max(wk, r.key.size()), wv = std::max(wv, std::min<std::size_t>(r.value.size(), 40)),
    wu = std::max(wu, r.units.size());
  std::ostringstream o;
  auto pad = [](const std::string& t, std::size_t w) { return t + std::string(t.size() < w ? w - t.size() : 0, ' '); };
  for (const auto& r : rows) {
    std::string line = pad(r.key, wk) + "  " + pad(r.value, wv) + "  " + pad(r.units, wu) + "  " + r.meaning;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    o << line << "\n";
  }
  return o.str();
}

}  // namespace overmps
