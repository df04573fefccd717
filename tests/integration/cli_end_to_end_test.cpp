// End-to-end tests of the auvplan tool (docs/cli.md): they run the built binary (AUVPLAN_CLI_PATH)
// into temporary directories and check what a user gets: result.json against docs/result.schema.json,
// routes.geojson, route.gpx, waypoints.csv, the figures, byte-identical results for equal seeds, and
// the documented exit code with a one-line message for bad command lines and bad files.
// g++ 12 reports a false -Wrestrict inside valijson's json_pointer string handling (inlined
// std::string::replace, GCC bug 105329); only that diagnostic is silenced, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>
#include <vector>

#include "support/cli_runner.hpp"

namespace {

using namespace auvplan::testing::cli;

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Small budgets: the tests check the files, not the quality of the routes.
constexpr const char* kSmallBudget = "--population 8 --iterations 4";

// run_cli from the working directory `cwd` (relative paths in ARGS are read from there).
RunResult run_cli_in(const std::string& args, const TempDir& dir, const fs::path& cwd) {
  return run_cli("--version >/dev/null && cd " + quoted(cwd.string()) + " && " + quoted(AUVPLAN_CLI_PATH) + " " + args, dir);
}

std::string schema_path() { return std::string(AUVPLAN_SOURCE_DIR) + "/docs/result.schema.json"; }

// Validates `document` against docs/result.schema.json; the messages of every failure, or "".
std::string schema_errors(const Json& document) {
  const Json schema_doc = Json::parse(read_text(schema_path()));
  valijson::Schema schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_doc);
  parser.populateSchema(schema_adapter, schema);
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(document);
  if (validator.validate(schema, target, &results)) return "";
  std::string messages;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    std::string where;
    for (const std::string& part : error.context) where += part;
    messages += where + ": " + error.description + "\n";
  }
  return messages;
}

// Everything before the "timing" member, which docs/result.md documents as the only
// non-deterministic part (it is the last member of the root object).
std::string without_timing(const std::string& text) {
  const std::size_t at = text.find("\n  \"timing\": ");
  if (at == std::string::npos) return text;
  return text.substr(0, at);
}

bool python_has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

// Checks the four output files of a plan in `out` against each other and the scenario region.
void expect_valid_outputs(const fs::path& out) {
  ASSERT_TRUE(fs::exists(out / "result.json"));
  const Json result = Json::parse(read_text(out / "result.json"));
  EXPECT_EQ(schema_errors(result), "");
  ASSERT_TRUE(result["routes"].is_array());
  ASSERT_FALSE(result["routes"].empty());
  const Json& region = result["scenario"]["region"];
  const double lon_min = region["lon_min_deg"], lon_max = region["lon_max_deg"];
  const double lat_min = region["lat_min_deg"], lat_max = region["lat_max_deg"];
  const double depth_max = region["depth_max_m"];

  // routes.geojson: a FeatureCollection with one LineString per archived route, [lon, lat, elevation].
  const Json geo = Json::parse(read_text(out / "routes.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  ASSERT_TRUE(geo["features"].is_array());
  ASSERT_EQ(geo["features"].size(), result["routes"].size());
  for (std::size_t k = 0; k < geo["features"].size(); ++k) {
    const Json& f = geo["features"][k];
    EXPECT_EQ(f["type"], "Feature");
    EXPECT_TRUE(f["properties"].is_object());
    ASSERT_EQ(f["geometry"]["type"], "LineString");
    const Json& coordinates = f["geometry"]["coordinates"];
    ASSERT_TRUE(coordinates.is_array());
    ASSERT_GE(coordinates.size(), 2U);  // RFC 7946 3.1.4: two or more positions
    EXPECT_EQ(coordinates.size(), result["routes"][k]["waypoints"].size());
    for (const Json& p : coordinates) {
      ASSERT_TRUE(p.is_array());
      ASSERT_EQ(p.size(), 3U);
      const double lon = p[0], lat = p[1], elevation = p[2];
      EXPECT_GE(lon, lon_min - 1e-9);
      EXPECT_LE(lon, lon_max + 1e-9);
      EXPECT_GE(lat, lat_min - 1e-9);
      EXPECT_LE(lat, lat_max + 1e-9);
      EXPECT_LE(elevation, 1e-9);  // under water: elevation = -depth
      EXPECT_GE(elevation, -depth_max - 1e-6);
    }
  }

  // route.gpx: GPX 1.1 with the route handed out as a <rte> of points spaced along its continuous
  // curve, each with a depth and arrival times, and the dense curve as a <trk>; when no route is
  // proven the files are route.uncertified.gpx / waypoints.uncertified.csv.
  std::size_t chosen = 0;
  for (const Json& r : result["routes"]) chosen += r["chosen"].get<bool>() ? 1 : 0;
  EXPECT_EQ(chosen, 1U);
  const bool certified = result["choice"]["certified"].get<bool>();
  const fs::path gpx_path = out / (certified ? "route.gpx" : "route.uncertified.gpx");
  const fs::path csv_path = out / (certified ? "waypoints.csv" : "waypoints.uncertified.csv");
  EXPECT_FALSE(fs::exists(out / (certified ? "route.uncertified.gpx" : "route.gpx")));
  pugi::xml_document gpx;
  const pugi::xml_parse_result parsed = gpx.load_file(gpx_path.c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  const pugi::xml_node root = gpx.child("gpx");
  ASSERT_TRUE(root);
  EXPECT_STREQ(root.attribute("version").value(), "1.1");
  EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.topografix.com/GPX/1/1");
  EXPECT_STREQ(root.child("rte").child("type").text().get(), certified ? "certified" : "uncertified");
  const auto in_region = [&](const pugi::xml_node& p) {
    const double lat = p.attribute("lat").as_double(1e9);
    const double lon = p.attribute("lon").as_double(1e9);
    EXPECT_GE(lat, lat_min - 1e-9);
    EXPECT_LE(lat, lat_max + 1e-9);
    EXPECT_GE(lon, lon_min - 1e-9);
    EXPECT_LE(lon, lon_max + 1e-9);
    EXPECT_TRUE(p.child("ele"));
  };
  std::size_t rtept = 0;
  for (const pugi::xml_node& p : root.child("rte").children("rtept")) {
    ++rtept;
    in_region(p);
    EXPECT_TRUE(p.child("time")) << "each route point has its earliest arrival";
    EXPECT_TRUE(p.child("extensions").child("auvplan:depth_m"));
    EXPECT_TRUE(p.child("extensions").child("auvplan:latest_arrival"));
  }
  EXPECT_GE(rtept, 2U);
  std::size_t trkpt = 0;
  for (const pugi::xml_node& p : root.child("trk").child("trkseg").children("trkpt")) {
    ++trkpt;
    in_region(p);
  }
  EXPECT_GT(trkpt, 2U);

  // waypoints.csv: a comment line, the header, then one row per route point.
  std::ifstream csv(csv_path);
  std::string comment, header;
  ASSERT_TRUE(std::getline(csv, comment));
  EXPECT_EQ(comment.rfind("# ", 0), 0U) << comment;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_EQ(header.rfind("index,lon_deg,lat_deg,depth_m,distance_m,earliest_utc,latest_utc", 0), 0U) << header;
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty()) continue;
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), std::count(header.begin(), header.end(), ',')) << line;
  }
  EXPECT_EQ(rows, rtept);
}

void expect_png(const fs::path& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string bytes = read_text(path);
  ASSERT_GT(bytes.size(), 1000U) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

// The stderr of a failed run: exactly one line "auvplan: ..." naming the problem.
void expect_one_line_error(const RunResult& r, const std::string& naming) {
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.rfind("auvplan: ", 0), 0U) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(naming), std::string::npos) << "expected \"" << naming << "\" in: " << r.err;
}

TEST(CliEndToEnd, DefaultScenarioWritesValidResultGeoJsonGpxAndCsv) {
  TempDir dir;
  const RunResult r = run_cli(std::string("plan ") + kSmallBudget + " --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_outputs(dir / "out");
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  EXPECT_EQ(result["scenario"]["name"], "paper-map1");
  EXPECT_EQ(result["provenance"]["seed"], 1);
}

TEST(CliEndToEnd, SummaryTableListsEveryArchivedRouteAndMarksTheChosenOne) {
  TempDir dir;
  const RunResult r = run_cli(std::string("plan ") + kSmallBudget + " --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  for (const char* column : {"length km", "curve time 10^3 s", "curve danger", "sampled time 10^3 s", "sampled danger",
                             "smooth", "sampled model", "certificate"}) {
    EXPECT_NE(r.out.find(column), std::string::npos) << column << " missing in:\n" << r.out;
  }
  std::size_t marked = 0;
  for (const Json& route : result["routes"]) {
    const std::string id = route["id"];
    const std::size_t at = r.out.find(" " + id + " ");
    ASSERT_NE(at, std::string::npos) << id << " missing in:\n" << r.out;
    const std::size_t line_start = r.out.rfind('\n', at) + 1;
    const std::size_t line_end = r.out.find('\n', at);
    const std::string line = r.out.substr(line_start, line_end - line_start);
    EXPECT_EQ(line[0] == '*', route["chosen"].get<bool>()) << line;
    marked += line[0] == '*' ? 1U : 0U;
    EXPECT_NE(line.find(route["feasible"].get<bool>() ? "feasible" : "infeasible"), std::string::npos) << line;
    EXPECT_NE(line.find('['), std::string::npos) << "intervals expected in: " << line;
  }
  EXPECT_EQ(marked, 1U);
}

TEST(CliEndToEnd, QuietPrintsNothingAndVerbosePrintsTheEffectiveOptions) {
  TempDir dir;
  const RunResult quiet =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --out " + quoted((dir / "q").string()), dir);
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
  EXPECT_EQ(quiet.err, "");
  EXPECT_TRUE(fs::exists(dir / "q" / "result.json"));
  const RunResult verbose =
      run_cli(std::string("plan ") + kSmallBudget + " --verbose --out " + quoted((dir / "v").string()), dir);
  ASSERT_EQ(verbose.exit_code, 0) << verbose.err;
  EXPECT_NE(verbose.err.find("effective"), std::string::npos) << verbose.err;
  EXPECT_NE(verbose.err.find("population"), std::string::npos) << verbose.err;
  EXPECT_NE(verbose.out.find("route-1"), std::string::npos) << verbose.out;
}

TEST(CliEndToEnd, NoProgressBarWhenStandardErrorIsNotATerminal) {
  TempDir dir;
  const RunResult r = run_cli(std::string("plan ") + kSmallBudget + " --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("ETA"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
}

TEST(CliEndToEnd, PlotsWritesThreeNonEmptyPngFigures) {
  if (!python_has_matplotlib()) GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (apt install python3-matplotlib)";
  TempDir dir;
  const RunResult r =
      run_cli(std::string("plan ") + kSmallBudget + " --plots --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* figure : {"map.png", "route_3d.png", "pareto.png"}) expect_png(dir / "out" / figure);
  // No warning from matplotlib (e.g. non-monotonic pcolormesh coordinates) reaches the user.
  EXPECT_EQ(r.err.find("Warning"), std::string::npos) << r.err;
}

// data/scenarios/paria.json names its files relative to itself (../../../shared/data/...). In the
// main checkout that is AUVPLAN_SHARED_DATA_DIR; in another checkout the test plans a copy whose
// paths point there.

// data/scenarios/mesh-ridge.json uses only committed meshes (tests/data/meshes/): a TIN seabed with
// a ridge the route must climb over and a box wreck. Plan exits 0 (a feasible route was found; each
// leg's clearance is the certified mesh distance) and the certificate proves the seabed clearance
// of the chosen route's continuous curve against the mesh.
TEST(CliEndToEnd, MeshSeabedScenarioPlansAndCertifiesTheClearance) {
  TempDir dir;
  const fs::path scenario = fs::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / "mesh-ridge.json";
  const RunResult r = run_cli("plan " + quoted(scenario.string()) + " --seed 1 --population 20 --iterations 60 --out " +
                                  quoted((dir / "out").string()),
                              dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_valid_outputs(dir / "out");
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  EXPECT_EQ(result["scenario"]["name"], "mesh-ridge");
  // Both meshes are listed with their hashes.
  ASSERT_EQ(result["provenance"]["data_files"].size(), 2U);
  EXPECT_NE(result["provenance"]["data_files"][0]["path"].get<std::string>().find("ridge_tin.obj"), std::string::npos);
  EXPECT_NE(result["provenance"]["data_files"][1]["path"].get<std::string>().find("wreck_box.stl"), std::string::npos);
  const Json certificate = Json::parse(read_text(dir / "out" / "certificate.json"));
  EXPECT_EQ(certificate["properties"]["seabed_clearance"]["verdict"], "proven") << certificate.dump();
  // The margin is 10 m, so a proven clearance has a lower bound above it.
  EXPECT_GT(certificate["min_vertical_clearance_m"][0].get<double>(), 10.0);
}

TEST(CliEndToEnd, RealPariaScenarioPlansWithProvenanceOfEveryDataFile) {
  if (!fs::is_directory(AUVPLAN_SHARED_DATA_DIR)) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  }
  TempDir dir;
  const fs::path scenario = paria_scenario(dir);
  const RunResult r = run_cli("plan " + quoted(scenario.string()) + " " + kSmallBudget + " --out " +
                                  quoted((dir / "out").string()),
                              dir);
  // 4: no feasible route in so small a budget is a documented outcome; the files are still written.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.exit_code << " " << r.err;
  expect_valid_outputs(dir / "out");
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  EXPECT_EQ(result["scenario"]["name"], "paria");
  EXPECT_EQ(result["provenance"]["data_files"].size(), 9U);  // 8 daily current files + bathymetry
  for (const Json& f : result["provenance"]["data_files"]) EXPECT_EQ(f["sha256"].get<std::string>().size(), 64U);
  EXPECT_FALSE(result["map_preview"]["seabed"].is_null());
  EXPECT_FALSE(result["map_preview"]["currents"]["arrows"].empty());
  if (python_has_matplotlib()) {
    const std::string plot = "/usr/bin/python3 " + quoted(std::string(AUVPLAN_SOURCE_DIR) + "/tools/auvplan_plot.py") +
                             " " + quoted((dir / "out" / "result.json").string()) + " --out " +
                             quoted((dir / "out").string()) + " 2>" + quoted((dir / "plot.txt").string());
    ASSERT_EQ(std::system(plot.c_str()), 0) << read_text(dir / "plot.txt");
    for (const char* figure : {"map.png", "route_3d.png", "pareto.png"}) expect_png(dir / "out" / figure);
    EXPECT_EQ(read_text(dir / "plot.txt").find("Warning"), std::string::npos) << read_text(dir / "plot.txt");
  }
}

// A plan that hands out no proven route says why: on the paper's sampled model the Paria plan
// (N 30, T 600, seed 1) chose a curve that passes 8 mm inside the 5 m seabed margin and turns
// tighter than the 100 m radius between two samples (docs/certification.md). Now every archived
// route is certified and only a proven one is chosen; when none is, the exit code is 4, stderr has
// one line per property of the best candidate that is not proven, the route files are named
// *.uncertified.* and chosen_route is null. Either outcome is checked against certificate.json.
TEST(CliEndToEnd, PlanExplainsEveryPropertyItsCertificateDoesNotProve) {
  if (!fs::is_directory(AUVPLAN_SHARED_DATA_DIR)) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  }
  TempDir dir;
  const fs::path scenario = paria_scenario(dir);
  const RunResult r = run_cli("plan " + quoted(scenario.string()) + " --between-samples sampled --out " +
                                  quoted((dir / "out").string()),
                              dir);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.exit_code << " " << r.err;
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  const Json certificate = Json::parse(read_text(dir / "out" / "certificate.json"));
  EXPECT_EQ(certificate["inputs"]["route_id"], result["candidate_route"]);
  EXPECT_EQ(certificate["inputs"]["run_id"], result["run_id"]);
  std::size_t not_proven = 0;
  for (const auto& [name, property] : certificate["properties"].items()) {
    const std::string verdict = property["verdict"].get<std::string>();
    const bool listed = r.err.find("  " + name + " " + verdict + ":") != std::string::npos;
    if (verdict == "proven") {
      EXPECT_FALSE(listed) << name << "\n" << r.err;
    } else {
      ++not_proven;
      EXPECT_TRUE(listed) << name << " " << verdict << "\n" << r.err;
    }
  }
  EXPECT_EQ(r.exit_code == 0, certificate["overall"] == "proven") << r.err;
  EXPECT_EQ(result["chosen_route"].is_null(), r.exit_code == 4);
  EXPECT_EQ(fs::exists(dir / "out" / "route.uncertified.gpx"), r.exit_code == 4);
  EXPECT_EQ(fs::exists(dir / "out" / "route.gpx"), r.exit_code == 0);
  std::printf("[ coverage ] %zu propert%s not proven on the sampled-model Paria plan (exit %d)\n", not_proven,
              not_proven == 1 ? "y" : "ies", r.exit_code);
}

// --between-samples curve: the vehicle limits and the seabed margin also hold on the continuous
// curve (docs/evaluator.md, "Between the samples"). The default Paria plan (N 30, T 600, seed 1) has
// a chosen curve that its certificate refutes (seabed and turning radius between two samples,
// docs/certification.md); re-checked with the curve's bounds, that route is infeasible for both
// reasons, and the plan made with them chooses a route whose certificate is Proven. Its result
// records the option, and evaluate and robustness read the route back with it.
TEST(CliEndToEnd, PlanningWithTheCurveBetweenSamplesGivesAProvenPariaRoute) {
  if (!fs::is_directory(AUVPLAN_SHARED_DATA_DIR)) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  }
  TempDir dir;
  const std::string scenario = quoted(paria_scenario(dir).string());
  const RunResult sampled = run_cli(
      "plan " + scenario + " --between-samples sampled --allow-unproven --quiet --out " +
          quoted((dir / "sampled").string()),
      dir);
  ASSERT_EQ(sampled.exit_code, 0) << sampled.err;
  const Json sampled_result = Json::parse(read_text(dir / "sampled" / "result.json"));
  EXPECT_EQ(sampled_result["options"]["evaluator"]["between_samples"], "sampled");
  const std::string sampled_route = quoted((dir / "sampled" / "result.json").string());
  const RunResult as_planned = run_cli("evaluate " + sampled_route, dir);
  EXPECT_EQ(as_planned.exit_code, 0) << as_planned.err;
  const RunResult rechecked = run_cli("evaluate " + sampled_route + " --between-samples curve", dir);
  EXPECT_EQ(rechecked.exit_code, 4) << rechecked.out;
  EXPECT_NE(rechecked.out.find("seabed_clearance at leg"), std::string::npos) << rechecked.out;
  EXPECT_NE(rechecked.out.find("turning_radius at leg"), std::string::npos) << rechecked.out;

  const RunResult curve = run_cli("plan " + scenario + " --between-samples curve --require-proven --quiet --out " +
                                      quoted((dir / "curve").string()),
                                  dir);
  ASSERT_EQ(curve.exit_code, 0) << curve.out << curve.err;
  expect_valid_outputs(dir / "curve");
  const Json curve_result = Json::parse(read_text(dir / "curve" / "result.json"));
  EXPECT_EQ(curve_result["options"]["evaluator"]["between_samples"], "curve");
  const Json certificate = Json::parse(read_text(dir / "curve" / "certificate.json"));
  EXPECT_EQ(certificate["overall"], "proven") << certificate.dump();
  const std::string curve_route = quoted((dir / "curve" / "result.json").string());
  const RunResult reread = run_cli("evaluate " + curve_route, dir);
  EXPECT_EQ(reread.exit_code, 0) << reread.out;
  EXPECT_NE(reread.out.find("feasible"), std::string::npos) << reread.out;
  const RunResult mc = run_cli("robustness " + curve_route + " --samples 20 --out " + quoted((dir / "mc").string()), dir);
  EXPECT_EQ(mc.exit_code, 0) << mc.err;
}

// Time-varying currents (docs/evaluator.md#time-varying-currents) and a departure window from the command line; the departure is
// chosen inside the window and reported in ISO 8601 UTC, and evaluate rebuilds the same model.
TEST(CliEndToEnd, PariaWithTimeVaryingCurrentsChoosesTheDepartureInTheWindow) {
  if (!fs::is_directory(AUVPLAN_SHARED_DATA_DIR)) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  }
  TempDir dir;
  const fs::path scenario = paria_scenario(dir);
  const RunResult r =
      run_cli("plan " + quoted(scenario.string()) + " --population 8 --iterations 20 --no-certify" +
                  " --current-time-mode varying --depart 2017-04-22T12:00:00Z" +
                  " --depart-latest 2017-04-24T12:00:00Z --out " + quoted((dir / "out").string()),
              dir);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.exit_code << " " << r.err;
  expect_valid_outputs(dir / "out");
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  EXPECT_EQ(result["scenario"]["currents"]["time_mode"], "varying");
  EXPECT_EQ(result["scenario"]["currents"]["snapshots"], 8);
  EXPECT_EQ(result["scenario"]["currents"]["first_time_utc"], "2017-04-22T12:00:00Z");
  for (const Json& route : result["routes"]) {
    const double t = route["departure"]["time_s"].get<double>();
    EXPECT_GE(t, 1492862400.0);                // 2017-04-22T12:00:00Z
    EXPECT_LE(t, 1492862400.0 + 2 * 86400.0);  // 2017-04-24T12:00:00Z
    EXPECT_TRUE(route["departure"]["chosen_by_optimiser"].get<bool>());
    EXPECT_EQ(route["departure"]["time_utc"].get<std::string>().substr(0, 8), "2017-04-");
  }
  EXPECT_NE(r.out.find("(chosen in the departure window)"), std::string::npos) << r.out;
  const RunResult e = run_cli(
      "evaluate " + quoted((dir / "out" / "result.json").string()) + " " + quoted(scenario.string()), dir);
  EXPECT_NE(e.out.find("varying (follows the arrival time), 8 snapshot(s)"), std::string::npos)
      << e.out << e.err;
  EXPECT_NE(e.out.find("departure                 2017-04-2"), std::string::npos) << e.out;
}

TEST(CliBadInput, MalformedOrNonUtcDepartureIsAnErrorNamingTheFlag) {
  TempDir dir;
  for (const char* bad : {"--depart 2017-04-22T12:00:00", "--depart tomorrow",
                          "--depart 2017-04-22T12:00Z --depart-latest 2017-04-21T12:00Z",
                          "--depart-latest 2017-04-21T12:00Z"}) {
    const RunResult r = run_cli(std::string("plan ") + bad + " --out " + quoted((dir / "out").string()), dir);
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.err.find("--depart"), std::string::npos) << bad << ": " << r.err;
  }
  const RunResult builtin =
      run_cli("plan --current-time-mode varying --out " + quoted((dir / "out").string()), dir);
  EXPECT_NE(builtin.exit_code, 0);
  EXPECT_NE(builtin.err.find("--current-time-mode"), std::string::npos) << builtin.err;
}

TEST(CliEndToEnd, SameSeedGivesByteIdenticalResultApartFromTiming) {
  TempDir dir;
  const std::string command = std::string("plan --seed 7 ") + kSmallBudget + " --quiet --out " +
                              quoted((dir / "out").string());
  const RunResult first = run_cli(command, dir);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string first_text = read_text(dir / "out" / "result.json");
  const std::string first_geojson = read_text(dir / "out" / "routes.geojson");
  const RunResult second = run_cli(command, dir);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const std::string second_text = read_text(dir / "out" / "result.json");
  ASSERT_NE(without_timing(first_text).size(), first_text.size()) << "no \"timing\" member found";
  EXPECT_EQ(without_timing(first_text), without_timing(second_text));
  EXPECT_EQ(first_geojson, read_text(dir / "out" / "routes.geojson"));
  // And "timing" is the only thing the comparison left out: it is the root's last member.
  const nlohmann::ordered_json parsed = nlohmann::ordered_json::parse(first_text);
  EXPECT_EQ(parsed.back(), parsed["timing"]);
}

TEST(CliEndToEnd, OneAndTwoThreadsGiveIdenticalRoutes) {
  TempDir dir;
  const std::string common = std::string("plan --seed 3 ") + kSmallBudget + " --quiet";
  const RunResult one = run_cli(common + " --threads 1 --out " + quoted((dir / "t1").string()), dir);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const RunResult two = run_cli(common + " --threads 2 --out " + quoted((dir / "t2").string()), dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const Json a = Json::parse(read_text(dir / "t1" / "result.json"));
  const Json b = Json::parse(read_text(dir / "t2" / "result.json"));
  EXPECT_EQ(a["routes"].dump(), b["routes"].dump());
  EXPECT_EQ(a["convergence"].dump(), b["convergence"].dump());
  EXPECT_EQ(read_text(dir / "t1" / "routes.geojson"), read_text(dir / "t2" / "routes.geojson"));
  EXPECT_EQ(read_text(dir / "t1" / "route.gpx"), read_text(dir / "t2" / "route.gpx"));
}

// ---- bad command lines and bad files: documented exit code, one line naming the problem ----

TEST(CliBadInput, UnknownOptionIsAUsageError) {
  TempDir dir;
  const RunResult r = run_cli("plan --no-such-option", dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "--no-such-option");
}

TEST(CliBadInput, ZeroPopulationIsAUsageErrorNamingTheOption) {
  TempDir dir;
  const RunResult r = run_cli("plan --population 0 --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "--population");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliBadInput, UnknownAlgorithmIsAUsageErrorNamingTheValue) {
  TempDir dir;
  const RunResult r = run_cli("plan --algorithm nope", dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "nope");
  EXPECT_NE(r.err.find("--algorithm"), std::string::npos) << r.err;
}

TEST(CliBadInput, MissingScenarioFileIsAnInputError) {
  TempDir dir;
  const std::string missing = (dir / "no-such-scenario.json").string();
  const RunResult r = run_cli("plan " + quoted(missing) + " --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(r.exit_code, 3);
  expect_one_line_error(r, "no-such-scenario");
}

TEST(CliBadInput, ScenarioWithWrongTypesIsAnInputErrorNamingTheField) {
  TempDir dir;
  const fs::path scenario = dir / "wrong-types.json";
  write_text(scenario, R"({"name": "bad", "region": {"lon_min_deg": "west", "lon_max_deg": 1, "lat_min_deg": 0,
    "lat_max_deg": 1, "depth_min_m": 0, "depth_max_m": 100},
    "start": {"lon_deg": 0.1, "lat_deg": 0.1, "depth_m": 10}, "end": {"lon_deg": 0.9, "lat_deg": 0.9, "depth_m": 10},
    "auv_speed_mps": 1})");
  const RunResult r = run_cli("plan " + quoted(scenario.string()) + " --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(r.exit_code, 3);
  expect_one_line_error(r, "lon_min_deg");
}

TEST(CliBadInput, OutputUnderARegularFileIsAnOutputErrorBeforeAnyPlanning) {
  TempDir dir;
  write_text(dir / "a-file", "not a directory\n");
  const RunResult r = run_cli("plan --iterations 100000 --quiet --out " + quoted((dir / "a-file" / "out").string()), dir);
  EXPECT_EQ(r.exit_code, 5);
  expect_one_line_error(r, "a-file");
}

TEST(CliBadInput, OutputIsARegularFileIsAnOutputError) {
  TempDir dir;
  write_text(dir / "a-file", "not a directory\n");
  const RunResult r = run_cli("plan --iterations 100000 --quiet --out " + quoted((dir / "a-file").string()), dir);
  EXPECT_EQ(r.exit_code, 5);
  expect_one_line_error(r, "a-file");
  EXPECT_EQ(read_text(dir / "a-file"), "not a directory\n");
}

TEST(CliBadInput, EarlierResultSurvivesAFailedRun) {
  TempDir dir;
  fs::create_directories(dir / "out");
  write_text(dir / "out" / "result.json", "{\"earlier\": true}\n");
  const RunResult bad_scenario =
      run_cli("plan " + quoted((dir / "missing.json").string()) + " --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(bad_scenario.exit_code, 3);
  EXPECT_EQ(read_text(dir / "out" / "result.json"), "{\"earlier\": true}\n");
  // A failure while writing (routes.geojson cannot replace a directory of that name) leaves the
  // earlier result.json in place too: no output file is replaced unless all can be.
  fs::create_directories(dir / "out" / "routes.geojson" / "blocker");
  const RunResult bad_output =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(bad_output.exit_code, 5);
  expect_one_line_error(bad_output, "routes.geojson");
  EXPECT_EQ(read_text(dir / "out" / "result.json"), "{\"earlier\": true}\n");
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "out")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "temporary left: " << e.path();
  }
}

TEST(CliBadInput, EvaluateMalformedRouteFileIsAnInputError) {
  TempDir dir;
  write_text(dir / "route.json", "{\"control_points\": [1, 2,");
  const RunResult r = run_cli("evaluate " + quoted((dir / "route.json").string()), dir);
  EXPECT_EQ(r.exit_code, 3);
  expect_one_line_error(r, "route.json");
  write_text(dir / "route2.json", R"({"free_points": [{"lon_deg": "x", "lat_deg": 0, "depth_m": 1}]})");
  const RunResult typed = run_cli("evaluate " + quoted((dir / "route2.json").string()), dir);
  EXPECT_EQ(typed.exit_code, 3);
  expect_one_line_error(typed, "free_points[0]");
}

// A result.json edited by hand or by another tool: every field that evaluate, certify and
// robustness read back, given another type (or, for the uncertainty, a value out of range), is an
// input error (exit 3) naming the field, never an internal error (exit 70, which nlohmann's
// type_error used to reach: {"format": 5}).
// The result.json of a small uncertified plan of the default scenario, in DIR/out.
fs::path small_result(const TempDir& dir) {
  const RunResult plan =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --no-certify --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(plan.exit_code, 0) << plan.err;
  return dir / "out" / "result.json";
}

TEST(CliBadInput, MistypedFieldsOfAResultFileAreInputErrorsNamingTheField) {
  TempDir dir;
  const fs::path written = small_result(dir);
  ASSERT_TRUE(fs::exists(written));
  const Json result = Json::parse(read_text(written));
  std::size_t chosen = 0;
  for (std::size_t k = 0; k < result["routes"].size(); ++k) {
    if (result["routes"][k]["chosen"].get<bool>()) chosen = k;
  }
  const std::string c = std::to_string(chosen);
  struct Case {
    const char* command;
    std::string pointer;
    Json value;
    std::string naming;
  };
  const std::vector<Case> cases = {
      {"evaluate", "/format", 5, "format: expected a string, got 5"},
      {"certify", "/format", Json::array({1}), "format: expected a string"},
      {"evaluate", "/chosen_route", 7, "chosen_route: expected a string"},
      {"certify", "/routes/0/id", 3, "routes[0].id: expected a string"},
      {"evaluate", "/routes/0", "route", "routes[0]: expected a JSON object"},
      {"evaluate", "/provenance/scenario/source", 1, "provenance.scenario.source: expected a string"},
      {"evaluate", "/provenance/scenario", "paper-map1", "provenance.scenario: expected a JSON object"},
      {"evaluate", "/routes/0/chosen", "yes", "routes[0].chosen: expected true or false"},
      {"evaluate", "/routes/" + c + "/departure", 5, "routes[" + c + "].departure: expected a JSON object"},
      {"evaluate", "/routes/" + c + "/departure", Json{{"time_s", "noon"}}, "routes[" + c + "].departure.time_s"},
      {"robustness", "/provenance/strategy", 1, "provenance.strategy: expected a string"},
      {"robustness", "/routes/0/chosen", 1, "routes[0].chosen: expected true or false"},
      {"robustness", "/routes/0/id", false, "routes[0].id: expected a string"},
      {"robustness", "/scenario/uncertainty", 3, "scenario.uncertainty: expected a JSON object"},
      {"robustness", "/scenario/uncertainty/enabled", 1, "scenario.uncertainty.enabled: expected true or false"},
      {"robustness", "/scenario/uncertainty/phi_mps", "0.05", "scenario.uncertainty.phi_mps: expected a finite number"},
      {"robustness", "/scenario/uncertainty/phi_mps", -0.1, "scenario.uncertainty.phi_mps: expected a finite number >= 0"},
      {"robustness", "/scenario/uncertainty/theta_deg", 500, "scenario.uncertainty.theta_deg: expected a number in [0, 180]"},
  };
  for (std::size_t n = 0; n < cases.size(); ++n) {
    const Case& k = cases[n];
    SCOPED_TRACE(std::string(k.command) + " " + k.pointer + " = " + k.value.dump());
    Json edited = result;
    edited[Json::json_pointer(k.pointer)] = k.value;
    const fs::path file = dir / ("edited-" + std::to_string(n) + ".json");
    write_text(file, edited.dump(2));
    const std::string extra = std::string(k.command) == "robustness" ? " --samples 5 --out " + quoted((dir / "mc").string()) : "";
    const RunResult r = run_cli(std::string(k.command) + " " + quoted(file.string()) + extra, dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    expect_one_line_error(r, k.naming);
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
}

// Counts that would not fit in memory are usage errors naming the option (robustness --samples
// 10^14 used to end in "internal error: std::bad_alloc"), and so are thread counts out of range
// and a sweep's empty --out; CLI11's positive-number check, whose message printed DBL_MAX in full,
// is a plain range.
TEST(CliBadInput, OversizedCountsAreUsageErrorsNamingTheOption) {
  TempDir dir;
  const fs::path written = small_result(dir);
  ASSERT_TRUE(fs::exists(written));
  const std::string result = quoted(written.string());
  for (const std::string& args : {"robustness " + result + " --samples 99999999999999", std::string("compare --samples 100000001"),
                                  std::string("experiment --samples 100000001")}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, "--samples");
    EXPECT_NE(r.err.find("not in range"), std::string::npos) << r.err;
  }
  // Thread counts: checked on the command line, before any work (robustness started one thread
  // per realisation up to the count; a sweep failed every job with the library's message, exit 7).
  write_text(dir / "sweep.json", R"({"name": "t", "scenarios": ["paper-map1"], "strategies": ["sboa"], "seeds": [1],
                                     "optimiser": {"population": 4, "iterations": 1}, "monte_carlo": {"samples": 2}})");
  const std::string never = " --out " + quoted((dir / "never").string());
  for (const std::string& args :
       {"robustness " + result + " --samples 3 --threads 100000" + never, "sweep " + quoted((dir / "sweep.json").string()) + " --threads 0" + never,
        "compare paper-map1 --seeds 1 --samples 0 --threads 0" + never, "experiment paper --quick --threads 100000" + never}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, "--threads: Value");
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
  const RunResult empty_out = run_cli("sweep " + quoted((dir / "sweep.json").string()) + " --out ''", dir);
  EXPECT_EQ(empty_out.exit_code, 2) << empty_out.err;
  expect_one_line_error(empty_out, "--out: expected a directory path, got an empty one");
  const RunResult boxes = run_cli("certify " + result + " --max-boxes 0", dir);
  EXPECT_EQ(boxes.exit_code, 2) << boxes.err;
  expect_one_line_error(boxes, "--max-boxes: Value 0 not in range 1 to");
  EXPECT_EQ(boxes.err.find("179769"), std::string::npos) << boxes.err;
  const RunResult hull = run_cli("certify " + result + " --hull-radius -1", dir);
  EXPECT_EQ(hull.exit_code, 2) << hull.err;
  expect_one_line_error(hull, "--hull-radius: expected a number in 0 .. 1e+07 m, got '-1'");
  EXPECT_EQ(hull.err.find("179769"), std::string::npos) << hull.err;
}

// Real-valued options with a domain are checked while parsing, with a message naming the option
// and its range. robustness --phi / --theta / --radius were checked only by MonteCarloOptions,
// whose message named its own field ("MonteCarloOptions: phi_mps"); CLI::Range printed its bounds
// with six decimals ("0.000000 to 1000000.000000").
TEST(CliBadInput, RealOptionsOutsideTheirDomainNameTheOptionAndTheRange) {
  TempDir dir;
  const fs::path written = small_result(dir);
  ASSERT_TRUE(fs::exists(written));
  const std::string result = quoted(written.string());
  const std::string never = " --out " + quoted((dir / "never").string());
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"robustness " + result + " --phi -0.1", "--phi: expected a finite number >= 0 m/s, got '-0.1'"},
           {"robustness " + result + " --phi nan", "--phi: expected a finite number >= 0 m/s, got 'nan'"},
           {"robustness " + result + " --phi 0.1x", "--phi: expected a finite number >= 0 m/s, got '0.1x'"},
           {"robustness " + result + " --theta 181", "--theta: expected a number in 0 .. 180 degrees, got '181'"},
           {"robustness " + result + " --radius -5", "--radius: expected a finite number >= 0 m, got '-5'"},
           {"robustness " + result + " --radius inf", "--radius: expected a finite number >= 0 m, got 'inf'"},
           {"experiment paper --quick --hazard-radius 2e6", "--hazard-radius: expected a number in 0 .. 1e+06 m, got '2e6'"},
           {"certify " + result + " --hull-radius 1e8", "--hull-radius: expected a number in 0 .. 1e+07 m, got '1e8'"}}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args + never, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, message);
    EXPECT_EQ(r.err.find("MonteCarloOptions"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
  // The bounds themselves are accepted (a run with 2 realisations at the edge of the domain).
  const RunResult edge = run_cli("robustness " + result + " --samples 2 --phi 0 --theta 180 --radius 0" + never, dir);
  EXPECT_EQ(edge.exit_code, 0) << edge.err;
}

// experiment: an explicit 0 for --population, --iterations or --samples used to mean "the mode's
// default" and ran silently; a population above the optimiser's limit failed only after the first
// tables had been computed; and --out was made only after the whole run, so a run of tens of
// minutes was lost to an output directory that could not be written.
TEST(CliBadInput, ExperimentChecksItsCountsAndItsOutputBeforeRunning) {
  TempDir dir;
  const std::string never = " --out " + quoted((dir / "never").string());
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--population 0", "--population: Value 0 not in range 4 to 100000"},
           {"--population 100001", "--population: Value 100001 not in range 4 to 100000"},
           {"--iterations 0", "--iterations: Value 0 not in range 1 to 10000000"},
           {"--samples 0", "--samples: Value 0 not in range 1 to 100000000"}}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli("experiment paper --quick " + args + never, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, message);
    EXPECT_EQ(r.err.find("seed 1:"), std::string::npos) << "ran before failing: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
  // An output directory that cannot be made: reported before any plan (no progress lines).
  write_text(dir / "file", "not a directory");
  const RunResult blocked =
      run_cli("experiment paper --quick --seeds 1 --population 4 --iterations 1 --samples 2 --out " +
                  quoted((dir / "file" / "sub").string()),
              dir);
  EXPECT_EQ(blocked.exit_code, 5) << blocked.err;
  EXPECT_EQ(blocked.err.find("seed 1:"), std::string::npos) << "ran before failing: " << blocked.err;
  EXPECT_NE(blocked.err.find("sub"), std::string::npos) << blocked.err;
}

// The commands that read a result.json back find its scenario again and check it is the one it was
// planned with. certify used paper-map1 whatever the result recorded (a route of another map got a
// library's message about B-spline control points, or a certificate on the wrong map); a scenario
// or data file edited since the plan was used without a word; a relative scenario path not found
// from another directory read as if the user had typed it.
TEST(CliReadBack, AResultIsReadOnItsOwnUnchangedScenario) {
  TempDir dir;
  const std::string scenario_text = R"({
    "name": "readback",
    "region": {"lon_min_deg": 123, "lon_max_deg": 127, "lat_min_deg": 1, "lat_max_deg": 5, "depth_max_m": 1500},
    "start": {"lon_deg": 123.25, "lat_deg": 1.25, "depth_m": 50},
    "end": {"lon_deg": 126.11, "lat_deg": 3.91, "depth_m": 100},
    "auv_speed_mps": 0.9,
    "currents": {"source": "builtin", "builtin": "paper-map1", "grid": {"nx": 40, "ny": 40}},
    "bathymetry": {"source": "builtin", "builtin": "paper-map1"}
  })";
  fs::create_directories(dir / "work");
  write_text(dir / "work" / "readback.json", scenario_text);
  // Planned from dir/work with a relative scenario path, as a user would.
  const RunResult plan = run_cli_in(std::string("plan readback.json ") + kSmallBudget + " --quiet --no-certify --out out",
                                 dir, dir / "work");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const std::string result = quoted((dir / "work" / "out" / "result.json").string());
  const std::string out = " --out " + quoted((dir / "certs").string());

  // From the directory plan ran in: each command uses the recorded scenario, unchanged.
  const RunResult certify = run_cli_in("certify out/result.json" + out, dir, dir / "work");
  EXPECT_TRUE(certify.exit_code == 0 || certify.exit_code == 4) << certify.err;
  EXPECT_NE(certify.out.find("on readback:"), std::string::npos) << certify.out;
  const RunResult evaluate = run_cli_in("evaluate out/result.json", dir, dir / "work");
  EXPECT_TRUE(evaluate.exit_code == 0 || evaluate.exit_code == 4) << evaluate.err;
  EXPECT_NE(evaluate.out.find("on readback"), std::string::npos) << evaluate.out;
  const RunResult robustness = run_cli_in("robustness out/result.json --samples 2 --out " + quoted((dir / "mc").string()), dir, dir / "work");
  EXPECT_EQ(robustness.exit_code, 0) << robustness.err;

  // From elsewhere, the relative path is not found: the error names the result's field and why.
  for (const std::string& command : {"certify " + result + out, "evaluate " + result,
                                     "robustness " + result + " --samples 2" + out}) {
    SCOPED_TRACE(command);
    const RunResult r = run_cli(command, dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    expect_one_line_error(r, "provenance.scenario.source: the scenario the result was planned on, 'readback.json', is not found from the current directory");
  }

  // The scenario edited since the plan (a different hazard-free speed): refused, naming the hash.
  std::string edited = scenario_text;
  edited.replace(edited.find("0.9"), 3, "1.1");
  write_text(dir / "work" / "readback.json", edited);
  for (const std::string& command : {"certify out/result.json" + out, std::string("evaluate out/result.json"),
                                     "robustness out/result.json --samples 2" + out}) {
    SCOPED_TRACE(command);
    const RunResult r = run_cli_in(command, dir, dir / "work");
    EXPECT_EQ(r.exit_code, 3) << r.err;
    expect_one_line_error(r, "provenance.scenario.sha256: the scenario has changed since the plan");
  }
  // Naming a scenario on the command line is the way to evaluate a route elsewhere on purpose.
  const RunResult named = run_cli_in("evaluate out/result.json readback.json", dir, dir / "work");
  EXPECT_TRUE(named.exit_code == 0 || named.exit_code == 4) << named.err;

  // A route far from the named scenario: an input error naming the route file (not "CubicBSpline:
  // control_points[3]" or an "invalid_decision" verdict).
  write_text(dir / "far.json", R"({"free_points": [{"lon_deg": -65.0, "lat_deg": 11.5, "depth_m": 20},
                                                   {"lon_deg": -64.0, "lat_deg": 11.6, "depth_m": 20}]})");
  for (const std::string& command : {"certify " + quoted((dir / "far.json").string()) + " paper-map1" + out,
                                     "evaluate " + quoted((dir / "far.json").string()) + " paper-map1"}) {
    SCOPED_TRACE(command);
    const RunResult r = run_cli(command, dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    expect_one_line_error(r, "far.json: free_points[0]: free point 1 lies more than 10^4 km from scenario 'paper-map1'");
  }
}

// An empty input on the command line is a usage error naming the argument: it used to mean "not
// given", so `plan ''` planned the default scenario and `certify result.json ''` certified on it.
TEST(CliBadInput, AnEmptyInputArgumentIsAUsageError) {
  TempDir dir;
  const std::string never = " --out " + quoted((dir / "never").string());
  for (const auto& [args, argument] : std::vector<std::pair<std::string, std::string>>{
           {"plan ''" + never, "scenario"},
           {"certify ''" + never, "route"},
           {"certify route.json ''" + never, "scenario"},
           {"evaluate ''", "route"},
           {"evaluate route.json ''", "scenario"},
           {"robustness ''" + never, "result"},
           {"compare ''" + never, "scenario"},
           {"sweep ''" + never, "sweep"},
           {"inspect ''", "file"}}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, argument + ": expected a file path or a built-in name, got an empty one");
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
}

// A directory where a file is expected is named as one (it read as an empty file before: "not
// valid JSON: unexpected end of input", "not a JSON object", "format: expected a result.json").
TEST(CliBadInput, ADirectoryGivenAsAnInputFileIsAnInputErrorSayingSo) {
  TempDir dir;
  fs::create_directories(dir / "folder");
  const std::string folder = quoted((dir / "folder").string());
  const std::string out = " --out " + quoted((dir / "never").string());
  for (const auto& [args, kind] : std::vector<std::pair<std::string, std::string>>{
           {"plan " + folder + out, "scenario file"},
           {"evaluate " + folder, "route file"},
           {"certify " + folder + out, "route file"},
           {"robustness " + folder + out, "result file"},
           {"sweep " + folder + out, "sweep file"}}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args, dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    expect_one_line_error(r, "folder: is a directory, not a " + kind);
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
}

TEST(CliBadInput, EvaluateMissingRouteFileIsAnInputError) {
  TempDir dir;
  const RunResult r = run_cli("evaluate " + quoted((dir / "absent.json").string()), dir);
  EXPECT_EQ(r.exit_code, 3);
  expect_one_line_error(r, "absent.json");
}

TEST(CliBadInput, InspectOfANonNetcdfFileIsAnInputError) {
  TempDir dir;
  write_text(dir / "not-netcdf.nc", "this is plain text, not NetCDF\n");
  const RunResult r = run_cli("inspect " + quoted((dir / "not-netcdf.nc").string()), dir);
  EXPECT_EQ(r.exit_code, 3);
  expect_one_line_error(r, "not-netcdf.nc");
}

TEST(CliBadInput, UnknownSubcommandArgumentIsAUsageError) {
  TempDir dir;
  const RunResult r = run_cli("inspect", dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "file");
}

TEST(CliEndToEnd, EvaluateOfAWrittenResultReproducesTheChosenRoute) {
  TempDir dir;
  const RunResult plan =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const Json result = Json::parse(read_text(dir / "out" / "result.json"));
  bool chosen_feasible = false;
  for (const Json& route : result["routes"]) {
    if (route["chosen"].get<bool>()) chosen_feasible = route["feasible"].get<bool>();
  }
  const RunResult r = run_cli("evaluate " + quoted((dir / "out" / "result.json").string()), dir);
  EXPECT_EQ(r.exit_code, chosen_feasible ? 0 : 4) << r.err;
  EXPECT_NE(r.out.find("navigation time"), std::string::npos) << r.out;
}

TEST(CliEndToEnd, HelpAndVersionExitZero) {
  TempDir dir;
  const RunResult help = run_cli("--help", dir);
  EXPECT_EQ(help.exit_code, 0);
  for (const char* command : {"plan", "scenarios", "evaluate", "inspect", "selftest"}) {
    EXPECT_NE(help.out.find(command), std::string::npos) << command;
  }
  const RunResult version = run_cli("--version", dir);
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_FALSE(version.out.empty());
  const RunResult scenarios = run_cli("scenarios", dir);
  EXPECT_EQ(scenarios.exit_code, 0);
  EXPECT_NE(scenarios.out.find("paper-map1"), std::string::npos) << scenarios.out;
}

}  // namespace

namespace {

// Regression: `evaluate RESULT.json` without a scenario used to evaluate the route on the default
// scenario (paper-map1) whatever the result was planned on.
TEST(CliEndToEnd, EvaluateOfAResultDefaultsToTheResultsOwnScenario) {
  TempDir dir;
  const RunResult plan = run_cli(std::string("plan paper-map2 ") + kSmallBudget + " --quiet --out " +
                                     quoted((dir / "out").string()),
                                 dir);
  ASSERT_TRUE(plan.exit_code == 0 || plan.exit_code == 4) << plan.err;
  const RunResult r = run_cli("evaluate " + quoted((dir / "out" / "result.json").string()), dir);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.err;
  EXPECT_NE(r.out.find(" on paper-map2"), std::string::npos) << r.out;
}

}  // namespace

namespace {

// The schema check above is only worth something if the schema rejects what it should.
TEST(ResultSchema, RejectsAResultWithAMissingOrMistypedField) {
  TempDir dir;
  const RunResult plan =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --out " + quoted((dir / "out").string()), dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const Json good = Json::parse(read_text(dir / "out" / "result.json"));
  ASSERT_EQ(schema_errors(good), "");
  Json no_timing = good;
  no_timing.erase("timing");
  EXPECT_NE(schema_errors(no_timing), "");
  Json string_time = good;
  string_time["routes"][0]["time_s"]["lo"] = "soon";
  EXPECT_NE(schema_errors(string_time), "");
  Json bad_hash = good;
  bad_hash["provenance"]["scenario"]["sha256"] = "abc";
  EXPECT_NE(schema_errors(bad_hash), "");
  Json extra = good;
  extra["surprise"] = 1;
  EXPECT_NE(schema_errors(extra), "");
}

}  // namespace

namespace {

// Regression: CLI11 2.1 wrapped "--seed -1" round to 2^64 - 1 and planned with it.
TEST(CliBadInput, NegativeSeedIsAUsageError) {
  TempDir dir;
  const RunResult r = run_cli("plan --seed -1 --out " + quoted((dir / "out").string()), dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "--seed");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// Every seed option takes exactly the decimal integers 0 .. 2^64 - 1: CLI11 wrapped robustness's
// --seed -1 round to 2^64 - 1 and saturated plan's --seed 2^64 to it, running another seed than
// the one asked for without a word.
TEST(CliBadInput, SeedsOutsideTheUnsigned64BitRangeAreUsageErrors) {
  TempDir dir;
  const fs::path written = small_result(dir);
  ASSERT_TRUE(fs::exists(written));
  for (const std::string& args :
       {"robustness " + quoted(written.string()) + " --samples 3 --seed -1", std::string("plan --seed 18446744073709551616"),
        std::string("plan --seed 0x10"), std::string("compare paper-map1 --seeds 1 -2 --samples 0"),
        std::string("experiment paper --seeds 99999999999999999999")}) {
    SCOPED_TRACE(args);
    const RunResult r = run_cli(args + " --out " + quoted((dir / "never").string()), dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    expect_one_line_error(r, "expected a decimal integer in [0, 18446744073709551615]");
    EXPECT_FALSE(fs::exists(dir / "never"));
  }
  const RunResult largest = run_cli(std::string("plan ") + kSmallBudget + " --quiet --no-certify --seed 18446744073709551615 --out " +
                                        quoted((dir / "largest").string()),
                                    dir);
  EXPECT_EQ(largest.exit_code, 0) << largest.err;
}

// Regression: an empty --out gave "cannot create the directory: Invalid argument" naming nothing.
TEST(CliBadInput, EmptyOutputDirectoryIsAUsageErrorNamingTheOption) {
  TempDir dir;
  const RunResult r = run_cli("plan --out ''", dir);
  EXPECT_EQ(r.exit_code, 2);
  expect_one_line_error(r, "--out");
}

}  // namespace

namespace {

// When the figures cannot be made, the result files are still written and the exit code is 5.
TEST(CliBadInput, FailingPlotToolIsAnOutputErrorAfterTheResultFiles) {
  TempDir dir;
  ::setenv("AUVPLAN_PLOT_TOOL", (dir / "no-such-plot-tool.py").c_str(), 1);
  const RunResult r =
      run_cli(std::string("plan ") + kSmallBudget + " --quiet --plots --out " + quoted((dir / "out").string()), dir);
  ::unsetenv("AUVPLAN_PLOT_TOOL");
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_NE(r.err.find("auvplan: the figures could not be made"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "result.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "map.png"));
}

}  // namespace
