// The OpenFOAM reference case and the MPS scenes describe the same tank:
// foamCases/damBreakObstacle/caseParameters (an OpenFOAM dictionary, the one place
// the foam case takes its numbers from) against mps/cases/kleefsman-*.yaml.
// Tank, box, water column, pressure probes P1..P8 and height gauges H1..H4 must be
// equal within 1e-9. Also checks that tank.geo, setFieldsDict and controlDict take
// their numbers from caseParameters rather than repeating them.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/support.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#ifndef OVERMPS_SOURCE_DIR
#error "OVERMPS_SOURCE_DIR must be defined"
#endif

namespace {

const std::string kRoot = OVERMPS_SOURCE_DIR;
const std::string kCase = kRoot + "/foamCases/damBreakObstacle";

std::string slurp(const std::string& path) { return support::slurpExisting(path); }

std::string stripComments(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      size_t e = s.find("*/", i + 2);
      i = (e == std::string::npos) ? s.size() : e + 2;
    } else {
      out += s[i++];
    }
  }
  return out;
}

using Vec = std::vector<double>;

// Top-level entries "name (a b c);" or "name a;" of an OpenFOAM dictionary.
std::map<std::string, Vec> readFoamParameters(const std::string& path) {
  const std::string text = stripComments(slurp(path));
  std::map<std::string, Vec> out;
  static const std::regex entry(R"((^|[;}\s])([A-Za-z_][A-Za-z0-9_]*)\s+(\(([^()]*)\)|([-+0-9.eE]+))\s*;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    std::istringstream vals(m[4].matched ? m[4].str() : m[5].str());
    Vec v;
    for (double x; vals >> x;) v.push_back(x);
    out[m[2].str()] = v;
  }
  return out;
}

Vec yamlVec(const YAML::Node& n) {
  Vec v;
  for (const auto& x : n) v.push_back(x.as<double>());
  return v;
}

void expectSame(const Vec& foam, const Vec& mps, const std::string& what) {
  ASSERT_EQ(foam.size(), mps.size()) << what;
  for (size_t i = 0; i < foam.size(); ++i) EXPECT_NEAR(foam[i], mps[i], 1e-9) << what << " component " << i;
}

class Consistency : public ::testing::TestWithParam<std::string> {};

TEST_P(Consistency, FoamCaseEqualsMpsScene) {
  const auto foam = readFoamParameters(kCase + "/caseParameters");
  const YAML::Node scene = YAML::LoadFile(kRoot + "/mps/cases/" + GetParam());
  auto get = [&](const std::string& k) -> Vec {
    auto it = foam.find(k);
    if (it == foam.end()) ADD_FAILURE() << "caseParameters has no " << k;
    return it == foam.end() ? Vec{} : it->second;
  };

  const auto g = scene["geometry"];
  expectSame(get("tankMin"), yamlVec(g["tank"]["min"]), "tank min");
  expectSame(get("tankMax"), yamlVec(g["tank"]["max"]), "tank max");
  ASSERT_EQ(g["obstacles"].size(), 1u) << "the foam case has one box";
  expectSame(get("obstacleMin"), yamlVec(g["obstacles"][0]["min"]), "obstacle min");
  expectSame(get("obstacleMax"), yamlVec(g["obstacles"][0]["max"]), "obstacle max");
  ASSERT_EQ(scene["fluid"].size(), 1u) << "the foam case has one water column";
  expectSame(get("waterMin"), yamlVec(scene["fluid"][0]["min"]), "water min");
  expectSame(get("waterMax"), yamlVec(scene["fluid"][0]["max"]), "water max");

  // P1..P8 and H1..H4: as many as the foam case has, each at the same place.
  for (const auto& [group, prefix, count] : {std::tuple{"pressure", "P", 8}, std::tuple{"height", "H", 4}}) {
    const auto probes = scene["probes"][group];
    EXPECT_EQ(probes.size(), std::size_t(count)) << group;
    for (int i = 1; i <= count; ++i) {
      const std::string k = prefix + std::to_string(i);
      ASSERT_TRUE(probes[k]) << GetParam() << " has no " << k;
      expectSame(get(k), yamlVec(probes[k]), k);
    }
  }

  // physics
  const auto ph = scene["physics"];
  expectSame(get("rhoWater"), {ph["density"].as<double>()}, "density");
  expectSame(get("nuWater"), {ph["viscosity"].as<double>()}, "viscosity");
  expectSame(get("gravity"), yamlVec(ph["gravity"]), "gravity");
}

INSTANTIATE_TEST_SUITE_P(Scenes, Consistency, ::testing::Values("kleefsman-uni-coarse.yaml", "kleefsman-uni-fine.yaml"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.find('.'));
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The dictionaries take their numbers from caseParameters: no geometry number is
// repeated in tank.geo, setFieldsDict or controlDict.
TEST(Consistency, OneSourceOfNumbers) {
  const auto foam = readFoamParameters(kCase + "/caseParameters");
  std::vector<std::string> numbers;
  for (const char* k :
       {"tankMax", "obstacleMin", "obstacleMax", "waterMin", "waterMax", "P1", "P5", "P8", "H1", "H2", "H3", "H4"})
    for (double x : foam.at(k))
      if (x != 0.0 && x != 1.0 && x != 0.5) {  // too common to be telling
        std::ostringstream s;
        s << x;
        numbers.push_back(s.str());
      }
  for (const char* f : {"tank.geo", "system/setFieldsDict", "system/controlDict"}) {
    const std::string text = stripComments(slurp(kCase + "/" + f));
    for (const auto& n : numbers) {
      const std::regex re("(^|[^0-9.])" + std::regex_replace(n, std::regex(R"(\.)"), R"(\.)") + "([^0-9]|$)");
      EXPECT_FALSE(std::regex_search(text, re)) << f << " repeats the number " << n << " of caseParameters";
    }
  }
  const std::string setFields = slurp(kCase + "/system/setFieldsDict");
  EXPECT_NE(setFields.find("$waterMin"), std::string::npos);
  EXPECT_NE(setFields.find("$waterMax"), std::string::npos);
  const std::string control = slurp(kCase + "/system/controlDict");
  EXPECT_NE(control.find("$P1 $P2 $P3 $P4 $P5 $P6 $P7 $P8"), std::string::npos) << "P1..P8 in order";
}

}  // namespace
