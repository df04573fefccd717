// What `auvplan plan` hands a user is flyable or says why (docs/cli.md, "Choosing the route"): on
// Map 1 seeds 1-10, the shipped real scenarios and Paria with a hazard across the direct path, a
// plan exits 0 with a chosen route whose certificate over the continuous curve is Proven, or 4 with
// one line per unproven property and files marked uncertified. Also: `auvplan export` and the GPX
// 1.1 schema, the time coverage of the current data, one consistent set of files per folder, and
// the command line's messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"

namespace {

using namespace auvplan::testing::cli;
using Json = nlohmann::json;

const std::string kSchema = std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/gpx/gpx-1.1.xsd";

// xmllint against the GPX 1.1 schema: "" when valid, else its messages.
std::string gpx_schema_errors(const fs::path& gpx, const TempDir& dir) {
  const fs::path log = dir / "xmllint.txt";
  const std::string command = "xmllint --noout --schema " + quoted(kSchema) + " " + quoted(gpx.string()) + " >" +
                              quoted(log.string()) + " 2>&1";
  return std::system(command.c_str()) == 0 ? std::string() : read_text(log) + "(exit non-zero)";
}

bool have_xmllint() { return std::system("xmllint --version >/dev/null 2>&1") == 0; }

// The two outcomes a plan may have, checked against its own files.
void expect_flyable_or_explained(const RunResult& r, const fs::path& out, const std::string& what) {
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << what << ": exit " << r.exit_code << "\n" << r.err;
  const Json result = Json::parse(read_text(out / "result.json"));
  if (r.exit_code == 0) {
    ASSERT_TRUE(result["chosen_route"].is_string()) << what;
    EXPECT_TRUE(result["choice"]["certified"].get<bool>()) << what;
    const Json certificate = Json::parse(read_text(out / "certificate.json"));
    EXPECT_EQ(certificate["overall"], "proven") << what;
    EXPECT_EQ(certificate["properties"]["hazard_standoff"]["verdict"], "proven") << what;
    EXPECT_EQ(certificate["inputs"]["route_id"], result["chosen_route"]) << what;
    EXPECT_TRUE(fs::exists(out / "route.gpx")) << what;
    EXPECT_FALSE(fs::exists(out / "route.uncertified.gpx")) << what;
    // The chosen route's own entry says proven as well.
    for (const Json& route : result["routes"]) {
      if (route["id"] == result["chosen_route"]) {
        EXPECT_EQ(route["certificate"]["overall"], "proven") << what;
      }
    }
  } else {
    EXPECT_TRUE(result["chosen_route"].is_null()) << what;
    EXPECT_FALSE(result["choice"]["certified"].get<bool>()) << what;
    EXPECT_FALSE(result["choice"]["reasons"].empty()) << what;
    EXPECT_TRUE(fs::exists(out / "route.uncertified.gpx")) << what;
    EXPECT_FALSE(fs::exists(out / "route.gpx")) << what;
    EXPECT_NE(r.err.find("no archived route is proven"), std::string::npos) << what << "\n" << r.err;
  }
  // Every archived route is certified and says so, in result.json and in routes.geojson.
  const Json geo = Json::parse(read_text(out / "routes.geojson"));
  ASSERT_EQ(geo["features"].size(), result["routes"].size());
  for (std::size_t k = 0; k < result["routes"].size(); ++k) {
    const Json& route = result["routes"][k];
    ASSERT_TRUE(route["certificate"].is_object()) << what << " " << route["id"];
    const Json& properties = geo["features"][k]["properties"];
    EXPECT_EQ(properties["certificate"], route["certificate_status"]) << what;
    EXPECT_TRUE(properties.contains("turning_radius_margin_lo")) << what;
    EXPECT_EQ(route["knots"].size(), route["control_points"].size() + 4) << what;
  }
}

class MapOneSeed : public ::testing::TestWithParam<int> {};

TEST_P(MapOneSeed, DefaultPlanIsProvenOrSaysWhy) {
  TempDir dir;
  const std::string seed = std::to_string(GetParam());
  const RunResult r = run_cli("plan --seed " + seed + " --quiet --out " + quoted((dir / "out").string()), dir);
  expect_flyable_or_explained(r, dir / "out", "Map 1 seed " + seed);
  // The decision box keeps the free points inside the depth limits by its inset: no curve runs on
  // the surface or at the deepest limit with a margin of exactly 0.
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  const double depth_min = result["scenario"]["region"]["depth_min_m"];
  const double depth_max = result["scenario"]["region"]["depth_max_m"];
  for (const Json& route : result["routes"]) {
    const Json& control = route["control_points"];
    for (std::size_t k = 3; k + 3 < control.size(); ++k) {
      const double depth = control[k]["depth_m"];
      EXPECT_GE(depth, depth_min + 0.999) << route["id"] << " free point " << k - 2;
      EXPECT_LE(depth, depth_max - 0.999) << route["id"] << " free point " << k - 2;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SeedsOneToTen, MapOneSeed, ::testing::Range(1, 11));

class ShippedScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScenario, DefaultPlanIsProvenOrSaysWhy) {
  if (!shared_data_present()) GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  TempDir dir;
  const fs::path scenario = shipped_scenario(dir, GetParam());
  const RunResult r = run_cli("plan " + quoted(scenario.string()) + " --threads 2 --quiet --out " +
                                  quoted((dir / "out").string()),
                              dir);
  expect_flyable_or_explained(r, dir / "out", GetParam());
}

INSTANTIATE_TEST_SUITE_P(RealData, ShippedScenario,
                         ::testing::Values("paria", "arctic20", "map1-etopo20", "map2-etopo20"));

// A hazard at the midpoint of start and end, l_min 15 km, l_max 30 km: the route handed out must
// keep its standoff proven (a route whose danger reaches 1 is never chosen).
TEST(FlyablePlans, PariaWithAHazardAcrossTheDirectPathNeverHandsOutAnUnprovenStandoff) {
  if (!shared_data_present()) GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  TempDir dir;
  Json scenario = Json::parse(shipped_scenario_text("paria"));
  const double lon = 0.5 * (scenario["start"]["lon_deg"].get<double>() + scenario["end"]["lon_deg"].get<double>());
  const double lat = 0.5 * (scenario["start"]["lat_deg"].get<double>() + scenario["end"]["lat_deg"].get<double>());
  scenario["hazards"].push_back(
      {{"name", "across the direct path"}, {"lon_deg", lon}, {"lat_deg", lat}, {"depth_m", 20}, {"l_min_m", 15000},
       {"l_max_m", 30000}});
  write_text(dir / "hazard.json", scenario.dump(2));
  const RunResult r = run_cli("plan " + quoted((dir / "hazard.json").string()) + " --threads 2 --quiet --out " +
                                  quoted((dir / "out").string()),
                              dir);
  expect_flyable_or_explained(r, dir / "out", "Paria with a hazard across the direct path");
}

// --choose: fastest is the proven route of least curve T+, safest the one of least H+.
TEST(FlyablePlans, ChooseFastestAndSafestPickTheExtremesOfTheProvenRoutes) {
  TempDir dir;
  for (const char* rule : {"fastest", "safest", "knee", "smoothest"}) {
    const fs::path out = dir / rule;
    const RunResult r = run_cli(std::string("plan --iterations 100 --quiet --choose ") + rule + " --out " +
                                    quoted(out.string()),
                                dir);
    ASSERT_EQ(r.exit_code, 0) << rule << "\n" << r.err;
    const Json result = Json::parse(read_text(out / "result.json"));
    EXPECT_EQ(result["choice"]["rule"], rule);
    double best = 1e300;
    std::string best_id;
    double chosen_value = 0.0;
    for (const Json& route : result["routes"]) {
      if (route["certificate"]["overall"] != "proven") continue;
      const double v = std::string(rule) == "fastest" ? route["curve"]["time_s"]["hi"].get<double>()
                       : std::string(rule) == "safest" ? route["curve"]["danger"]["hi"].get<double>()
                                                       : route["smoothness"]["s"].get<double>();
      if (v < best) {
        best = v;
        best_id = route["id"];
      }
      if (route["id"] == result["chosen_route"]) chosen_value = v;
    }
    if (std::string(rule) != "knee") {
      EXPECT_EQ(chosen_value, best) << rule << ": chose " << result["chosen_route"] << ", best " << best_id;
    }
  }
  const RunResult bad = run_cli("plan --choose quickest --out " + quoted((dir / "bad").string()), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--choose"), std::string::npos) << bad.err;
}

TEST(FlyablePlans, ExportWritesAnyArchivedRouteAsSchemaValidGpxCsvAndGeoJson) {
  if (!have_xmllint()) GTEST_SKIP() << "xmllint (libxml2-utils) not installed";
  TempDir dir;
  const RunResult plan = run_cli("plan --iterations 60 --quiet --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(gpx_schema_errors(dir / "out" / "route.gpx", dir), "");
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  const std::string other = result["routes"].back()["id"];
  const std::string res = quoted((dir / "out" / "result.json").string());
  const RunResult gpx = run_cli("export " + res + " --route " + other + " --format gpx --spacing 5000 --out " +
                                    quoted((dir / "other.gpx").string()),
                                dir);
  ASSERT_TRUE(gpx.exit_code == 0 || gpx.exit_code == 4) << gpx.err;
  EXPECT_EQ(gpx_schema_errors(dir / "other.gpx", dir), "");
  const std::string text = read_text(dir / "other.gpx");
  EXPECT_NE(text.find("<name>paper-map1 " + other), std::string::npos);
  // Points every 5 km along a ~445 km curve, first and last the scenario's start and end.
  std::size_t points = 0;
  for (std::size_t at = text.find("<rtept "); at != std::string::npos; at = text.find("<rtept ", at + 1)) ++points;
  EXPECT_GE(points, 80U);
  EXPECT_LE(points, 100U);
  EXPECT_NE(text.find("<rtept lat=\"1.250000000\" lon=\"123.250000000\">"), std::string::npos);
  // The default: the chosen route; csv and geojson.
  const RunResult csv = run_cli("export " + res + " --format csv --out " + quoted((dir / "chosen.csv").string()), dir);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(read_text(dir / "chosen.csv").find(result["chosen_route"].get<std::string>()), std::string::npos);
  const RunResult geo = run_cli("export " + res + " --format geojson --out " + quoted((dir / "chosen.geojson").string()), dir);
  ASSERT_EQ(geo.exit_code, 0) << geo.err;
  const Json feature = Json::parse(read_text(dir / "chosen.geojson"))["features"][0];
  EXPECT_EQ(feature["properties"]["certificate"], "proven");
  // Bad input: one line naming the option, nothing written.
  for (const std::string& bad : {std::string("--route route-99 --format gpx --out x.gpx"),
                                 std::string("--format gpx --spacing 0 --out x.gpx"),
                                 std::string("--format kml --out x.gpx"),
                                 "--format gpx --out " + quoted(dir.path().string())}) {
    const RunResult r = run_cli("export " + res + " " + bad, dir);
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_FALSE(fs::exists(dir / "x.gpx")) << bad;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  // The schema check can fail: a coordinate in exponent notation is not an xsd:decimal.
  std::string broken = read_text(dir / "other.gpx");
  broken.replace(broken.find("lat=\"") + 5, 1, "1e0");
  write_text(dir / "broken.gpx", broken);
  EXPECT_NE(gpx_schema_errors(dir / "broken.gpx", dir), "");
}

TEST(FlyablePlans, DepartureOrArrivalOutsideTheCurrentDataIsAnInputError) {
  if (!shared_data_present()) GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  TempDir dir;
  const std::string scenario = quoted(paria_scenario(dir).string());
  const std::string budget = " --population 8 --iterations 10 --quiet --out ";
  // Thirteen years after the data.
  const RunResult late = run_cli("plan " + scenario + " --current-time-mode varying --depart 2030-01-01T00:00:00Z" +
                                     budget + quoted((dir / "late").string()),
                                 dir);
  EXPECT_EQ(late.exit_code, 3) << late.err;
  EXPECT_NE(late.err.find("--depart"), std::string::npos) << late.err;
  EXPECT_NE(late.err.find("2017-04-22T12:00:00Z to 2017-04-29T12:00:00Z"), std::string::npos) << late.err;
  EXPECT_FALSE(fs::exists(dir / "late")) << "a refused plan leaves no folder behind";
  // Planned anyway on request: a warning, recorded in result.json and certificate.json.
  const RunResult allowed = run_cli("plan " + scenario +
                                        " --current-time-mode varying --depart 2030-01-01T00:00:00Z"
                                        " --allow-time-extrapolation" +
                                        budget + quoted((dir / "allowed").string()),
                                    dir);
  ASSERT_TRUE(allowed.exit_code == 0 || allowed.exit_code == 4) << allowed.err;
  EXPECT_NE(allowed.err.find("warning"), std::string::npos) << allowed.err;
  const Json result = Json::parse(read_text(dir / "allowed" / "result.json"));
  EXPECT_TRUE(result["time_extrapolation"]["allowed"].get<bool>());
  EXPECT_FALSE(result["time_extrapolation"]["warnings"].empty());
  const Json certificate = Json::parse(read_text(dir / "allowed" / "certificate.json"));
  EXPECT_TRUE(certificate["time_extrapolation"]["extrapolated"].get<bool>());
  // A one-snapshot file and a three-day departure window.
  Json one = Json::parse(shipped_scenario_text("paria"));
  one["currents"]["files"] = Json::array({one["currents"]["files"][0]});
  one["currents"]["time"] = {{"mode", "varying"}};
  write_text(dir / "one.json", one.dump(2));
  const RunResult window = run_cli("plan " + quoted((dir / "one.json").string()) +
                                       " --depart 2017-04-22T12:00:00Z --depart-latest 2017-04-25T12:00:00Z" + budget +
                                       quoted((dir / "window").string()),
                                   dir);
  EXPECT_EQ(window.exit_code, 3) << window.err;
  EXPECT_NE(window.err.find("window"), std::string::npos) << window.err;
  // Departing an hour before the last snapshot: every arrival is after the data.
  const RunResult arrival = run_cli("plan " + scenario + " --current-time-mode varying --depart 2017-04-29T11:00:00Z" +
                                        budget + quoted((dir / "arrival").string()),
                                    dir);
  EXPECT_EQ(arrival.exit_code, 3) << arrival.err;
  EXPECT_NE(arrival.err.find("currents.time"), std::string::npos) << arrival.err;
  EXPECT_NE(arrival.err.find("arrives after the last time"), std::string::npos) << arrival.err;
}

// plan --seed 1 then plan --seed 2 --no-certify into the same folder: nothing of the first run is
// left (certificate.json, route.gpx), and result.json names the files of its own run by hash.
TEST(FlyablePlans, AFolderHoldsTheFilesOfOneRunOnly) {
  TempDir dir;
  const std::string out = quoted((dir / "out").string());
  ASSERT_EQ(run_cli("plan --iterations 40 --quiet --out " + out, dir).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "certificate.json"));
  write_text(dir / "out" / "robustness.json", "{}");  // as `auvplan robustness` would have left it
  const RunResult second = run_cli("plan --seed 2 --iterations 40 --no-certify --quiet --out " + out, dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "certificate.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "route.gpx"));
  EXPECT_FALSE(fs::exists(dir / "out" / "robustness.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "route.uncertified.gpx"));
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  EXPECT_EQ(result["provenance"]["seed"], 2);
  ASSERT_FALSE(result["files"].empty());
  for (const Json& f : result["files"]) {
    const fs::path path = dir / "out" / f["name"].get<std::string>();
    ASSERT_TRUE(fs::exists(path)) << path;
    const RunResult sum = run_cli("--version >/dev/null; sha256sum " + quoted(path.string()), dir);
    EXPECT_EQ(sum.out.substr(0, 64), f["sha256"].get<std::string>()) << path;
  }
}

TEST(FlyablePlans, CommandLineMessagesNameTheCauseAndLeaveNoEmptyFolder) {
  TempDir dir;
  // No feasible route: the violation kinds are named with their counts.
  const std::string slow = R"({
    "name": "too slow",
    "region": {"lon_min_deg": 123, "lon_max_deg": 127, "lat_min_deg": 1, "lat_max_deg": 5, "depth_max_m": 1500},
    "start": {"lon_deg": 123.25, "lat_deg": 1.25, "depth_m": 50},
    "end": {"lon_deg": 126.11, "lat_deg": 3.91, "depth_m": 100},
    "auv_speed_mps": 0.05,
    "currents": {"source": "builtin", "builtin": "paper-map1", "grid": {"nx": 40, "ny": 40}},
    "bathymetry": {"source": "builtin", "builtin": "paper-map1"}
  })";
  write_text(dir / "slow.json", slow);
  const RunResult none = run_cli("plan " + quoted((dir / "slow.json").string()) +
                                     " --population 8 --iterations 4 --quiet --out " + quoted((dir / "slow").string()),
                                 dir);
  EXPECT_EQ(none.exit_code, 4) << none.err;
  EXPECT_NE(none.err.find("no feasible route was found; the archived routes violate "), std::string::npos) << none.err;
  EXPECT_NE(none.err.find(" ("), std::string::npos) << none.err;
  // A data error after --out was prepared: no empty folder is left behind.
  Json missing = Json::parse(slow);
  missing["auv_speed_mps"] = 0.9;
  missing["bathymetry"] = {{"source", "file"}, {"file", (dir / "no-such-file.nc").string()}};
  write_text(dir / "missing.json", missing.dump());
  const RunResult data = run_cli("plan " + quoted((dir / "missing.json").string()) + " --quiet --out " +
                                     quoted((dir / "never").string()),
                                 dir);
  EXPECT_EQ(data.exit_code, 3) << data.err;
  EXPECT_FALSE(fs::exists(dir / "never"));
  // plan --help shows the defaults.
  const RunResult help = run_cli("plan --help", dir);
  for (const char* shown : {"(default: 30)", "(default: 600)", "(default: smoothest)", "(default: auvplan-out)"}) {
    EXPECT_NE(help.out.find(shown), std::string::npos) << shown;
  }
  EXPECT_EQ(help.out.find("18446744073709551615"), std::string::npos);
}

}  // namespace
