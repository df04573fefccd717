// Scenario files: the schema and the semantic rules report every problem at once, each with its
// field path; valid files (built-in sources, and the shipped examples) parse into the struct.
#include "auvplan/environment/scenario.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"

namespace auvplan {
namespace {

using nlohmann::json;

json valid_scenario() {
  return json::parse(R"({
    "name": "test",
    "region": {"lon_min_deg": 123, "lon_max_deg": 127, "lat_min_deg": 1, "lat_max_deg": 5, "depth_max_m": 1500},
    "start": {"lon_deg": 123.25, "lat_deg": 1.25, "depth_m": 50},
    "end": {"lon_deg": 126.11, "lat_deg": 3.91, "depth_m": 100},
    "auv_speed_mps": 0.9,
    "uncertainty": {"phi_mps": 0.05, "theta_deg": 10, "hazard_radius_m": 5000},
    "hazards": [
      {"name": "a", "lon_deg": 124, "lat_deg": 2, "depth_m": 100, "l_min_m": 2000, "l_max_m": 20000},
      {"name": "b", "lon_deg": 125, "lat_deg": 3, "depth_m": 100},
      {"name": "c", "lon_deg": 126, "lat_deg": 4, "depth_m": 100, "uncertainty_radius_m": 1000}
    ],
    "currents": {"source": "builtin", "builtin": "paper-map1", "grid": {"nx": 40, "ny": 40}},
    "bathymetry": {"source": "builtin", "builtin": "paper-map1"},
    "seabed_clearance_m": 10,
    "vehicle": {"max_pitch_deg": 25, "min_turning_radius_m": 200},
    "route": {"free_control_points": 5, "samples": 120},
    "optimiser": {"algorithm": "sboa", "population": 30, "iterations": 600, "seed": 7}
  })");
}

std::vector<ScenarioIssue> issues_for(const json& doc) { return validate_scenario_text(doc.dump()); }

bool has_issue(const std::vector<ScenarioIssue>& issues, const std::string& field) {
  return std::any_of(issues.begin(), issues.end(), [&](const ScenarioIssue& i) { return i.field == field; });
}

std::string dump(const std::vector<ScenarioIssue>& issues) {
  std::string s;
  for (const auto& i : issues) s += "  " + i.field + ": " + i.message + "\n";
  return s;
}

TEST(ScenarioValidation, AValidScenarioHasNoIssuesAndParsesEveryField) {
  const json doc = valid_scenario();
  EXPECT_TRUE(issues_for(doc).empty()) << dump(issues_for(doc));
  auto sc = parse_scenario(doc.dump(), "test.json");
  ASSERT_TRUE(sc) << sc.error().describe();
  EXPECT_EQ(sc->name, "test");
  EXPECT_EQ(sc->region.lon_max_deg, 127.0);
  EXPECT_EQ(sc->depth_min_m, 0.0);
  EXPECT_EQ(sc->end.depth_m, 100.0);
  ASSERT_EQ(sc->hazards.size(), 3u);
  EXPECT_EQ(sc->hazards[1].l_max_m, 20000.0);
  EXPECT_FALSE(sc->hazards[1].uncertainty_radius_m.has_value());
  EXPECT_EQ(sc->hazards[2].uncertainty_radius_m.value(), 1000.0);
  EXPECT_EQ(sc->currents.kind, CurrentSourceKind::builtin);
  EXPECT_EQ(sc->currents.nx, 40u);
  EXPECT_EQ(sc->bathymetry.kind, BathymetrySourceKind::builtin);
  EXPECT_EQ(sc->bathymetry.resample, ResampleMode::conservative_max);
  EXPECT_EQ(sc->seabed_clearance_m, 10.0);
  EXPECT_EQ(sc->vehicle.max_pitch_deg, 25.0);
  EXPECT_EQ(sc->route.samples, 120u);
  EXPECT_EQ(json::parse(sc->optimiser_json).at("seed"), 7);
}

TEST(ScenarioValidation, WrongTypesAreEachReportedWithTheirPath) {
  json doc = valid_scenario();
  doc["auv_speed_mps"] = "fast";
  doc["region"]["lat_min_deg"] = true;
  doc["hazards"][1]["depth_m"] = "deep";
  doc["route"]["samples"] = 10.5;
  doc["uncertainty"]["enabled"] = 1;
  const auto issues = issues_for(doc);
  for (const char* f : {"auv_speed_mps", "region.lat_min_deg", "hazards[1].depth_m", "route.samples", "uncertainty.enabled"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
  // The message says what was expected, with the unit from the schema.
  const auto speed = std::find_if(issues.begin(), issues.end(), [](const ScenarioIssue& i) { return i.field == "auv_speed_mps"; });
  ASSERT_NE(speed, issues.end());
  EXPECT_NE(speed->message.find("expected number"), std::string::npos) << speed->message;
  EXPECT_NE(speed->message.find("m/s"), std::string::npos) << speed->message;
}

TEST(ScenarioValidation, EveryUnknownFieldIsReportedNotOnlyTheFirst) {
  json doc = valid_scenario();
  doc["colour"] = "red";
  doc["speed"] = 1;
  doc["hazards"][2]["colour"] = "blue";
  doc["region"]["depth_max"] = 10;
  doc["currents"]["grid"]["nz"] = 3;
  const auto issues = issues_for(doc);
  for (const char* f : {"colour", "speed", "hazards[2].colour", "region.depth_max", "currents.grid.nz"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
}

TEST(ScenarioValidation, MissingRequiredFieldsAreEachReported) {
  json doc = valid_scenario();
  doc.erase("name");
  doc["region"].erase("depth_max_m");
  doc["start"].erase("depth_m");
  doc["hazards"][0].erase("lat_deg");
  doc["bathymetry"].erase("source");
  const auto issues = issues_for(doc);
  for (const char* f : {"name", "region.depth_max_m", "start.depth_m", "hazards[0].lat_deg", "bathymetry.source"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
}

TEST(ScenarioValidation, OutOfRangeNumbersAreEachReported) {
  json doc = valid_scenario();
  doc["auv_speed_mps"] = 0;
  doc["uncertainty"]["phi_mps"] = -0.1;
  doc["uncertainty"]["theta_deg"] = 200;
  doc["region"]["lat_max_deg"] = 95;
  doc["hazards"][0]["uncertainty_radius_m"] = -1;
  doc["vehicle"]["max_pitch_deg"] = 0;
  doc["route"]["free_control_points"] = 0;
  doc["currents"]["grid"]["nx"] = 1;
  doc["optimiser"]["algorithm"] = "genetic";
  const auto issues = issues_for(doc);
  for (const char* f : {"auv_speed_mps", "uncertainty.phi_mps", "uncertainty.theta_deg", "region.lat_max_deg",
                        "hazards[0].uncertainty_radius_m", "vehicle.max_pitch_deg", "route.free_control_points",
                        "currents.grid.nx", "optimiser.algorithm"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
}

TEST(ScenarioValidation, SemanticRulesAreCheckedTogether) {
  json doc = valid_scenario();
  doc["hazards"][2]["l_min_m"] = 30000;       // l_max defaults to 20000 <= l_min
  doc["hazards"][0]["l_max_m"] = 1000;        // below l_min 2000
  doc["start"]["lon_deg"] = 122.0;            // outside the region
  doc["end"]["depth_m"] = 2000;               // deeper than depth_max 1500
  doc["hazards"][1]["lat_deg"] = 6.0;         // hazard outside the region
  const auto issues = issues_for(doc);
  for (const char* f : {"hazards[2].l_max_m", "hazards[0].l_max_m", "start.lon_deg", "end.depth_m", "hazards[1].lat_deg"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
}

TEST(ScenarioValidation, InvertedRegionBoundsAreReported) {
  json doc = valid_scenario();
  doc["region"]["lon_max_deg"] = 120;
  doc["region"]["depth_min_m"] = 2000;
  const auto issues = issues_for(doc);
  EXPECT_TRUE(has_issue(issues, "region.lon_max_deg")) << dump(issues);
  EXPECT_TRUE(has_issue(issues, "region.depth_max_m")) << dump(issues);
}

TEST(ScenarioValidation, SourceFieldsMustBelongTogetherAndFilesMustExist) {
  json doc = valid_scenario();
  doc["currents"] = json::parse(R"({"source": "files", "files": ["does/not/exist.nc", "missing2.nc"],
                                    "time": {"mode": "envelope", "index": 2}})");
  doc["bathymetry"] = json::parse(R"({"source": "file", "builtin": "paper-map1"})");
  const auto issues = validate_scenario_text(doc.dump(), "/nonexistent-dir");
  for (const char* f : {"currents.files[0]", "currents.files[1]", "currents.time.index", "bathymetry.file",
                        "bathymetry.builtin"}) {
    EXPECT_TRUE(has_issue(issues, f)) << f << "\n" << dump(issues);
  }
  // A directory where a data file is expected is named as one, not as a missing file.
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "auvplan-scenario-data-folder.nc";
  std::filesystem::create_directories(folder);
  doc["currents"] = json::parse(R"({"source": "files", "files": []})");
  doc["currents"]["files"] = json::array({folder.string()});
  const auto directory = validate_scenario_text(doc.dump(), "/nonexistent-dir");
  const auto named = std::find_if(directory.begin(), directory.end(),
                                  [](const ScenarioIssue& i) { return i.field == "currents.files[0]"; });
  ASSERT_NE(named, directory.end()) << dump(directory);
  EXPECT_EQ(named->message, "is a directory, not a data file: " + folder.string());
  std::filesystem::remove(folder);
  doc["currents"] = json::parse(R"({"source": "builtin", "builtin": "atlantis"})");
  doc["bathymetry"] = json::parse(R"({"source": "from_current_fill_mask"})");
  const auto more = issues_for(doc);
  EXPECT_TRUE(has_issue(more, "currents.builtin")) << dump(more);
  EXPECT_TRUE(has_issue(more, "bathymetry.source")) << dump(more);
}

TEST(ScenarioValidation, ParseErrorListsEveryIssueAndNamesTheFirstField) {
  json doc = valid_scenario();
  doc["auv_speed_mps"] = -1;
  doc["hazards"][0]["l_max_m"] = 1;
  auto sc = parse_scenario(doc.dump(), "bad.json");
  ASSERT_FALSE(sc);
  EXPECT_EQ(sc.error().code, ErrorCode::invalid_scenario);
  EXPECT_EQ(sc.error().source, "bad.json");
  EXPECT_NE(sc.error().message.find("2 problems"), std::string::npos) << sc.error().message;
  EXPECT_NE(sc.error().message.find("auv_speed_mps"), std::string::npos);
  EXPECT_NE(sc.error().message.find("hazards[0].l_max_m"), std::string::npos);
  EXPECT_FALSE(sc.error().field.empty());
}

// A single problem names its field once: "bad.json: route.between_samples: <message>" (it read
// "route.between_samples: 1 problem: route.between_samples: ...").
TEST(ScenarioValidation, ASingleProblemNamesItsFieldOnce) {
  json doc = valid_scenario();
  doc["route"]["between_samples"] = "curvy";
  auto sc = parse_scenario(doc.dump(), "bad.json");
  ASSERT_FALSE(sc);
  EXPECT_EQ(sc.error().field, "route.between_samples");
  EXPECT_EQ(sc.error().message.find("route.between_samples"), std::string::npos) << sc.error().message;
  EXPECT_EQ(sc.error().message.find("problem"), std::string::npos) << sc.error().message;
  const std::string line = sc.error().describe();
  EXPECT_EQ(line.find("route.between_samples"), line.rfind("route.between_samples")) << line;
  // Both values of the field are accepted and reach the scenario.
  for (const char* value : {"sampled", "curve"}) {
    doc["route"]["between_samples"] = value;
    auto ok = parse_scenario(doc.dump(), "good.json");
    ASSERT_TRUE(ok) << ok.error().describe();
    EXPECT_EQ(ok->route.check_curve_between_samples, std::string(value) == "curve");
  }
}

TEST(ScenarioValidation, NotJsonAndNotAnObjectAreClearErrors) {
  auto a = parse_scenario("{\"name\": ", "x.json");
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("not valid JSON"), std::string::npos);
  auto b = parse_scenario("[1, 2]", "x.json");
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("JSON object"), std::string::npos);
}

TEST(ScenarioValidation, MissingFileIsFileNotFoundAndBuiltinNamesLoad) {
  auto missing = load_scenario("/nonexistent/scenario.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::file_not_found);
  auto builtin = load_scenario("paper-map2");
  ASSERT_TRUE(builtin) << builtin.error().describe();
  EXPECT_EQ(builtin->region.lat_min_deg, 32.0);
  auto prefixed = load_scenario("builtin:paper-map1");
  ASSERT_TRUE(prefixed);
  EXPECT_EQ(prefixed->name, "paper-map1");
  auto unknown = load_scenario("builtin:atlantis");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("paper-map1"), std::string::npos);
}

TEST(ScenarioValidation, EmbeddedSchemaEqualsTheDocumentedSchemaFile) {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/scenario.schema.json");
  ASSERT_TRUE(in) << "docs/scenario.schema.json missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(json::parse(text.str()), json::parse(scenario_schema_text()));
}

TEST(ScenarioValidation, EverySchemaPropertyDocumentsItself) {
  const json schema = json::parse(scenario_schema_text());
  std::vector<std::string> undocumented;
  std::function<void(const json&, const std::string&)> walk = [&](const json& s, const std::string& path) {
    if (!s.is_object()) return;
    if (auto p = s.find("properties"); p != s.end()) {
      for (auto it = p->begin(); it != p->end(); ++it) {
        if (!it->contains("description")) undocumented.push_back(path + "." + it.key());
        walk(*it, path + "." + it.key());
      }
    }
    if (auto i = s.find("items"); i != s.end()) walk(*i, path + "[]");
    if (auto d = s.find("definitions"); d != s.end()) {
      for (auto it = d->begin(); it != d->end(); ++it) walk(*it, "#" + it.key());
    }
  };
  walk(schema, "");
  EXPECT_TRUE(undocumented.empty()) << undocumented.front();
}

// The examples point at ../../../shared/data from data/scenarios/, i.e. the shared folder beside
// the project's checkout. From a checkout elsewhere (a worktree) the same text is validated with
// its folder placed where those paths reach AUVPLAN_SHARED_DATA_DIR.
// Examples that use only committed files (no "shared/data" in their text) stay in their folder.
std::string example_base_dir(const std::filesystem::path& file, const std::string& text) {
  if (text.find("shared/data") == std::string::npos) return file.parent_path().string();
  const std::filesystem::path shared = std::filesystem::weakly_canonical(AUVPLAN_SHARED_DATA_DIR);
  const std::filesystem::path natural = std::filesystem::weakly_canonical(file.parent_path() / "../../../shared/data");
  if (natural == shared) return file.parent_path().string();
  return (shared.parent_path().parent_path() / "project" / "data" / "scenarios").string();
}

TEST(ScenarioValidation, ShippedExampleFilesAreValid) {
  const std::filesystem::path dir = std::filesystem::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios";
  if (!std::filesystem::is_directory(std::string(AUVPLAN_SHARED_DATA_DIR))) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent: the examples point into it";
  }
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    auto sc = parse_scenario(text.str(), entry.path().string(), example_base_dir(entry.path(), text.str()));
    EXPECT_TRUE(sc) << entry.path() << ": " << sc.error().describe();
  }
  EXPECT_GE(files, 4u);
}

TEST(ScenarioValidation, WithoutUncertaintyZeroesEveryRadiusAndHalfWidth) {
  auto sc = parse_scenario(valid_scenario().dump());
  ASSERT_TRUE(sc);
  const Scenario d = without_uncertainty(*sc);
  EXPECT_FALSE(d.uncertainty.enabled);
  EXPECT_EQ(d.uncertainty.phi_mps, 0.0);
  EXPECT_EQ(d.uncertainty.theta_deg, 0.0);
  for (const HazardSpec& h : d.hazards) EXPECT_EQ(h.uncertainty_radius_m.value_or(-1.0), 0.0);
  EXPECT_EQ(d.hazards.size(), sc->hazards.size());  // hazards stay, as points (docs/design/algorithms.md#z26)
}

}  // namespace
}  // namespace auvplan

// ---- departure time (docs/evaluator.md#time-varying-currents) --------------------------------------

#include "auvplan/environment/utc_time.hpp"

namespace auvplan {
namespace {

TEST(UtcTime, ParsesIso8601UtcAndFormatsItBack) {
  // Known answers from GNU date (`date -u -d 2017-04-22T00:00:00Z +%s` = 1492819200, ...). The
  // first Paria GLO12 day is time = 590004 "hours since 1950-01-01" (ncdump), 2017-04-22T12:00:00Z.
  auto t = parse_utc_time("2017-04-22T00:00:00Z");
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 1492819200.0);
  EXPECT_EQ(*parse_utc_time("2017-04-22T12:00:00Z"), (590004.0 - 7305.0 * 24.0) * 3600.0);
  EXPECT_EQ(*parse_utc_time("1970-01-01T00:00Z"), 0.0);
  EXPECT_EQ(*parse_utc_time("2000-02-29T12:30:15+00:00"), 951827415.0);
  EXPECT_EQ(*parse_utc_time("1969-12-31T23:59:59Z"), -1.0);
  EXPECT_EQ(*parse_utc_time("2024-03-01"), 1709251200.0);
  EXPECT_DOUBLE_EQ(*parse_utc_time("2024-03-01T00:00:00.25Z"), 1709251200.25);
  EXPECT_EQ(format_utc_time(1492819200.0), "2017-04-22T00:00:00Z");
  EXPECT_EQ(format_utc_time(951827415.5), "2000-02-29T12:30:15.500Z");
  EXPECT_EQ(format_utc_time(-1.0), "1969-12-31T23:59:59Z");
  // Beyond about 3 million years (int64 overflow, year loops as long as the years): a number.
  EXPECT_EQ(format_utc_time(2.99004e198), "2.99004e+198 s from 1970-01-01T00:00:00Z");
  EXPECT_EQ(format_utc_time(-1e18), "-1e+18 s from 1970-01-01T00:00:00Z");
  // Round trip over 400 years of whole seconds at random.
  std::uint64_t x = 12345;
  for (int n = 0; n < 2000; ++n) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double s = static_cast<double>(static_cast<std::int64_t>(x >> 31) % 12623040000LL) - 2208988800.0;
    auto back = parse_utc_time(format_utc_time(s));
    ASSERT_TRUE(back) << format_utc_time(s);
    ASSERT_EQ(*back, s) << format_utc_time(s);
  }
}

TEST(UtcTime, RejectsNonUtcAndMalformedTimesNamingTheField) {
  for (const char* bad : {"2017-04-22T00:00:00", "2017-04-22T00:00:00+01:00", "2017-02-30T00:00Z", "22/04/2017",
                          "2017-04-22T25:00Z", "2017-04-22 00:00Z", ""}) {
    auto t = parse_utc_time(bad, "departure.time");
    ASSERT_FALSE(t) << bad;
    EXPECT_EQ(t.error().field, "departure.time") << bad;
    EXPECT_NE(t.error().message.find("ISO 8601"), std::string::npos);
  }
}

TEST(ScenarioValidation, DepartureIsParsedAsUtcAndEveryProblemNamesItsField) {
  json doc = valid_scenario();
  doc["departure"] = {{"earliest", "2017-04-22T00:00:00Z"}, {"latest", "2017-04-23T12:00:00Z"}};
  ASSERT_TRUE(issues_for(doc).empty()) << dump(issues_for(doc));
  auto sc = parse_scenario(doc.dump(), "test.json");
  ASSERT_TRUE(sc);
  EXPECT_EQ(sc->departure.earliest_s, 1492819200.0);
  EXPECT_EQ(sc->departure.latest_s, 1492819200.0 + 36 * 3600.0);
  doc["departure"] = {{"time", "2017-04-22T06:00Z"}};
  sc = parse_scenario(doc.dump(), "test.json");
  ASSERT_TRUE(sc);
  EXPECT_EQ(sc->departure.earliest_s, 1492819200.0 + 6 * 3600.0);
  EXPECT_FALSE(sc->departure.latest_s);

  doc["departure"] = {{"time", "tomorrow"}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.time")) << dump(issues_for(doc));
  doc["departure"] = {{"earliest", "2017-04-23T00:00Z"}, {"latest", "2017-04-22T00:00Z"}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.latest")) << dump(issues_for(doc));
  doc["departure"] = {{"latest", "2017-04-22T00:00Z"}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.latest"));
  doc["departure"] = {{"time", "2017-04-22T00:00Z"}, {"earliest", "2017-04-22T00:00Z"}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.time"));
  doc["departure"] = json::object();
  EXPECT_TRUE(has_issue(issues_for(doc), "departure"));
  doc["departure"] = {{"when", "2017-04-22T00:00Z"}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.when")) << dump(issues_for(doc));
  doc["departure"] = {{"time", 12}};
  EXPECT_TRUE(has_issue(issues_for(doc), "departure.time")) << dump(issues_for(doc));
}

TEST(ScenarioValidation, CurrentTimeModeVaryingIsAcceptedWithoutAnIndex) {
  json doc = valid_scenario();
  doc["currents"] = {{"source", "files"}, {"files", {"/nonexistent.nc"}}, {"time", {{"mode", "varying"}, {"index", 1}}}};
  const auto issues = issues_for(doc);
  EXPECT_TRUE(has_issue(issues, "currents.time.index")) << dump(issues);
  EXPECT_FALSE(has_issue(issues, "currents.time.mode")) << dump(issues);
}

}  // namespace
}  // namespace auvplan
