// The shipped real-data scenarios (data/scenarios/*.json) build into Environments from the files
// in AUVPLAN_SHARED_DATA_DIR: start and end in water, currents and seabed in the local frame.
// Skips while the NetCDF readers are not part of the build, or when the shared data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "auvplan/environment/environment_builder.hpp"

namespace auvplan {
namespace {

std::string base_dir_for(const std::filesystem::path& file) {
  const std::filesystem::path shared = std::filesystem::weakly_canonical(AUVPLAN_SHARED_DATA_DIR);
  const std::filesystem::path natural = std::filesystem::weakly_canonical(file.parent_path() / "../../../shared/data");
  if (natural == shared) return file.parent_path().string();
  return (shared.parent_path().parent_path() / "project" / "data" / "scenarios").string();
}

class RealScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(RealScenario, BuildsWithEndpointsInWater) {
  if (!std::filesystem::is_directory(std::string(AUVPLAN_SHARED_DATA_DIR))) {
    GTEST_SKIP() << "shared data folder " << AUVPLAN_SHARED_DATA_DIR << " absent";
  }
  const std::filesystem::path file =
      std::filesystem::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / (std::string(GetParam()) + ".json");
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  std::stringstream text;
  text << in.rdbuf();
  auto sc = parse_scenario(text.str(), file.string(), base_dir_for(file));
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  if (!env && env.error().message.find("not available in this build yet") != std::string::npos) {
    GTEST_SKIP() << "NetCDF readers not in this build: " << env.error().describe();
  }
  ASSERT_TRUE(env) << env.error().describe();
  const CurrentGrid& g = env->currents;
  std::size_t valid = 0;
  for (const CurrentCell& c : g.cells) valid += c.valid ? 1 : 0;
  std::printf("[ scenario ] %s: currents %zu x %zu x %zu (%.1f %% valid), seabed %zu x %zu, distortion %.2e\n",
              GetParam(), g.nx(), g.ny(), g.nz(), 100.0 * static_cast<double>(valid) / static_cast<double>(g.cells.size()),
              env->seabed ? env->seabed->nx() : 0, env->seabed ? env->seabed->ny() : 0,
              env->frame.max_distance_distortion);
  EXPECT_GT(valid, 0u);
  ASSERT_TRUE(env->seabed);
  for (const Vec3& p : {env->start, env->end}) {
    auto e = seabed_elevation(FpEnvironmentGuard(), *env->seabed, p.x, p.y);
    ASSERT_TRUE(e);
    EXPECT_LT(e->hi(), p.z);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, RealScenario, ::testing::Values("paria", "arctic20", "map1-etopo20", "map2-etopo20"));

}  // namespace
}  // namespace auvplan
