// Sweep files (docs/sweep.md): the job product, job identities, and validation that reports every
// problem at once with its field path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "auvplan/sweep/sweep_spec.hpp"
#include "auvplan/sweep/sweep_store.hpp"

namespace {

using auvplan::ErrorCode;
using auvplan::sweep::job_at;
using auvplan::sweep::job_key;
using auvplan::sweep::parse_sweep_spec;

const char* kTable7Sweep = R"({
  "name": "table7-mini",
  "scenarios": ["paper-map1", "paper-map2"],
  "strategies": ["sboa", "mosboa"],
  "seeds": [1, 2, 3],
  "optimiser": {"population": 8, "iterations": 4},
  "planning": {"theta_deg": [5, 10], "phi_mps": [0.05]},
  "monte_carlo": {"samples": 20, "truncate": true, "field": "per_cell",
                  "levels": {"theta_deg": [5, 10, 20], "phi_mps": [0.05, 0.10, 0.15], "hazard_radius_m": 5000}}
})";

TEST(SweepSpec, JobsAreTheRowMajorProductOfScenariosPlanningStrategiesAndSeeds) {
  auto spec = parse_sweep_spec(kTable7Sweep, "table7.json", "");
  ASSERT_TRUE(spec) << spec.error().describe();
  EXPECT_EQ(spec->job_count(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(spec->levels.size(), 9u);  // theta-major like the paper's Table 7
  EXPECT_EQ(spec->levels[1].theta_deg, 5.0);
  EXPECT_EQ(spec->levels[1].phi_mps, 0.10);
  ASSERT_TRUE(spec->levels[1].hazard_radius_m);
  std::set<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> seen;
  for (std::size_t i = 0; i < spec->job_count(); ++i) {
    const auto job = job_at(*spec, i);
    ASSERT_TRUE(job.planning);
    const std::size_t back = ((job.scenario * 2 + *job.planning) * 2 + job.strategy) * 3 + job.seed;
    EXPECT_EQ(back, i);
    seen.insert({job.scenario, *job.planning, job.strategy, job.seed});
  }
  EXPECT_EQ(seen.size(), spec->job_count());
  // The last job: map2, theta 10, mosboa, seed 3.
  const auto last = job_at(*spec, spec->job_count() - 1);
  EXPECT_EQ(last.scenario, 1u);
  EXPECT_EQ(spec->planning[*last.planning].theta_deg, 10.0);
  EXPECT_EQ(spec->strategies[last.strategy], "mosboa");
  EXPECT_EQ(spec->seeds[last.seed], 3u);
  const auto planned = auvplan::sweep::planned_scenario(*spec, last);
  EXPECT_EQ(planned.uncertainty.theta_deg, 10.0);
  EXPECT_EQ(planned.uncertainty.phi_mps, 0.05);
}

TEST(SweepSpec, JobKeysAreDistinctAndDependOnlyOnTheJobAndItsSettings) {
  auto spec = parse_sweep_spec(kTable7Sweep, "table7.json", "");
  ASSERT_TRUE(spec);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < spec->job_count(); ++i) keys.insert(job_key(*spec, job_at(*spec, i)));
  EXPECT_EQ(keys.size(), spec->job_count());

  // More seeds and another name: the jobs both sweeps have keep their keys (a resumed, extended
  // sweep reuses them), although their indices moved.
  std::string extended = kTable7Sweep;
  extended.replace(extended.find("[1, 2, 3]"), 9, "[1, 2, 3, 4]");
  extended.replace(extended.find("table7-mini"), 11, "table7-more");
  auto bigger = parse_sweep_spec(extended, "table7b.json", "");
  ASSERT_TRUE(bigger);
  const auto small_job = job_at(*spec, 5);    // scenario 0, planning 0, strategy 1, seed index 2
  const auto big_job = job_at(*bigger, 6);    // the same coordinates with 4 seeds
  EXPECT_EQ(job_key(*spec, small_job), job_key(*bigger, big_job));

  // Any setting a result depends on changes every key.
  std::string more_samples = kTable7Sweep;
  more_samples.replace(more_samples.find("\"samples\": 20"), 13, "\"samples\": 21");
  auto changed = parse_sweep_spec(more_samples, "table7c.json", "");
  ASSERT_TRUE(changed);
  EXPECT_NE(job_key(*spec, job_at(*spec, 0)), job_key(*changed, job_at(*changed, 0)));
}

TEST(SweepSpec, WithoutPlanningOrLevelsEachJobTestsAtItsScenariosOwnUncertainty) {
  auto spec = parse_sweep_spec(R"({"name": "n", "scenarios": ["paper-map1"], "strategies": ["mosboa"], "seeds": [7]})",
                               "s.json", "");
  ASSERT_TRUE(spec) << spec.error().describe();
  EXPECT_EQ(spec->job_count(), 1u);
  EXPECT_EQ(spec->population, 30u);
  EXPECT_EQ(spec->iterations, 600u);
  EXPECT_EQ(spec->samples, 1000u);
  const auto job = job_at(*spec, 0);
  EXPECT_FALSE(job.planning);
  const auto levels = auvplan::sweep::test_levels(*spec, job);
  ASSERT_EQ(levels.size(), 1u);
  EXPECT_EQ(levels[0].theta_deg, spec->scenarios[0].scenario.uncertainty.theta_deg);
  EXPECT_EQ(levels[0].phi_mps, spec->scenarios[0].scenario.uncertainty.phi_mps);
  EXPECT_FALSE(levels[0].hazard_radius_m);
}

TEST(SweepSpec, EveryProblemIsReportedAtOnceWithItsFieldPath) {
  const char* bad = R"({
    "scenarios": ["paper-map1", "no-such-scenario.json", "paper-map1"],
    "strategies": ["sboa", "nsga3", "sboa"],
    "seeds": [1, -2, 1, 2.5],
    "optimiser": {"population": 2, "iterations": 0, "elitism": true},
    "planning": {"theta_deg": [], "phi_mps": [0.05, "x"]},
    "monte_carlo": {"samples": -1, "truncate": "yes", "field": "banded",
                    "levels": {"theta_deg": [200], "phi_mps": [0.1], "hazard_radius_m": -5}},
    "colour": "blue"
  })";
  auto spec = parse_sweep_spec(bad, "bad.json", "");
  ASSERT_FALSE(spec);
  const auto& e = spec.error();
  EXPECT_EQ(e.code, ErrorCode::invalid_scenario);
  EXPECT_EQ(e.source, "bad.json");
  for (const char* expected :
       {"colour: unknown field", "name: required", "scenarios[1]: scenario 'no-such-scenario.json' cannot be used",
        "scenarios[2]: repeats", "strategies[1]: expected one of", "strategies[2]: repeats", "seeds[1]: expected a non-negative integer",
        "seeds[2]: repeats", "seeds[3]: expected a non-negative integer", "optimiser.population: expected an integer in [4,",
        "optimiser.iterations: expected an integer in [1,", "optimiser.elitism: unknown field",
        "planning.theta_deg: expected a non-empty array", "planning.phi_mps[1]: expected a number",
        "monte_carlo.samples: expected a non-negative integer", "monte_carlo.truncate: expected true or false",
        "monte_carlo.field: expected \"per_cell\" or \"global\"", "monte_carlo.levels.theta_deg[0]: expected a number in [0, 180]",
        "monte_carlo.levels.hazard_radius_m: expected a number in [0,"}) {
    EXPECT_NE(e.message.find(expected), std::string::npos) << "missing '" << expected << "' in: " << e.message;
  }
}

TEST(SweepSpec, AnErrorNamesItsFieldOnceWhenDescribed) {
  auto one = parse_sweep_spec(R"({"name": "x", "scenarios": ["paper-map1"], "strategies": ["sboa", "sboa"], "seeds": [1]})",
                              "one.json", "");
  ASSERT_FALSE(one);
  EXPECT_EQ(one.error().field, "strategies[1]");
  EXPECT_EQ(one.error().describe(), "one.json: strategies[1]: repeats an earlier strategy [invalid_scenario]");
  auto two = parse_sweep_spec(R"({"name": "x", "scenarios": ["paper-map1"], "strategies": ["sboa", "sboa"], "seeds": [1, 1]})",
                              "two.json", "");
  ASSERT_FALSE(two);
  EXPECT_EQ(two.error().describe(),
            "two.json: strategies[1]: 2 problems: strategies[1]: repeats an earlier strategy; seeds[1]: repeats an "
            "earlier seed [invalid_scenario]");
}

TEST(SweepSpec, SyntaxErrorsAndMissingFilesNameTheFile) {
  auto syntax = parse_sweep_spec("{\"name\": ", "broken.json", "");
  ASSERT_FALSE(syntax);
  EXPECT_EQ(syntax.error().source, "broken.json");
  EXPECT_NE(syntax.error().message.find("not valid JSON"), std::string::npos);
  auto not_object = parse_sweep_spec("[1, 2]", "array.json", "");
  ASSERT_FALSE(not_object);
  EXPECT_NE(not_object.error().message.find("expected a JSON object"), std::string::npos);
  auto missing = auvplan::sweep::load_sweep_spec("/nonexistent/sweep.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::file_not_found);
  EXPECT_EQ(missing.error().source, "/nonexistent/sweep.json");
}

TEST(SweepSpec, ScenarioPathsAreResolvedAgainstTheSweepFilesFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("auvplan_sweep_spec_" + std::to_string(::getpid()));
  fs::create_directories(dir / "scenarios");
  {
    std::ifstream builtin_source(std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/sweep/map1_small.json");
    ASSERT_TRUE(builtin_source) << "fixture tests/data/sweep/map1_small.json missing";
    std::ofstream(dir / "scenarios" / "map1_small.json") << builtin_source.rdbuf();
    std::ofstream(dir / "sweep.json") << R"({"name": "rel", "scenarios": ["scenarios/map1_small.json"],
                                             "strategies": ["sboa"], "seeds": [1]})";
  }
  auto spec = auvplan::sweep::load_sweep_spec((dir / "sweep.json").string());
  ASSERT_TRUE(spec) << spec.error().describe();
  EXPECT_EQ(spec->scenarios[0].reference, "scenarios/map1_small.json");
  EXPECT_EQ(fs::path(spec->scenarios[0].resolved), (dir / "scenarios" / "map1_small.json").lexically_normal());
  EXPECT_EQ(spec->scenarios[0].content_sha256.size(), 64u);
  fs::remove_all(dir);
}

}  // namespace

namespace {

std::string read_source_file(const std::string& relative) {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// docs/sweep.schema.json and the parser describe one contract: every field the schema allows, the
// parser accepts (no "unknown field"), and the shipped examples are valid.
TEST(SweepSpec, TheSchemaAndTheParserAcceptTheSameFields) {
  const auto schema = nlohmann::json::parse(read_source_file("docs/sweep.schema.json"), nullptr, false);
  ASSERT_TRUE(schema.is_object()) << "docs/sweep.schema.json is not valid JSON";
  const auto& top = schema["properties"];
  const auto& grid = schema["definitions"]["grid"]["properties"];
  // A document that names every schema field (with values of the wrong type where that is
  // simplest): the parser may reject values, but never a field name the schema has.
  nlohmann::json doc = nlohmann::json::object();
  for (const auto& [key, value] : top.items()) doc[key] = nullptr;
  doc["optimiser"] = nlohmann::json::object();
  for (const auto& [key, value] : top["optimiser"]["properties"].items()) doc["optimiser"][key] = nullptr;
  doc["monte_carlo"] = nlohmann::json::object();
  for (const auto& [key, value] : top["monte_carlo"]["properties"].items()) doc["monte_carlo"][key] = nullptr;
  doc["planning"] = nlohmann::json::object();
  doc["monte_carlo"]["levels"] = nlohmann::json::object();
  for (const auto& [key, value] : grid.items()) {
    doc["planning"][key] = nullptr;
    doc["monte_carlo"]["levels"][key] = nullptr;
  }
  auto parsed = parse_sweep_spec(doc.dump(), "all-fields.json", "");
  ASSERT_FALSE(parsed);
  EXPECT_EQ(parsed.error().message.find("unknown field"), std::string::npos) << parsed.error().message;
  // And the parser rejects a field the schema does not have, at every level.
  for (const char* path : {"/colour", "/optimiser/colour", "/monte_carlo/colour", "/planning/colour"}) {
    nlohmann::json extra = doc;
    extra[nlohmann::json::json_pointer(path)] = 1;
    auto e = parse_sweep_spec(extra.dump(), "extra.json", "");
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message.find("colour: unknown field"), std::string::npos) << path << ": " << e.error().message;
  }
  for (const char* example : {"data/sweeps/table7-map1.json", "data/sweeps/table7-replan-small.json"}) {
    auto spec = auvplan::sweep::load_sweep_spec(std::string(AUVPLAN_SOURCE_DIR) + "/" + example);
    EXPECT_TRUE(spec) << example << ": " << spec.error().describe();
  }
}

}  // namespace
