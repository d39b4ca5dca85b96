#include "criteria.hpp"

#include <sstream>

#include <yaml-cpp/yaml.h>

#include "input_error.hpp"
#include "json_path.hpp"

namespace overmps::compare {

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}
}  // namespace

std::vector<Criterion> readCriteria(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "criteria file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw InputError(file, "invalid YAML: " + e.msg, e.mark.line + 1);
  }
  std::vector<Criterion> out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) throw InputError(file, "top level must be a map `metric.path: {max: ...}`", root.Mark().line + 1);
  for (auto it = root.begin(); it != root.end(); ++it) {
    Criterion c;
    c.line = it->first.Mark().line + 1;
    if (!it->first.IsScalar()) throw InputError(file, "key must be a metric path", c.line);
    c.path = it->first.as<std::string>();
    const YAML::Node& b = it->second;
    if (!b.IsMap()) throw InputError(file, "key `" + c.path + "`: bounds must be a map like {max: 0.5}", c.line);
    for (auto jt = b.begin(); jt != b.end(); ++jt) {
      std::string k = jt->first.as<std::string>();
      long l = jt->first.Mark().line + 1;
      if (k != "min" && k != "max")
        throw InputError(file, "key `" + c.path + "`: unknown bound `" + k + "` (use min, max)", l);
      double v;
      try {
        v = jt->second.as<double>();
      } catch (const YAML::Exception&) {
        throw InputError(file, "key `" + c.path + "`: bound `" + k + "` is not a number", l);
      }
      (k == "min" ? c.min : c.max) = v;
    }
    if (!c.min && !c.max) throw InputError(file, "key `" + c.path + "`: give min and/or max", c.line);
    out.push_back(c);
  }
  return out;
}

std::vector<CriterionResult> evaluateCriteria(const std::vector<Criterion>& criteria, const nlohmann::json& metrics) {
  std::vector<CriterionResult> out;
  for (const auto& c : criteria) {
    auto matches = resolvePath(metrics, c.path);
    if (matches.empty()) {
      out.push_back({c.path, false, std::nullopt, "no such metric in metrics.json"});
      continue;
    }
    for (const auto& m : matches) {
      CriterionResult r{m.path, false, std::nullopt, ""};
      if (!m.value->is_number()) {
        r.message = m.value->is_null() ? "metric not available (null)" : "metric is not a number";
      } else {
        double v = m.value->get<double>();
        r.value = v;
        if (c.min && !(v >= *c.min)) {
          r.message = fmt(v) + " < min " + fmt(*c.min);
        } else if (c.max && !(v <= *c.max)) {
          r.message = fmt(v) + " > max " + fmt(*c.max);
        } else {
          r.pass = true;
          r.message = fmt(v) + " within";
          if (c.min) r.message += " min " + fmt(*c.min);
          if (c.max) r.message += " max " + fmt(*c.max);
        }
      }
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace overmps::compare
