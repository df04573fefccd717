// Enclosure property of the evaluator (docs/evaluator.md#enclosure-property) on the built-in Map 1 and on the real Paria
// scenario (GLO12 currents with the envelope over its 8 days, GEBCO bathymetry). Paria is skipped
// when the shared data is absent or the NetCDF readers are not in the build.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "support/evaluator_enclosure.hpp"
#include "support/search_skip_check.hpp"

namespace auvplan {
namespace {

TEST(EvaluatorScenarios, EnclosureHoldsOnTheBuiltinMap1) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  ASSERT_TRUE(env->seabed.has_value());
  testing::run_enclosure(std::make_shared<Environment>(std::move(*env)), "EvaluatorScenarios.Map1",
                         testing::scaled_cases(500), 200, evaluator_options_for(*sc));
}

// The Paria scenario as a Scenario, or nullopt (with the reason) when the data is absent.
std::optional<Scenario> paria_scenario(std::string& why) {
  const std::filesystem::path file = std::filesystem::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / "paria.json";
  if (!std::filesystem::exists(std::string(AUVPLAN_SHARED_DATA_DIR) +
                               "/currents_cmems_glo12_paria_4x4deg/paria_gebco_bathymetry.nc")) {
    why = std::string("Paria data absent from ") + AUVPLAN_SHARED_DATA_DIR;
    return std::nullopt;
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path shared = std::filesystem::weakly_canonical(AUVPLAN_SHARED_DATA_DIR);
  const std::filesystem::path natural = std::filesystem::weakly_canonical(file.parent_path() / "../../../shared/data");
  const std::string base = natural == shared ? file.parent_path().string()
                                             : (shared.parent_path().parent_path() / "project" / "data" / "scenarios").string();
  auto sc = parse_scenario(text.str(), file.string(), base);
  if (!sc) {
    why = sc.error().describe();
    return std::nullopt;
  }
  return *sc;
}

// Time-varying currents (docs/evaluator.md#time-varying-currents): the real 8 daily GLO12 files as a time axis (mode varying, each day the paper's box
// widened by the scenario's phi and theta); realisations per day, flown time-consistently.
TEST(EvaluatorScenarios, EnclosureHoldsForTimeVaryingCurrentsOnTheRealPariaDays) {
  std::string why;
  auto sc = paria_scenario(why);
  if (!sc) GTEST_SKIP() << why;
  sc->currents.time_mode = CurrentTimeMode::varying;
  auto env = build_environment(*sc);
  if (!env && env.error().message.find("not available in this build yet") != std::string::npos) {
    GTEST_SKIP() << "NetCDF readers not in this build: " << env.error().describe();
  }
  ASSERT_TRUE(env) << env.error().describe();
  ASSERT_EQ(env->currents.nt(), 8u);
  testing::run_enclosure(std::make_shared<Environment>(std::move(*env)), "EvaluatorScenarios.PariaTimeVarying",
                         testing::scaled_cases(500), 200, evaluator_options_for(*sc));
}

TEST(EvaluatorScenarios, EnclosureHoldsOnTheRealPariaScenario) {
  std::string why;
  const std::optional<Scenario> sc = paria_scenario(why);
  if (!sc && why.rfind("Paria data absent", 0) == 0) GTEST_SKIP() << why;
  ASSERT_TRUE(sc) << why;
  auto env = build_environment(*sc);
  if (!env && env.error().message.find("not available in this build yet") != std::string::npos) {
    GTEST_SKIP() << "NetCDF readers not in this build: " << env.error().describe();
  }
  ASSERT_TRUE(env) << env.error().describe();
  testing::run_enclosure(std::make_shared<Environment>(std::move(*env)), "EvaluatorScenarios.Paria",
                         testing::scaled_cases(500), 200, evaluator_options_for(*sc));
}

// The search's skip of infeasible routes' objectives keeps the constraint side bit for bit on the
// real data too (tests/property/search_skip_test.cpp), with its cells fixed in time and varying.
TEST(EvaluatorScenarios, SearchSkipKeepsTheConstraintsOnTheRealPariaScenario) {
  std::string why;
  for (const bool varying : {false, true}) {
    std::optional<Scenario> sc = paria_scenario(why);
    if (!sc && why.rfind("Paria data absent", 0) == 0) GTEST_SKIP() << why;
    ASSERT_TRUE(sc) << why;
    if (varying) sc->currents.time_mode = CurrentTimeMode::varying;
    auto env = build_environment(*sc);
    if (!env && env.error().message.find("not available in this build yet") != std::string::npos) {
      GTEST_SKIP() << "NetCDF readers not in this build: " << env.error().describe();
    }
    ASSERT_TRUE(env) << env.error().describe();
    const auto counts = testing::expect_search_skip_keeps_the_constraints(
        std::make_shared<const Environment>(std::move(*env)), evaluator_options_for(*sc),
        varying ? "EvaluatorScenarios.SearchSkipPariaVarying" : "EvaluatorScenarios.SearchSkipParia",
        testing::scaled_cases(1000));
    EXPECT_GT(counts.skipped, 0u);
    // Time-varying fields never leave a leg unbounded (the arrival windows would change).
    if (varying) {
      EXPECT_EQ(counts.legs_skipped, 0u);
    }
  }
}

}  // namespace
}  // namespace auvplan
