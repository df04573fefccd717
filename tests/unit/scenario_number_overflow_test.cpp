// A scenario number that a double cannot hold (1e999, -2e308) is an input error naming its field,
// as every other scenario problem is ("N problems: field: ..."), and the rest of the document is
// still checked. Before, it failed with nlohmann::json's parser message, naming only a byte offset.
#include <gtest/gtest.h>

#include <string>

#include "auvplan/environment/scenario.hpp"

namespace {

using namespace auvplan;

std::string scenario_with(const std::string& depth_max, const std::string& hazard_lon = "10.5",
                          const std::string& speed = "0.9") {
  return R"({"name": "overflow", "region": {"lon_min_deg": 10, "lon_max_deg": 11, "lat_min_deg": 42,
    "lat_max_deg": 43, "depth_max_m": )" + depth_max + R"(}, "start": {"lon_deg": 10.2, "lat_deg": 42.2, "depth_m": 5},
    "end": {"lon_deg": 10.8, "lat_deg": 42.8, "depth_m": 5}, "auv_speed_mps": )" + speed + R"(,
    "hazards": [{"lon_deg": 10.4, "lat_deg": 42.4, "depth_m": 10}, {"lon_deg": )" + hazard_lon +
         R"(, "lat_deg": 42.6, "depth_m": 10}],
    "currents": {"source": "builtin", "builtin": "paper-map1"},
    "bathymetry": {"source": "builtin", "builtin": "paper-map1"}})";
}

TEST(ScenarioNumberOverflow, OneOverflowingNumberIsAnInputErrorNamingItsField) {
  ASSERT_TRUE(parse_scenario(scenario_with("100"))) << parse_scenario(scenario_with("100")).error().describe();
  auto r = parse_scenario(scenario_with("1e999"), "overflow.json");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::invalid_scenario);
  EXPECT_EQ(r.error().source, "overflow.json");
  EXPECT_EQ(r.error().field, "region.depth_max_m");
  EXPECT_NE(r.error().message.find("number 1e999 is beyond the range of a double"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(r.error().message.find("json.exception"), std::string::npos) << r.error().message;
}

TEST(ScenarioNumberOverflow, EveryOverflowAndEveryOtherProblemIsListed) {
  const std::vector<ScenarioIssue> issues = validate_scenario_text(scenario_with("1E+400", "-2e308", "-1"));
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].field, "region.depth_max_m");
  EXPECT_NE(issues[0].message.find("1E+400"), std::string::npos);
  EXPECT_EQ(issues[1].field, "hazards[1].lon_deg");
  EXPECT_NE(issues[1].message.find("-2e308"), std::string::npos);
  EXPECT_EQ(issues[2].field, "auv_speed_mps");  // the schema's own problem, still found
  auto r = parse_scenario(scenario_with("1E+400", "-2e308", "-1"));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("3 problems: region.depth_max_m: number 1E+400", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find("; hazards[1].lon_deg: number -2e308"), std::string::npos) << r.error().message;
}

TEST(ScenarioNumberOverflow, OverflowsInsideArraysAndAtTheRootAreNamedByTheirPath) {
  auto nested = validate_scenario_text(R"({"hazards": [[1, 2], [3, 1e999]], "name": "x"})");
  ASSERT_FALSE(nested.empty());
  EXPECT_EQ(nested[0].field, "hazards[1][1]");
  auto root = validate_scenario_text("-1e999");
  ASSERT_FALSE(root.empty());
  EXPECT_EQ(root[0].field, "");
  EXPECT_NE(root[0].message.find("-1e999"), std::string::npos);
  // The largest finite doubles are numbers like any other.
  auto largest = validate_scenario_text(scenario_with("1.7976931348623157e308"));
  ASSERT_FALSE(largest.empty());
  EXPECT_EQ(largest[0].field, "region.depth_max_m");
  EXPECT_EQ(largest[0].message.find("beyond the range"), std::string::npos) << largest[0].message;
}

TEST(ScenarioNumberOverflow, AnOverflowBeforeASyntaxErrorReportsBoth) {
  // The fuzzer's finding (fuzz/regressions/scenario/number_out_of_range.json): 2e308, then NaN.
  auto issues = validate_scenario_text(R"({"name": "x", "region": {"lon_min_deg": 2e308, "lat_min_deg": NaN}})");
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].field, "region.lon_min_deg");
  EXPECT_NE(issues[1].message.find("not valid JSON"), std::string::npos);
}

}  // namespace
