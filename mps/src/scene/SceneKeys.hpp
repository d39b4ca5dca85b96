#pragma once
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "scene/Scene.hpp"

namespace overmps {

/// The values a key accepts. The loader's check, its message, the docs and the JSON Schema
/// all come from this one description.
struct Range {
  enum class Kind { Any, Positive, NonNegative, Closed, Open, PositiveAtMost, ZeroOrAtLeast, NonEmpty };
  Kind kind = Kind::Any;
  double lo = 0, hi = 0;

  /// Empty when `v` is allowed; otherwise what the loader says ("must be positive, got -1"),
  /// `text` being the value as written.
  std::string violation(double v, const std::string& text) const;
  /// For the docs: "> 0", "[1, 8]", "0 or >= 1", ...; empty for Any.
  std::string describe() const;
};

inline Range any() { return {}; }
inline Range positive() { return {Range::Kind::Positive}; }
inline Range nonNegative() { return {Range::Kind::NonNegative}; }
inline Range closed(double lo, double hi) { return {Range::Kind::Closed, lo, hi}; }
inline Range open(double lo, double hi) { return {Range::Kind::Open, lo, hi}; }
inline Range positiveAtMost(double hi) { return {Range::Kind::PositiveAtMost, 0, hi}; }
inline Range zeroOrAtLeast(double lo) { return {Range::Kind::ZeroOrAtLeast, lo}; }
inline Range nonEmpty() { return {Range::Kind::NonEmpty}; }

/// Where a key's value lives in a Scene. Each alternative is one kind of key; a captureless
/// lambda returning a reference to the field (the SCENE_FIELD macro in SceneKeys.cpp) picks it.
template <class T>
using Field = T& (*)(Scene&);

/// A mapping of keys below it. `engage` (may be null) is called when the section is read: the
/// optional overlap section makes its Overlap there; `present` (null: always) says whether the
/// section is in a resolved scene.
struct Section {
  void (*engage)(Scene&) = nullptr;
  bool (*present)(const Scene&) = nullptr;
};

/// A word from `choices` (in the order of the enumerators), stored as the enum.
struct Choice {
  int (*get)(const Scene&);
  void (*set)(Scene&, int);
  std::vector<std::string> choices;
};

/// A list of words from `choices`, each at most once, stored as a bit set (bit i: choices[i]).
struct ChoiceSet {
  Field<unsigned> field;
  std::vector<std::string> choices;
};

using KeyValue = std::variant<Section, Field<double>, Field<int>, Field<bool>, Field<std::string>, Choice, ChoiceSet,
                              Field<Vec3>, Field<Box>, Field<std::vector<Box>>, Field<std::vector<std::string>>,
                              Field<std::vector<PressureProbe>>, Field<std::vector<HeightProbe>>>;

/// One scene key: its dotted path, where its value lives, what it accepts, its units and meaning.
struct SceneKey {
  std::string path;  ///< "numerics.gamma"; a section's children follow it in the table
  KeyValue value;
  Range range;
  std::string units;      ///< SI, or "spacings" (of the level the key applies to); empty: none
  std::string meaning;    ///< one line
  bool required = false;  ///< when the section that holds it is given
  /// A sibling key that may stand in for this one: one of the two is required (the loader
  /// checks it; the schema says anyOf).
  std::string either{};

  std::string name() const { return path.substr(path.rfind('.') + 1); }
  std::string parent() const { return path.rfind('.') == std::string::npos ? "" : path.substr(0, path.rfind('.')); }
  bool isSection() const { return std::holds_alternative<Section>(value); }
  /// "number", "integer", "boolean", "string", "one of", "list of", "[x, y, z]", "box", ...
  std::string typeName() const;
};

/// Every scene key, sections before their children, in the order run.json prints them.
const std::vector<SceneKey>& sceneKeys();
/// The key with this path, or nullptr.
const SceneKey* findSceneKey(const std::string& path);

/// The default of every optional key: a Scene as the loader starts it (with an Overlap, so that
/// the overlap keys have theirs).
const Scene& defaultScene();

}  // namespace overmps
