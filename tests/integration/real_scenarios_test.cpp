// The shipped real-data scenarios (data/scenarios/*.json) build into Environments from the files
// in AUVPLAN_SHARED_DATA_DIR: start and end in water, currents and seabed in the local frame.
// Skips while the NetCDF readers are not part of the build, or when the shared data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "auvplan/environment/environment_builder.hpp"

#include <cmath>
#include <numbers>

#include "auvplan/environment/current_envelope.hpp"
#include "auvplan/io/netcdf_reader.hpp"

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


Expected<Scenario> paria() {
  const std::filesystem::path file = std::filesystem::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / "paria.json";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file.string(), base_dir_for(file));
}

bool have_paria() {
  return std::filesystem::is_regular_file(std::string(AUVPLAN_SHARED_DATA_DIR) +
                                          "/currents_cmems_glo12_paria_4x4deg/paria_gebco_bathymetry.nc");
}

TEST(RealScenarioErrors, PariaStartOnLandAndEndUnderTheShelfSeabedAreBothReported) {
  if (!have_paria()) GTEST_SKIP() << "Paria data absent from " << AUVPLAN_SHARED_DATA_DIR;
  auto sc = paria();
  ASSERT_TRUE(sc) << sc.error().describe();
  sc->region.lat_min_deg = 10.0;  // take in the Paria peninsula (land at 10.5 N, 63 W)
  sc->start = {-63.0, 10.5, 5.0};
  sc->end = {-64.7, 11.2, 140.0};  // on the shelf south of 11.25 N: seabed shallower than 140 m
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_on_land) << env.error().describe();
  EXPECT_NE(env.error().message.find("start"), std::string::npos) << env.error().message;
  EXPECT_NE(env.error().message.find("land"), std::string::npos) << env.error().message;
  EXPECT_NE(env.error().message.find("end"), std::string::npos) << env.error().message;
  EXPECT_NE(env.error().message.find("under the seabed"), std::string::npos) << env.error().message;
}

TEST(RealScenarioErrors, PariaRegionBeyondTheFilesNamesTheFile) {
  if (!have_paria()) GTEST_SKIP() << "Paria data absent from " << AUVPLAN_SHARED_DATA_DIR;
  auto sc = paria();
  ASSERT_TRUE(sc);
  sc->region.lat_max_deg = 14.0;  // the files stop at 13 N
  auto env = build_environment(*sc);
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_outside_data);
  EXPECT_EQ(env.error().field, "region");
  EXPECT_NE(env.error().source.find("Paria"), std::string::npos) << env.error().describe();
  sc = paria();
  sc->depth_max_m = 400.0;  // levels stop at 120 m (cells to 165 m)
  auto deep = build_environment(*sc);
  ASSERT_FALSE(deep);
  EXPECT_EQ(deep.error().field, "region.depth_max_m");
}

// Provenance of the expectation: the envelope of a local cell must contain, for each of the 8 days,
// the current of every source node of its footprint, in particular of the node nearest its centre,
// as read by read_currents (values equal to ncdump's after unpacking, netcdf branch tests).
TEST(RealScenarioEnvelope, PariaCellBoxesContainEveryDayOfTheirNearestNode) {
  if (!have_paria()) GTEST_SKIP() << "Paria data absent from " << AUVPLAN_SHARED_DATA_DIR;
  auto sc = paria();
  ASSERT_TRUE(sc);
  sc->uncertainty.phi_mps = 0.0;
  sc->uncertainty.theta_deg = 0.0;
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  CurrentSource spec;
  spec.paths = sc->currents.files;
  auto data = read_currents(spec);
  ASSERT_TRUE(data) << data.error().describe();
  ASSERT_EQ(data->time_s.size(), 8u);
  auto frame = LocalFrame::create(env->frame.origin_lon_deg, env->frame.origin_lat_deg);
  ASSERT_TRUE(frame);
  const CurrentGrid& g = env->currents;
  const std::size_t nx = data->grid.nx, ny = data->grid.ny, nz = data->depth_m.size();
  std::size_t checked = 0;
  for (std::size_t j = 0; j < g.ny(); j += 3) {
    for (std::size_t i = 0; i < g.nx(); i += 3) {
      const Vec3 c{0.5 * (g.x_edges_m[i] + g.x_edges_m[i + 1]), 0.5 * (g.y_edges_m[j] + g.y_edges_m[j + 1]), 0.0};
      const GeoPoint geo = frame->to_geographic(c);
      const auto si = static_cast<std::size_t>(std::lround((geo.lon_deg - data->grid.lon_deg[0]) * 12.0));
      const auto sj = static_cast<std::size_t>(std::lround((geo.lat_deg - data->grid.lat_deg[0]) * 12.0));
      ASSERT_LT(si, nx);
      ASSERT_LT(sj, ny);
      const double gamma = frame->convergence_deg(data->grid.lon_deg[si], data->grid.lat_deg[sj]) * std::numbers::pi / 180.0;
      for (std::size_t k = 0; k < nz; ++k) {
        const CurrentCell& cell = g.cell(0, nz - 1 - k, j, i);
        for (std::size_t t = 0; t < 8; ++t) {
          const std::size_t idx = ((t * nz + k) * ny + sj) * nx + si;
          const double u = data->east_mps[idx], v = data->north_mps[idx];
          if (!std::isfinite(u)) {
            EXPECT_FALSE(cell.valid) << "a cell whose nearest node is missing is invalid";
            continue;
          }
          ASSERT_TRUE(cell.valid);
          EXPECT_TRUE(cell.speed_mps.contains(std::hypot(u, v)));
          EXPECT_TRUE(direction_in_interval(std::atan2(v, u) + gamma, cell.direction_rad));
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 500u);
}

INSTANTIATE_TEST_SUITE_P(Shipped, RealScenario, ::testing::Values("paria", "arctic20", "map1-etopo20", "map2-etopo20"));

}  // namespace
}  // namespace auvplan
