// Metric paths and criteria: pass, fail, missing metric, wildcard, bad files.
#include <gtest/gtest.h>

#include "criteria.hpp"
#include "input_error.hpp"
#include "json_path.hpp"
#include "test_fixtures.hpp"

using namespace overmps::compare;
using namespace overmps::compare::testing;
using nlohmann::json;

namespace {
json metrics() {
  return json::parse(R"({"runs": {
    "kleefsman-uni-coarse": {"P1": {"vs_exp": {"peak_rel_error": 0.45}}, "H2": {"vs_exp": {"nmae": 0.25}},
                             "surface": {"0.56": {"whole": {"mean": 0.03}}}, "P2": {"onset_time": null}},
    "fine.v2": {"P1": {"vs_exp": {"peak_rel_error": 0.1}}, "H2": {"vs_exp": {"nmae": 0.05}}}}})");
}
}  // namespace

TEST(JsonPath, DottedKeysAndWildcard) {
  auto m = metrics();
  auto a = resolvePath(m, "runs.kleefsman-uni-coarse.surface.0.56.whole.mean");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_DOUBLE_EQ(a[0].value->get<double>(), 0.03);
  auto b = resolvePath(m, "runs.fine.v2.H2.vs_exp.nmae");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].value->get<double>(), 0.05);
  auto w = resolvePath(m, "runs.*.P1.vs_exp.peak_rel_error");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(resolvePath(m, "runs.nope.P1").empty());
}

TEST(Criteria, PassFailAndMissing) {
  TempDir d;
  writeFile(d / "c.yaml",
            "# metric : bound\n"
            "runs.kleefsman-uni-coarse.P1.vs_exp.peak_rel_error: {max: 0.5}\n"
            "runs.kleefsman-uni-coarse.H2.vs_exp.nmae: {max: 0.2}\n"
            "runs.*.H2.vs_exp.nmae: {min: 0.01}\n"
            "runs.kleefsman-uni-coarse.P9.vs_exp.peak_rel_error: {max: 1}\n"
            "runs.kleefsman-uni-coarse.P2.onset_time: {max: 1}\n");
  auto c = readCriteria(d / "c.yaml");
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0].line, 2);
  EXPECT_DOUBLE_EQ(*c[0].max, 0.5);
  EXPECT_FALSE(c[0].min.has_value());
  auto r = evaluateCriteria(c, metrics());
  ASSERT_EQ(r.size(), 6u);  // the wildcard expands to two runs
  EXPECT_TRUE(r[0].pass);
  EXPECT_FALSE(r[1].pass);
  EXPECT_NE(r[1].message.find("> max 0.2"), std::string::npos) << r[1].message;
  EXPECT_DOUBLE_EQ(*r[1].value, 0.25);
  EXPECT_TRUE(r[2].pass);
  EXPECT_TRUE(r[3].pass);
  EXPECT_FALSE(r[4].pass);
  EXPECT_NE(r[4].message.find("no such metric"), std::string::npos);
  EXPECT_FALSE(r[5].pass);  // null: not available
}

TEST(Criteria, BadFilesNameFileLineAndKey) {
  TempDir d;
  writeFile(d / "bad1.yaml", "a.b: {max: 0.5}\nc.d: {maximum: 3}\n");
  const auto e = inputErrorOf([&] { readCriteria(d / "bad1.yaml"); });
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line(), 2);
  const std::string w = e->what();
  EXPECT_NE(w.find("bad1.yaml:2"), std::string::npos) << w;
  EXPECT_NE(w.find("c.d"), std::string::npos) << w;
  writeFile(d / "bad2.yaml", "a.b: {max: 0.5}\nx.y: {max: [1, 2\n");
  EXPECT_THROW(readCriteria(d / "bad2.yaml"), InputError);
  writeFile(d / "bad3.yaml", "a.b: 0.5\n");
  EXPECT_THROW(readCriteria(d / "bad3.yaml"), InputError);
  writeFile(d / "bad4.yaml", "a.b: {max: lots}\n");
  EXPECT_THROW(readCriteria(d / "bad4.yaml"), InputError);
  EXPECT_THROW(readCriteria(d / "absent.yaml"), InputError);
}
