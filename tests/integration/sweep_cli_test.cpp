// `auvplan sweep` end to end (docs/sweep.md): results, failed jobs, resume, thread and rank
// independence. Sizes are tiny: these test the plumbing, not the paper's claims.
#include <gtest/gtest.h>

#include <cfenv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

#include "auvplan/sweep/sweep_spec.hpp"
#include "auvplan/sweep/sweep_store.hpp"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Json read_json(const fs::path& p) { return Json::parse(read_text(p), nullptr, false); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("auvplan_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs a shell command line; returns the exit status and keeps stderr in `err`.
int run(const std::string& command, const fs::path& err) {
  const std::string cmd = command + " > /dev/null 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string cli() { return AUVPLAN_CLI_PATH; }
std::string fixture(const std::string& name) { return std::string(AUVPLAN_SOURCE_DIR) + "/tests/data/sweep/" + name; }

// A sweep over the small Map 1 fixture: 2 strategies x 2 seeds, 4 test levels.
fs::path write_sweep(const fs::path& dir, bool with_failing_scenario) {
  Json spec = {{"name", "cli-test"},
               {"scenarios", Json::array({fixture("map1_small.json")})},
               {"strategies", {"sboa", "mosboa"}},
               {"seeds", {1, 2}},
               {"optimiser", {{"population", 8}, {"iterations", 5}}},
               {"monte_carlo",
                {{"samples", 40}, {"truncate", true}, {"levels", {{"theta_deg", {5, 20}}, {"phi_mps", {0.05, 0.15}}}}}}};
  if (with_failing_scenario) spec["scenarios"].push_back(fixture("map1_start_under_seabed.json"));
  const fs::path path = dir / "sweep.json";
  std::ofstream(path) << spec.dump(2);
  return path;
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(AUVPLAN_CLI_PATH)) GTEST_SKIP() << "auvplan executable not built: " << AUVPLAN_CLI_PATH;
  }
};

TEST_F(SweepCli, WritesEveryJobAndReportsTheFailedOnesWithTheirError) {
  const fs::path dir = fresh_dir("failures");
  const fs::path spec = write_sweep(dir, true);
  const fs::path out = dir / "out";
  EXPECT_EQ(run(cli() + " sweep " + spec.string() + " --out " + out.string(), dir / "err.txt"), 7)
      << read_text(dir / "err.txt");
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("is incomplete: 4 of 8 jobs done, 4 failed"), std::string::npos) << err;

  const Json result = read_json(out / "sweep_result.json");
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result["format"], "auvplan-sweep-result/1");
  EXPECT_EQ(result["job_count"], 8);
  EXPECT_EQ(result["done"], 4);
  EXPECT_EQ(result["failed"], Json::array({4, 5, 6, 7}));
  EXPECT_FALSE(result["complete"].get<bool>());
  for (std::size_t i = 0; i < 4; ++i) {
    const Json& job = result["jobs"][i];
    EXPECT_EQ(job["status"], "done");
    EXPECT_EQ(job["job"]["index"], i);
    const Json& chosen = job["plan"]["chosen"];
    ASSERT_TRUE(chosen.is_object());
    EXPECT_LE(chosen["time_s"][0].get<double>(), chosen["time_s"][1].get<double>());
    ASSERT_EQ(job["robustness"].size(), 4u);
    for (const Json& level : job["robustness"]) {
      EXPECT_EQ(level["samples"], 40);
      const double share = level["inside_planned_share"].get<double>();
      EXPECT_GE(share, 0.0);
      EXPECT_LE(share, 1.0);
      EXPECT_EQ(level["infeasible_frequency"].get<double>(), level["infeasible"].get<double>() / 40.0);
    }
  }
  // IMOSBOA's route, tested with draws truncated to its planned box (theta 5 <= 10, phi 0.05),
  // stays inside its planned intervals in every realisation (the 100 % rule of docs/reproduction.md).
  EXPECT_EQ(result["jobs"][0]["job"]["strategy"], "sboa");
  EXPECT_EQ(result["jobs"][0]["robustness"][0]["inside_planned_share"].get<double>(), 1.0);
  for (std::size_t i = 4; i < 8; ++i) {
    const Json& job = result["jobs"][i];
    EXPECT_EQ(job["status"], "failed");
    EXPECT_EQ(job["error"]["code"], "position_on_land");
    EXPECT_NE(job["error"]["message"].get<std::string>().find("job " + std::to_string(i)), std::string::npos);
    EXPECT_NE(job["error"]["message"].get<std::string>().find("under the seabed"), std::string::npos);
    EXPECT_TRUE(fs::exists(out / "jobs" / ("job-00000" + std::to_string(i) + ".failed.json")));
  }
  const std::string summary = read_text(out / "sweep_summary.md");
  EXPECT_NE(summary.find("## Failed jobs"), std::string::npos);
  fs::remove_all(dir);
}

TEST_F(SweepCli, ResumeRunsOnlyTheJobsNotYetDoneAndGivesTheSameResultSet) {
  const fs::path dir = fresh_dir("resume");
  const fs::path spec = write_sweep(dir, false);
  const fs::path out = dir / "out";
  ASSERT_EQ(run(cli() + " sweep " + spec.string() + " --out " + out.string(), dir / "err.txt"), 0)
      << read_text(dir / "err.txt");
  const std::string first = read_text(out / "sweep_result.json");
  const std::string job0 = read_text(out / "jobs" / "job-000000.json");

  // Job 1 lost, job 2 stale (its key no longer matches): both are redone, jobs 0 and 3 are kept.
  fs::remove(out / "jobs" / "job-000001.json");
  Json stale = read_json(out / "jobs" / "job-000002.json");
  stale["key"] = std::string(64, '0');
  std::ofstream(out / "jobs" / "job-000002.json") << stale.dump();
  ASSERT_EQ(run(cli() + " sweep " + spec.string() + " --out " + out.string(), dir / "err.txt"), 0)
      << read_text(dir / "err.txt");
  const Json timing = read_json(out / "sweep_timing.json");
  EXPECT_EQ(timing["resumed_jobs"], 2);
  ASSERT_EQ(timing["jobs"].size(), 2u);
  EXPECT_EQ(timing["jobs"][0]["index"], 1);
  EXPECT_EQ(timing["jobs"][1]["index"], 2);
  EXPECT_EQ(read_text(out / "jobs" / "job-000000.json"), job0);
  EXPECT_EQ(read_text(out / "sweep_result.json"), first);
  fs::remove_all(dir);
}

TEST_F(SweepCli, ResultsDoNotDependOnTheThreadCount) {
  const fs::path dir = fresh_dir("threads");
  const fs::path spec = write_sweep(dir, false);
  ASSERT_EQ(run(cli() + " sweep " + spec.string() + " --threads 1 --out " + (dir / "t1").string(), dir / "err.txt"), 0);
  ASSERT_EQ(run(cli() + " sweep " + spec.string() + " --threads 2 --out " + (dir / "t2").string(), dir / "err.txt"), 0);
  EXPECT_EQ(read_text(dir / "t1" / "sweep_result.json"), read_text(dir / "t2" / "sweep_result.json"));
  fs::remove_all(dir);
}

TEST_F(SweepCli, ABadSweepFileNamesItsFieldsAndWritesNothing) {
  const fs::path dir = fresh_dir("bad");
  std::ofstream(dir / "bad.json") << R"({"name": "bad", "scenarios": ["paper-map1"], "strategies": ["sboa"],
                                        "seeds": [1], "monte_carlo": {"samples": "many"}})";
  const fs::path out = dir / "out";
  EXPECT_EQ(run(cli() + " sweep " + (dir / "bad.json").string() + " --out " + out.string(), dir / "err.txt"), 3);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
  EXPECT_NE(err.find("monte_carlo.samples"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run(cli() + " sweep " + (dir / "none.json").string() + " --out " + out.string(), dir / "err.txt"), 3);
  EXPECT_NE(read_text(dir / "err.txt").find("sweep file not found"), std::string::npos);
  fs::remove_all(dir);
}

// MPI sweeps (docs/sweep.md#mpi): `mpirun -np 2` on one machine gives the single-process result set. Open MPI refuses
// to start as root unless told (--allow-run-as-root); --oversubscribe lets 2 ranks run on a
// machine whose scheduler grants fewer slots.
TEST_F(SweepCli, TwoMpiRanksGiveTheSameResultSetAsOneProcess) {
  const std::string mpirun = AUVPLAN_MPIRUN;
  if (mpirun.empty()) GTEST_SKIP() << "built without MPI (install libopenmpi-dev and reconfigure to run this test)";
  const fs::path dir = fresh_dir("mpi");
  const fs::path spec = write_sweep(dir, true);
  EXPECT_EQ(run(cli() + " sweep " + spec.string() + " --out " + (dir / "one").string(), dir / "err1.txt"), 7);
  EXPECT_EQ(run(mpirun + " --allow-run-as-root --oversubscribe -np 2 " + cli() + " sweep " + spec.string() +
                    " --out " + (dir / "two").string(),
                dir / "err2.txt"),
            7)
      << read_text(dir / "err2.txt");
  EXPECT_EQ(read_text(dir / "one" / "sweep_result.json"), read_text(dir / "two" / "sweep_result.json"));
  const Json timing = read_json(dir / "two" / "sweep_timing.json");
  EXPECT_EQ(timing["ranks"], 2);
  EXPECT_EQ(timing["jobs"].size(), 8u);
  // The failed jobs name the rank that ran them.
  const Json failure = read_json(dir / "two" / "jobs" / "job-000004.failed.json");
  EXPECT_TRUE(failure["rank"].is_number_integer());
  // Resume across ranks: nothing left but the failed jobs, which are retried (and fail again).
  EXPECT_EQ(run(mpirun + " --allow-run-as-root --oversubscribe -np 2 " + cli() + " sweep " + spec.string() +
                    " --out " + (dir / "two").string(),
                dir / "err3.txt"),
            7);
  const Json again = read_json(dir / "two" / "sweep_timing.json");
  EXPECT_EQ(again["resumed_jobs"], 4);
  EXPECT_EQ(again["jobs"].size(), 4u);
  EXPECT_EQ(read_text(dir / "one" / "sweep_result.json"), read_text(dir / "two" / "sweep_result.json"));
  fs::remove_all(dir);
}

// A build without MPI started by a launcher would have every rank run the whole sweep into the
// same folder: it refuses, naming the reason (the sanitizer build in CI is built without MPI).
TEST_F(SweepCli, WithoutMpiItRefusesToRunAsOneOfSeveralRanks) {
  if (!std::string(AUVPLAN_MPIRUN).empty()) GTEST_SKIP() << "built with MPI: the refusal only exists without it";
  const fs::path dir = fresh_dir("nompi");
  const fs::path spec = write_sweep(dir, false);
  EXPECT_EQ(run("OMPI_COMM_WORLD_SIZE=2 " + cli() + " sweep " + spec.string() + " --out " + (dir / "out").string(),
                dir / "err.txt"),
            2);
  EXPECT_NE(read_text(dir / "err.txt").find("built without MPI"), std::string::npos) << read_text(dir / "err.txt");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// The summary's medians (0.5 (a + b) over two seeds) and decimals (glibc's printf rounds in the
// caller's rounding mode) are the library's numbers: SweepStore::assemble gives the same files
// for a caller in FE_UPWARD as for one in round-to-nearest, and as the CLI wrote.
TEST_F(SweepCli, AssembledFilesDoNotDependOnTheCallersRoundingMode) {
  const fs::path dir = fresh_dir("rounding");
  const fs::path spec_path = write_sweep(dir, false);
  const fs::path out = dir / "out";
  ASSERT_EQ(run(cli() + " sweep " + spec_path.string() + " --out " + out.string(), dir / "err.txt"), 0)
      << read_text(dir / "err.txt");
  const std::string cli_summary = read_text(out / "sweep_summary.md");
  const std::string cli_result = read_text(out / "sweep_result.json");
  ASSERT_NE(cli_summary.find("| sboa |"), std::string::npos) << cli_summary;

  auto spec = auvplan::sweep::load_sweep_spec(spec_path.string());
  ASSERT_TRUE(spec) << spec.error().message;
  auto store = auvplan::sweep::SweepStore::open(out, *spec);
  ASSERT_TRUE(store) << store.error().message;
  for (const int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO, FE_TONEAREST}) {
    ASSERT_EQ(std::fesetround(mode), 0);
    const auto status = store->assemble();
    const int mode_after = std::fegetround();
    std::fesetround(FE_TONEAREST);
    ASSERT_TRUE(status) << status.error().message;
    EXPECT_EQ(mode_after, mode) << "assemble must restore the caller's rounding mode";
    EXPECT_EQ(read_text(out / "sweep_summary.md"), cli_summary) << "rounding mode " << mode;
    EXPECT_EQ(read_text(out / "sweep_result.json"), cli_result) << "rounding mode " << mode;
  }
  fs::remove_all(dir);
}

}  // namespace
