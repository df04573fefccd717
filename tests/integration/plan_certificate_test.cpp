// `auvplan plan` certifies the chosen route over its continuous curve by default (docs/certification.md) and
// writes certificate.json beside result.json; --no-certify skips it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("auvplan_plan_cert_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

int run(const std::string& arguments, const std::filesystem::path& stdout_file) {
  const std::string command = std::string(AUVPLAN_CLI_PATH) + " " + arguments + " > " + stdout_file.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(PlanCertificate, PlanWritesACertificateOfTheChosenRouteByDefault) {
  const auto out = scratch("default");
  const auto log = std::filesystem::temp_directory_path() / ("auvplan_plan_cert_log_" + std::to_string(::getpid()));
  const int code = run("plan --iterations 20 --seed 3 --out " + out.string(), log);
  ASSERT_TRUE(code == 0 || code == 4) << read_all(log);
  ASSERT_TRUE(std::filesystem::exists(out / "certificate.json")) << read_all(log);
  const auto doc = nlohmann::json::parse(read_all(out / "certificate.json"));
  EXPECT_EQ(doc["format"], "auvplan-certificate");
  const std::string overall = doc["overall"].get<std::string>();
  EXPECT_TRUE(overall == "proven" || overall == "refuted" || overall == "unknown") << overall;
  // Exit 0 only with a proven route handed out.
  EXPECT_EQ(code == 0, overall == "proven") << read_all(log);
  const std::string id = doc["inputs"]["route_id"].get<std::string>();
  EXPECT_NE(read_all(log).find("certificate of " + id + " over its continuous curve: " + overall), std::string::npos)
      << read_all(log);
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

// --require-proven: exit 0 exactly when the chosen route's certificate is Proven (Map 1's default
// plans are), and it cannot be combined with --no-certify (a usage error). The exit code 4 of a
// curve that is not Proven is pinned on the real Paria plan
// (CliEndToEnd.PlanExplainsEveryPropertyItsCertificateDoesNotProve).
TEST(PlanCertificate, RequireProvenFollowsTheCertificate) {
  const auto out = scratch("require");
  const auto log = std::filesystem::temp_directory_path() / ("auvplan_plan_cert_log3_" + std::to_string(::getpid()));
  const int code = run("plan --iterations 20 --seed 3 --require-proven --out " + out.string(), log);
  const auto doc = nlohmann::json::parse(read_all(out / "certificate.json"));
  EXPECT_EQ(code, doc["overall"] == "proven" ? 0 : 4) << read_all(log);
  EXPECT_EQ(run("plan --iterations 5 --require-proven --no-certify --out " + out.string(), log), 2) << read_all(log);
  EXPECT_EQ(run("plan --iterations 5 --require-proven --allow-unproven --out " + out.string(), log), 2)
      << read_all(log);
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

TEST(PlanCertificate, NoCertifySkipsTheCertificate) {
  const auto out = scratch("skip");
  const auto log = std::filesystem::temp_directory_path() / ("auvplan_plan_cert_log2_" + std::to_string(::getpid()));
  ASSERT_EQ(run("plan --iterations 5 --no-certify --out " + out.string(), log), 0) << read_all(log);
  EXPECT_TRUE(std::filesystem::exists(out / "result.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "certificate.json"));
  // Not certified, so not handed out as flyable: the route files say so in their names.
  EXPECT_TRUE(std::filesystem::exists(out / "route.uncertified.gpx"));
  EXPECT_FALSE(std::filesystem::exists(out / "route.gpx"));
  const auto result = nlohmann::json::parse(read_all(out / "result.json"));
  EXPECT_TRUE(result["chosen_route"].is_null());
  EXPECT_FALSE(result["choice"]["certified"].get<bool>());
  EXPECT_NE(read_all(log).find("uncertified"), std::string::npos) << read_all(log);
  std::filesystem::remove_all(out);
  std::filesystem::remove(log);
}

}  // namespace
