// `auvplan certify` end to end: a route file in, certificate.json out (docs/certification.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>
#include <string>

namespace {

namespace fs = std::filesystem;

// The chosen route (route-3) of `auvplan plan --population 20 --iterations 30 --threads 1` on
// paper-map1 (seed 1), as a control polygon file; start and end are replaced by the scenario's.
const char* kRoute = R"({"free_points": [
  {"lon_deg": 123.444137, "lat_deg": 1.425354, "depth_m": 10.921},
  {"lon_deg": 124.043030, "lat_deg": 2.475114, "depth_m": 12.607},
  {"lon_deg": 125.186154, "lat_deg": 3.125073, "depth_m": 1142.428},
  {"lon_deg": 124.966811, "lat_deg": 2.915392, "depth_m": 1056.488}]})";

TEST(CertifyCli, WritesACertificateWithVerdictsOptionsAndInputHashes) {
  const fs::path dir = fs::temp_directory_path() / ("auvplan_certify_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path route = dir / "route.json";
  std::ofstream(route) << kRoute;
  const std::string cmd = std::string(AUVPLAN_CLI_PATH) + " certify " + route.string() + " paper-map1 --hull-radius 5 --out " +
                          (dir / "out").string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_NE(rc, -1);
  const int exit_code = WEXITSTATUS(rc);
  EXPECT_TRUE(exit_code == 0 || exit_code == 4) << exit_code;
  std::ifstream in(dir / "out" / "certificate.json");
  ASSERT_TRUE(in.good()) << "certificate.json not written";
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["format"], "auvplan-certificate");
  EXPECT_EQ(doc["properties"].size(), 8u);
  EXPECT_TRUE(doc["properties"].contains("seabed_clearance"));
  EXPECT_EQ(doc["options"]["hull_radius_m"], 5.0);
  EXPECT_EQ(doc["inputs"]["route_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(exit_code == 0, doc["overall"] == "proven");
  fs::remove_all(dir);
}

TEST(CertifyCli, AMissingRouteFileIsAnInputError) {
  const std::string cmd = std::string(AUVPLAN_CLI_PATH) + " certify /no/such/route.json > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 3);
}

}  // namespace
