// `auvplan experiment paper --quick` and `auvplan robustness` end to end at very reduced sizes
// (the CI form of docs/reproduction.md's experiment; the sizes here test the plumbing, not the claims).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str(), nullptr, false);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("auvplan_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

int run(const std::string& args) {
  const std::string cmd = std::string(AUVPLAN_CLI_PATH) + " " + args + " > /dev/null 2>&1";
  return std::system(cmd.c_str());
}

// The exit code of the command (docs/cli.md), or -1 if it did not exit normally.
int exit_code(const std::string& args) {
  const int status = run(args);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExperimentCli, QuickPaperExperimentWritesEveryTable) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("experiment");
  ASSERT_EQ(run("experiment paper --quick --seeds 1 2 --population 8 --iterations 4 --samples 20 --stress --replan --out " + dir.string()), 0);
  ASSERT_TRUE(fs::exists(dir / "paper_tables.md"));
  const auto j = read_json(dir / "paper_tables.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j["mode"], "quick");
  EXPECT_EQ(j["table2"].size(), 5u);
  EXPECT_EQ(j["table3"].size(), 5u);
  EXPECT_EQ(j["table7"].size(), 9u);
  EXPECT_EQ(j["table7"][0]["per_seed"].size(), 2u);
  EXPECT_EQ(j["table1"][0]["routes"].size(), j["table5"][0]["routes"].size());
  EXPECT_EQ(j["table4"][0]["routes"].size(), j["table6"][0]["routes"].size());
  EXPECT_EQ(j["claim"]["cases"], 18);
  EXPECT_EQ(j["table7_stress"].size(), 2u);
  EXPECT_EQ(j["table7_replan"].size(), 9u);
  fs::remove_all(dir);
}

// A real scenario in place of the synthetic maps (the Paria run of docs/reproduction.md §5.1
// uses this with data/scenarios/paria.json): Tables 1, 2, 4-7 on it, no Table 3 without a second map.
TEST(ExperimentCli, RunsOnAScenarioFileWithoutASecondMap) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("experiment_file");
  const std::string scenario = std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/sweep/map1_small.json";
  ASSERT_EQ(run("experiment paper --quick --seeds 1 --population 8 --iterations 3 --samples 10 --map1 " + scenario +
                " --map2 none --hazard-radius 4000 --out " + dir.string()),
            0);
  const auto j = read_json(dir / "paper_tables.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j["settings"]["map1"], scenario);
  EXPECT_EQ(j["settings"]["map2"], "");
  EXPECT_EQ(j["settings"]["hazard_radius_m"], 4000.0);
  EXPECT_TRUE(j.contains("table2"));
  EXPECT_FALSE(j.contains("table3"));
  std::ifstream md(dir / "paper_tables.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_EQ(text.str().find("## Table 3"), std::string::npos);
  EXPECT_NE(text.str().find("## Table 1 — IMOSBOA archive, " + scenario), std::string::npos);
  EXPECT_EQ(text.str().find("synthetic: not the paper's data"), std::string::npos);
  // A missing scenario is an input error naming it.
  EXPECT_EQ(run("experiment paper --quick --map1 /nonexistent.json --out " + dir.string()) >> 8, 3);
  fs::remove_all(dir);
}

TEST(RobustnessCli, ReadsAResultAndWritesPerRouteSamples) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("robustness");
  ASSERT_EQ(run("plan paper-map1 --population 8 --iterations 5 --quiet --out " + dir.string()), 0);
  ASSERT_TRUE(fs::exists(dir / "result.json"));
  ASSERT_EQ(run("robustness " + (dir / "result.json").string() + " --samples 30 --truncate --out " + dir.string()), 0);
  const auto j = read_json(dir / "robustness.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j["format"], "auvplan-robustness");
  ASSERT_FALSE(j["routes"].empty());
  for (const auto& r : j["routes"]) {
    EXPECT_EQ(r["time_samples_s"].size(), 30u);
    EXPECT_EQ(r["danger_samples"].size(), 30u);
  }
  // Same seed, other thread count: identical file content.
  const fs::path dir2 = dir / "again";
  ASSERT_EQ(run("robustness " + (dir / "result.json").string() +
                " --samples 30 --truncate --threads 2 --out " + dir2.string()), 0);
  EXPECT_EQ(read_json(dir2 / "robustness.json")["routes"], j["routes"]);
  EXPECT_NE(run("robustness " + (dir / "missing.json").string()), 0);
  fs::remove_all(dir);
}

// Without --out, robustness.json goes beside the result.json it assesses (not into the current
// directory); an empty --out is a usage error.
TEST(RobustnessCli, WritesBesideTheResultByDefault) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("robustness_default_out");
  ASSERT_EQ(run("plan paper-map1 --population 8 --iterations 5 --quiet --out " + dir.string()), 0);
  const fs::path elsewhere = fresh_dir("robustness_cwd");
  fs::create_directories(elsewhere);
  const fs::path previous = fs::current_path();
  fs::current_path(elsewhere);
  const int code = exit_code("robustness " + (dir / "result.json").string() + " --samples 20");
  const int empty_out = exit_code("robustness " + (dir / "result.json").string() + " --samples 20 --out ''");
  fs::current_path(previous);
  EXPECT_EQ(code, 0);
  EXPECT_TRUE(fs::exists(dir / "robustness.json"));
  EXPECT_FALSE(fs::exists(elsewhere / "robustness.json"));
  EXPECT_EQ(empty_out, 2);
  fs::remove_all(dir);
  fs::remove_all(elsewhere);
}

// An --out that cannot be a directory (a regular file on its path) is reported before the work,
// with exit code 5: with a million realisations, or plans of 10^6 iterations, a check made after
// the work would not return within the test's time limit. A bad input file creates no directory.
TEST(OutputDirectoryCli, AnUnusableOutIsReportedBeforeTheWork) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("unusable_out");
  ASSERT_EQ(run("plan paper-map1 --population 8 --iterations 5 --quiet --out " + dir.string()), 0);
  const fs::path blocker = dir / "a-file";
  { std::ofstream(blocker) << "not a directory\n"; }
  const std::string result = (dir / "result.json").string();
  EXPECT_EQ(exit_code("robustness " + result + " --samples 1000000 --out " + (blocker / "sub").string()), 5);
  EXPECT_EQ(exit_code("compare paper-map1 --seeds 1 --population 8 --iterations 1000000 --samples 10 --out " +
                      (blocker / "sub").string()),
            5);
  EXPECT_EQ(exit_code("certify " + result + " --out " + (blocker / "sub").string()), 5);
  EXPECT_EQ(exit_code("compare paper-map1 --out ''"), 2);
  EXPECT_EQ(exit_code("certify " + result + " --out ''"), 2);
  // A missing result file: an input error, and the --out it named is not created.
  EXPECT_EQ(exit_code("robustness " + (dir / "missing.json").string() + " --out " + (dir / "never").string()), 3);
  EXPECT_FALSE(fs::exists(dir / "never"));
  fs::remove_all(dir);
}

// `robustness --plots` draws the per-route histograms (monte_carlo.png) and nothing else: the
// plan's own figures in the folder are left as they were.
TEST(RobustnessCli, PlotsWritesTheHistogramFigure) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 has no matplotlib (apt install python3-matplotlib)";
  }
  const fs::path dir = fresh_dir("robustness_plots");
  ASSERT_EQ(run("plan paper-map1 --population 8 --iterations 5 --quiet --out " + dir.string()), 0);
  ASSERT_EQ(run("robustness " + (dir / "result.json").string() + " --samples 40 --plots --out " + dir.string()), 0);
  ASSERT_TRUE(fs::exists(dir / "monte_carlo.png"));
  std::ifstream png(dir / "monte_carlo.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_FALSE(fs::exists(dir / "map.png"));  // --histograms-only
  fs::remove_all(dir);
}

TEST(CompareCli, PlansEveryStrategyAndWritesTheComparison) {
  if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  const fs::path dir = fresh_dir("compare");
  ASSERT_EQ(run("compare paper-map1 --seeds 1 2 --population 8 --iterations 3 --samples 10 --out " + dir.string()), 0);
  const auto j = read_json(dir / "comparison.json");
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j["format"], "auvplan-comparison");
  ASSERT_EQ(j["strategies"].size(), 6u);  // five interval strategies and MOSBOA
  for (const auto& s : j["strategies"]) {
    ASSERT_EQ(s["per_seed"].size(), 2u);
    EXPECT_EQ(s["per_seed"][0]["monte_carlo"].contains("infeasible"), true);
  }
  EXPECT_TRUE(fs::exists(dir / "comparison.md"));
  EXPECT_NE(run("compare no-such-scenario --out " + dir.string()), 0);
  fs::remove_all(dir);
}

}  // namespace
