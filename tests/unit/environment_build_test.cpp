// build_environment: the built-in paper maps (facts of their seabed, currents and hazards) and
// the errors for endpoints on land, under the seabed or outside the data, and for data that does
// not cover the region, using synthetic geographic data injected through DataReaders.
// Links HeightField::create (geometry/height_field.cpp).
#include "auvplan/environment/environment_builder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/environment/builtin_scenarios.hpp"

namespace auvplan {
namespace {

// What the grid's binary32 storage may add to a box (packed_current_cells.hpp): each bound moves
// outwards by less than one float ulp, at most 2^-23 of its magnitude.
double float_slack(double bound) { return 0x1p-23 * std::fabs(bound); }
double float_slack(const Interval& box) { return float_slack(box.lo()) + float_slack(box.hi()); }

double distance_point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  double t = dot(p - a, ab) / dot(ab, ab);
  t = std::clamp(t, 0.0, 1.0);
  return norm(p - (a + t * ab));
}

class BuiltinMaps : public ::testing::TestWithParam<const char*> {};

TEST_P(BuiltinMaps, BuildWithStartAndEndInWaterInsideTheRegion) {
  auto sc = builtin_scenario(GetParam());
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  EXPECT_EQ(env->currents.nx(), 40u);
  EXPECT_EQ(env->currents.ny(), 40u);
  EXPECT_EQ(env->currents.nz(), 24u);
  ASSERT_TRUE(env->seabed.has_value());
  EXPECT_EQ(env->seabed->nx(), 41u);
  EXPECT_EQ(env->auv_speed_mps, 0.9);
  for (const Vec3& p : {env->start, env->end}) {
    auto seabed = seabed_elevation(FpEnvironmentGuard(), *env->seabed, p.x, p.y);
    ASSERT_TRUE(seabed);
    EXPECT_LT(seabed->hi(), p.z - 50.0) << "at least 50 m of water below the endpoint";
    EXPECT_GE(p.x, env->region.min_x_m);
    EXPECT_LE(p.x, env->region.max_x_m);
  }
  EXPECT_LT(env->frame.max_distance_distortion, 1e-3);
  // The straight route is long: about 434 km (Map 1) / 391 km (Map 2) in the paper's frame.
  const double straight = norm(env->end - env->start);
  EXPECT_GT(straight, 380e3);
  EXPECT_LT(straight, 450e3);
}

TEST_P(BuiltinMaps, HazardsSitNearTheStraightRouteAndTheFastCorridor) {
  auto env = build_environment(*builtin_scenario(GetParam()));
  ASSERT_TRUE(env);
  ASSERT_EQ(env->hazards.size(), 5u);
  int near_line = 0;
  for (const Hazard& h : env->hazards) {
    EXPECT_EQ(h.uncertainty_radius_m, 5000.0);
    EXPECT_EQ(h.l_min_m, 2000.0);
    EXPECT_EQ(h.l_max_m, 20000.0);
    if (distance_point_segment(h.centre, env->start, env->end) < h.l_max_m + h.uncertainty_radius_m) ++near_line;
  }
  EXPECT_GE(near_line, 1) << "the straight route must carry some danger";
  // The fastest cells (the jet) pass within l_max of some hazard: speed costs danger.
  const CurrentGrid& g = env->currents;
  double best = 0.0;
  Vec3 fastest;
  for (std::size_t j = 0; j < g.ny(); ++j) {
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const CurrentCell& c = g.cell(0, g.nz() - 1, j, i);
      if (c.valid && std::hypot(c.east_mps, c.north_mps) > best) {
        best = std::hypot(c.east_mps, c.north_mps);
        fastest = {0.5 * (g.x_edges_m[i] + g.x_edges_m[i + 1]), 0.5 * (g.y_edges_m[j] + g.y_edges_m[j + 1]), 0.0};
      }
    }
  }
  EXPECT_GT(best, 0.5);
  EXPECT_LT(best, 0.9 - 0.05) << "every cell stays passable at V = 0.9 with phi = 0.05";
  double nearest = 1e30;
  for (const Hazard& h : env->hazards) nearest = std::min(nearest, std::hypot(h.centre.x - fastest.x, h.centre.y - fastest.y));
  EXPECT_LT(nearest, 60e3);
}

TEST_P(BuiltinMaps, CurrentsWeakenWithDepthAndReverseNearTheSeabed) {
  auto env = build_environment(*builtin_scenario(GetParam()));
  ASSERT_TRUE(env);
  const CurrentGrid& g = env->currents;
  const std::size_t top = g.nz() - 1;
  double surface = 0.0, deep = 0.0;
  std::size_t reversed = 0, deep_pairs = 0, invalid_below = 0;
  for (std::size_t j = 0; j < g.ny(); ++j) {
    for (std::size_t i = 0; i < g.nx(); ++i) {
      const CurrentCell& s = g.cell(0, top, j, i);
      if (!s.valid) continue;
      surface += std::hypot(s.east_mps, s.north_mps);
      const CurrentCell& d = g.cell(0, top - 10, j, i);  // 250 m
      if (d.valid) deep += std::hypot(d.east_mps, d.north_mps);
      // Lowest valid cell of a column whose seabed lies inside the grid, deeper than 400 m: there
      // the flow opposes the surface flow (the counter-current).
      bool seabed_in_grid = false;
      for (std::size_t k = 0; k < top; ++k) {
        const CurrentCell& b = g.cell(0, k, j, i);
        if (!b.valid) {
          ++invalid_below;
          seabed_in_grid = true;
          continue;
        }
        const double depth = builtin_depth_levels_m()[g.nz() - 1 - k];
        if (seabed_in_grid && std::hypot(s.east_mps, s.north_mps) > 0.1 && depth >= 400.0) {
          ++deep_pairs;
          if (b.east_mps * s.east_mps + b.north_mps * s.north_mps < 0.0) ++reversed;
        }
        break;
      }
    }
  }
  EXPECT_GT(surface, 2.0 * deep) << "shear: the surface layer is at least twice as fast as 250 m";
  ASSERT_GT(deep_pairs, 10u);
  EXPECT_GT(static_cast<double>(reversed), 0.8 * static_cast<double>(deep_pairs)) << "counter-current at the seabed";
  EXPECT_GT(invalid_below, 0u) << "cells under the seabed are invalid";
  // Boxes: phi and theta around the nominal value.
  const CurrentCell& c = g.cell(0, top, g.ny() / 2, g.nx() / 2);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.speed_mps.hi() - std::hypot(c.east_mps, c.north_mps), 0.05, 1e-9 + float_slack(c.speed_mps.hi()));
  EXPECT_NEAR(c.direction_rad.width(), 20.0 * M_PI / 180.0, 1e-9 + float_slack(c.direction_rad));
}

TEST_P(BuiltinMaps, SeabedHasShelfDeepWaterSeamountsAndAnIsland) {
  const std::string field = GetParam();
  double lo = 0.0, hi = -1e9;
  for (int j = 0; j <= 100; ++j) {
    for (int i = 0; i <= 100; ++i) {
      const double e = synthetic_seabed_elevation_m(field, i / 100.0, j / 100.0);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  EXPECT_LT(lo, -2500.0) << "deep water";
  EXPECT_GT(hi, 100.0) << "an island above the surface";
  auto env = build_environment(*builtin_scenario(field));
  ASSERT_TRUE(env);
  std::size_t land_cells = 0;
  const CurrentGrid& g = env->currents;
  for (std::size_t j = 0; j < g.ny(); ++j)
    for (std::size_t i = 0; i < g.nx(); ++i) land_cells += g.cell(0, g.nz() - 1, j, i).valid ? 0 : 1;
  EXPECT_GT(land_cells, 0u) << "the island masks surface cells";
  EXPECT_LT(land_cells, 80u);
}

TEST(BuiltinMap1, SeamountRisesOnTheStraightRouteAndTheShelfHoldsTheStart) {
  // Seamount S1 at (0.42, 0.40) tops out near 250 m depth, surrounded by deep water.
  EXPECT_NEAR(synthetic_seabed_elevation_m("paper-map1", 0.42, 0.40), -250.0, 40.0);
  EXPECT_LT(synthetic_seabed_elevation_m("paper-map1", 0.42, 0.52), -2000.0);
  EXPECT_GT(synthetic_seabed_elevation_m("paper-map1", 0.0625, 0.0625), -300.0);  // shelf at the start
  EXPECT_GT(synthetic_seabed_elevation_m("paper-map1", 0.28, 0.55), 200.0);       // island
}

TEST(BuiltinMap2, CreteGrazesTheStraightRouteFromTheStart) {
  EXPECT_GT(synthetic_seabed_elevation_m("paper-map2", 0.47, 0.82), 1000.0);
  EXPECT_GT(synthetic_seabed_elevation_m("paper-map2", 0.22, 0.82), 0.0);  // west tip is land
  EXPECT_LT(synthetic_seabed_elevation_m("paper-map2", 0.16, 0.82), 0.0);  // the straight route passes just west
  EXPECT_LT(synthetic_seabed_elevation_m("paper-map2", 0.05, 0.03), -100.0);  // Libyan shelf
  EXPECT_GT(synthetic_seabed_elevation_m("paper-map2", 0.05, 0.03), -200.0);
}

INSTANTIATE_TEST_SUITE_P(Paper, BuiltinMaps, ::testing::Values("paper-map1", "paper-map2"));

TEST(BuiltinScenarios, ListNamesEveryBuiltinWithADescriptionAndTheDefaultFirst) {
  const auto list = list_builtin_scenarios();
  ASSERT_GE(list.size(), 4u);
  EXPECT_EQ(list.front().name, kDefaultScenarioName);
  for (const auto& info : list) {
    EXPECT_FALSE(info.description.empty());
    EXPECT_EQ(info.description.find('\n'), std::string::npos);
    EXPECT_TRUE(builtin_scenario(info.name)) << info.name;
  }
}

TEST(BuiltinScenarios, MosboaVariantHasPointHazardsAndPointCurrents) {
  auto env = build_environment(*builtin_scenario("paper-map1-mosboa"));
  ASSERT_TRUE(env) << env.error().describe();
  ASSERT_EQ(env->hazards.size(), 5u);
  for (const Hazard& h : env->hazards) EXPECT_EQ(h.uncertainty_radius_m, 0.0);
  const CurrentGrid& g = env->currents;
  const CurrentCell& c = g.cell(0, g.nz() - 1, g.ny() / 2, g.nx() / 2);
  ASSERT_TRUE(c.valid);
  // Outward rounding (in double, then to binary32) leaves at most a few float ulps.
  EXPECT_LT(c.speed_mps.width(), 1e-12 + float_slack(c.speed_mps));
  EXPECT_LT(c.direction_rad.width(), 1e-12 + float_slack(c.direction_rad));
}

// ---- synthetic geographic data through DataReaders ---------------------------------------------

GeoCurrentData small_currents(double lon0, double lat0, std::size_t n, std::size_t nt) {
  GeoCurrentData d;
  d.grid.nx = n;
  d.grid.ny = n;
  for (std::size_t i = 0; i < n; ++i) d.grid.lon_deg.push_back(lon0 + 0.1 * static_cast<double>(i));
  for (std::size_t j = 0; j < n; ++j) d.grid.lat_deg.push_back(lat0 + 0.1 * static_cast<double>(j));
  d.depth_m = {0.0, 10.0, 30.0, 120.0};
  for (std::size_t t = 0; t < nt; ++t) d.time_s.push_back(86400.0 * static_cast<double>(t));
  const std::size_t total = nt * 4 * n * n;
  d.east_mps.assign(total, 0.3);
  d.north_mps.assign(total, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    for (std::size_t k = 0; k < 4; ++k) {
      for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t idx = ((t * 4 + k) * n + j) * n + i;
          d.north_mps[idx] = 0.1 * static_cast<double>(t);  // direction turns from day to day
          if (i < 3) d.east_mps[idx] = d.north_mps[idx] = std::nan("");       // land on the west
          if (j < 3 && k >= 2) d.east_mps[idx] = d.north_mps[idx] = std::nan("");  // shelf: seabed below 10 m
        }
      }
    }
  }
  d.provenance.path = "synthetic.nc";
  return d;
}

Scenario file_scenario() {
  Scenario sc;
  sc.name = "synthetic";
  sc.source = "synthetic.json";
  sc.region = {10.0, 11.5, 20.0, 21.5};
  sc.depth_min_m = 0.0;
  sc.depth_max_m = 100.0;
  sc.start = {11.0, 21.0, 50.0};
  sc.end = {11.3, 21.3, 20.0};
  sc.currents.kind = CurrentSourceKind::files;
  sc.currents.files = {"synthetic.nc"};
  sc.bathymetry.kind = BathymetrySourceKind::from_current_fill_mask;
  return sc;
}

DataReaders readers_for(GeoCurrentData data) {
  DataReaders r;
  r.read_currents = [data](const ScenarioCurrents&) -> Expected<GeoCurrentData> { return data; };
  r.read_bathymetry = [](const ScenarioBathymetry&) -> Expected<GeoBathymetry> {
    return fail(ErrorCode::file_not_found, "unused", "x");
  };
  return r;
}

// The level-by-level path of build_environment (DataReaders::open_currents_by_level) over the same
// in-memory data, in slabs of `slab_bytes` (every read recorded as (first, count)).
DataReaders level_readers_for(const GeoCurrentData& data, std::size_t slab_bytes,
                              std::vector<std::pair<std::size_t, std::size_t>>* reads) {
  DataReaders r = readers_for(data);
  r.read_currents = nullptr;  // must not be used
  r.open_currents_by_level = [data, slab_bytes, reads](const ScenarioCurrents&) -> Expected<CurrentLevelSource> {
    CurrentLevelSource source;
    source.axes = data;
    source.axes.east_mps.clear();
    source.axes.north_mps.clear();
    source.slab_bytes = slab_bytes;
    source.read_levels = [data, reads](std::size_t first, std::size_t count) -> Expected<GeoCurrentData> {
      if (reads != nullptr) reads->emplace_back(first, count);
      GeoCurrentData slab = data;
      const std::size_t plane = data.grid.nx * data.grid.ny, nz = data.depth_m.size();
      slab.depth_m.assign(data.depth_m.begin() + static_cast<std::ptrdiff_t>(first),
                          data.depth_m.begin() + static_cast<std::ptrdiff_t>(first + count));
      slab.east_mps.clear();
      slab.north_mps.clear();
      for (std::size_t t = 0; t < data.time_s.size(); ++t) {
        const auto from = static_cast<std::ptrdiff_t>((t * nz + first) * plane);
        const auto to = static_cast<std::ptrdiff_t>((t * nz + first + count) * plane);
        slab.east_mps.insert(slab.east_mps.end(), data.east_mps.begin() + from, data.east_mps.begin() + to);
        slab.north_mps.insert(slab.north_mps.end(), data.north_mps.begin() + from, data.north_mps.begin() + to);
      }
      return slab;
    };
    return source;
  };
  return r;
}

// Same axes and the same stored bytes in every cell.
void expect_identical_grids(const CurrentGrid& a, const CurrentGrid& b, const std::string& what) {
  EXPECT_EQ(a.x_edges_m, b.x_edges_m) << what;
  EXPECT_EQ(a.y_edges_m, b.y_edges_m) << what;
  EXPECT_EQ(a.z_edges_m, b.z_edges_m) << what;
  EXPECT_EQ(a.times_s, b.times_s) << what;
  ASSERT_EQ(a.cells.size(), b.cells.size()) << what;
  std::size_t differing = 0;
  for (std::size_t n = 0; n < a.cells.size(); ++n) {
    differing += a.cells.valid(n) != b.cells.valid(n) ||
                 std::memcmp(&a.cells.packed(n), &b.cells.packed(n), sizeof(PackedCurrentCells::Packed)) != 0;
  }
  EXPECT_EQ(differing, 0u) << what;
}

// Reading the source one slab of levels at a time (so that the whole source is never in memory)
// gives the same environment, bit for bit, as reading it whole: in every time mode, with the
// fill-mask seabed taken from the same slabs, and for any slab size.
TEST(EnvironmentFromData, LevelByLevelBuildIsBitIdenticalToTheWholeBuild) {
  const GeoCurrentData data = small_currents(9.9, 19.9, 20, 3);
  const std::size_t level_bytes = 2 * sizeof(double) * 20 * 20 * 3;
  for (const bool whole_window : {false, true})
  for (const CurrentTimeMode mode : {CurrentTimeMode::index, CurrentTimeMode::envelope, CurrentTimeMode::varying}) {
    // Fill-mask seabed; a region smaller than the data (a window cut), or one whose window is the
    // whole grid (the slabs are used as read).
    Scenario sc = file_scenario();
    if (whole_window) sc.region = {10.05, 11.75, 20.05, 21.75};
    sc.currents.time_mode = mode;
    sc.currents.time_index = 1;
    auto whole = build_environment(sc, readers_for(data));
    ASSERT_TRUE(whole) << whole.error().describe();
    for (const std::size_t levels_per_read : {std::size_t{1}, std::size_t{3}, std::size_t{4}}) {
      std::vector<std::pair<std::size_t, std::size_t>> reads;
      auto by_level = build_environment(sc, level_readers_for(data, levels_per_read * level_bytes, &reads));
      ASSERT_TRUE(by_level) << by_level.error().describe();
      const std::string what = std::string(whole_window ? "whole window, " : "cut window, ") + "mode " +
                               std::to_string(static_cast<int>(mode)) + ", " +
                               std::to_string(levels_per_read) + " levels per read";
      expect_identical_grids(whole->currents, by_level->currents, what);
      ASSERT_TRUE(whole->seabed && by_level->seabed);
      EXPECT_EQ(whole->seabed->elevations_m(), by_level->seabed->elevations_m()) << what;
      // Every level read once, in order, in slabs of the size asked for.
      std::size_t next = 0;
      for (const auto& [first, count] : reads) {
        EXPECT_EQ(first, next) << what;
        EXPECT_EQ(count, std::min(levels_per_read, 4 - first)) << what;
        next = first + count;
      }
      EXPECT_EQ(next, 4u) << what;
    }
  }
}

TEST(EnvironmentFromData, LevelSlabsThatDoNotMatchTheAxesAreInvalidDataNamingTheSource) {
  const GeoCurrentData data = small_currents(9.9, 19.9, 20, 1);
  DataReaders r = level_readers_for(data, 1, nullptr);
  const auto open = r.open_currents_by_level;
  r.open_currents_by_level = [open](const ScenarioCurrents& c) -> Expected<CurrentLevelSource> {
    auto source = open(c);
    if (!source) return source;
    const auto read = source->read_levels;
    source->read_levels = [read](std::size_t first, std::size_t count) -> Expected<GeoCurrentData> {
      auto slab = read(first, count);
      if (slab && first == 2) slab->north_mps.pop_back();  // a short read at the third level
      return slab;
    };
    return source;
  };
  auto env = build_environment(file_scenario(), r);
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::invalid_data) << env.error().describe();
  EXPECT_EQ(env.error().source, "synthetic.nc");  // the data file
  EXPECT_NE(env.error().message.find("levels 2 .. 3"), std::string::npos) << env.error().message;
}

TEST(EnvironmentFromData, FillMaskSeabedAndCurrentsBuildInTheLocalFrame) {
  auto env = build_environment(file_scenario(), readers_for(small_currents(9.9, 19.9, 20, 1)));
  ASSERT_TRUE(env) << env.error().describe();
  // Default resolution: about one local cell per 0.1 degree source step over 1.5 degrees.
  EXPECT_NEAR(static_cast<double>(env->currents.nx()), 15.0, 1.0);
  EXPECT_EQ(env->currents.nz(), 4u);
  EXPECT_EQ(env->currents.z_edges_m.front(), -165.0);
  EXPECT_EQ(env->currents.z_edges_m.back(), 0.0);
  ASSERT_TRUE(env->seabed);
  // Deep columns: the deepest level (120 m) is valid, so the conservative seabed sits at -120 m.
  auto e = seabed_elevation(FpEnvironmentGuard(), *env->seabed, env->start.x, env->start.y);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->midpoint(), -120.0, 1e-6);
}

TEST(EnvironmentFromData, EnvelopeCoversEveryDayAndIndexModeOnlyOne) {
  Scenario sc = file_scenario();
  sc.uncertainty.phi_mps = 0.0;
  sc.uncertainty.theta_deg = 0.0;
  sc.currents.time_mode = CurrentTimeMode::envelope;
  auto env = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 3)));
  ASSERT_TRUE(env) << env.error().describe();
  const CurrentGrid& g = env->currents;
  const CurrentCell& c = g.cell(0, g.nz() - 1, g.ny() / 2, g.nx() / 2);
  ASSERT_TRUE(c.valid);
  // Days: (0.3, 0), (0.3, 0.1), (0.3, 0.2): speeds 0.3 .. 0.3606, directions 0 .. atan2(0.2, 0.3).
  EXPECT_LE(c.speed_mps.lo(), 0.3);
  EXPECT_GE(c.speed_mps.hi(), std::hypot(0.3, 0.2));
  EXPECT_LT(c.speed_mps.hi(), std::hypot(0.3, 0.2) + 1e-9 + float_slack(c.speed_mps.hi()));
  const double gamma = 0.02;  // the convergence here is below about 0.3 deg; allow it
  EXPECT_LE(c.direction_rad.lo(), 0.0 + gamma);
  EXPECT_GE(c.direction_rad.hi(), std::atan2(0.2, 0.3) - gamma);
  EXPECT_LT(c.direction_rad.width(), std::atan2(0.2, 0.3) + 2 * gamma);
  sc.currents.time_mode = CurrentTimeMode::index;
  sc.currents.time_index = 2;
  auto one = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 3)));
  ASSERT_TRUE(one);
  const CurrentCell& d = one->currents.cell(0, g.nz() - 1, g.ny() / 2, g.nx() / 2);
  EXPECT_NEAR(d.speed_mps.lo(), std::hypot(0.3, 0.2), 1e-9 + float_slack(d.speed_mps.lo()));
  sc.currents.time_index = 3;
  auto beyond = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 3)));
  ASSERT_FALSE(beyond);
  EXPECT_EQ(beyond.error().field, "currents.time.index");
  EXPECT_EQ(beyond.error().code, ErrorCode::invalid_scenario);  // a scenario error: the CLI's exit 3
}

TEST(EnvironmentFromData, UncertaintyOffGivesPointCurrentsOfOneSnapshotEvenInEnvelopeMode) {
  Scenario sc = without_uncertainty(file_scenario());
  sc.currents.time_mode = CurrentTimeMode::envelope;
  sc.currents.time_index = 1;
  auto env = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 3)));
  ASSERT_TRUE(env) << env.error().describe();
  const CurrentGrid& g = env->currents;
  const CurrentCell& c = g.cell(0, g.nz() - 1, g.ny() / 2, g.nx() / 2);
  ASSERT_TRUE(c.valid);
  EXPECT_LT(c.speed_mps.width(), 1e-12 + float_slack(c.speed_mps));
  // Not a point in direction: the cell hulls the nodes of its footprint, each rotated by its own
  // meridian convergence (0.1 deg of longitude at 21 N: 0.036 deg = 6.2e-4 rad apart).
  EXPECT_LT(c.direction_rad.width(), 1e-3);
  EXPECT_TRUE(c.speed_mps.contains(std::hypot(0.3, 0.1)));  // day 1
}

TEST(EnvironmentFromData, VaryingModeKeepsEverySnapshotEachEqualToIndexModeAtItsTime) {
  // Time-varying currents (docs/evaluator.md#time-varying-currents): the time axis of the data becomes the grid's; snapshot t of the varying grid is, cell
  // for cell, the index-mode grid at time index t (the paper's box at that time).
  Scenario sc = file_scenario();
  sc.currents.time_mode = CurrentTimeMode::varying;
  const GeoCurrentData data = small_currents(9.9, 19.9, 20, 3);
  auto env = build_environment(sc, readers_for(data));
  ASSERT_TRUE(env) << env.error().describe();
  const CurrentGrid& g = env->currents;
  ASSERT_EQ(g.nt(), 3u);
  EXPECT_EQ(g.times_s, data.time_s);
  const std::size_t spatial = g.nx() * g.ny() * g.nz();
  ASSERT_EQ(g.cells.size(), 3 * spatial);
  for (std::size_t t = 0; t < 3; ++t) {
    Scenario at = file_scenario();
    at.currents.time_mode = CurrentTimeMode::index;
    at.currents.time_index = t;
    auto one = build_environment(at, readers_for(data));
    ASSERT_TRUE(one);
    ASSERT_EQ(one->currents.nt(), 1u);
    EXPECT_EQ(one->currents.times_s.front(), data.time_s[t]);
    std::size_t differing = 0;
    for (std::size_t c = 0; c < spatial; ++c) {
      const CurrentCell& a = g.cells[t * spatial + c];
      const CurrentCell& b = one->currents.cells[c];
      differing += a.valid != b.valid || a.speed_mps.lo() != b.speed_mps.lo() ||
                   a.speed_mps.hi() != b.speed_mps.hi() || a.direction_rad.lo() != b.direction_rad.lo() ||
                   a.direction_rad.hi() != b.direction_rad.hi();
    }
    EXPECT_EQ(differing, 0u) << "snapshot " << t;
  }
  // The day-2 box holds the day-2 vector (0.3, 0.2) but not the day-0 speed 0.3 - 2 phi.
  const CurrentCell& mid = g.cell(2, g.nz() - 1, g.ny() / 2, g.nx() / 2);
  ASSERT_TRUE(mid.valid);
  EXPECT_TRUE(mid.speed_mps.contains(std::hypot(0.3, 0.2)));
  EXPECT_FALSE(mid.speed_mps.contains(0.3 - 0.02));
}

TEST(EnvironmentFromData, VaryingModeRejectsRepeatedTimesNamingTheMode) {
  Scenario sc = file_scenario();
  sc.currents.time_mode = CurrentTimeMode::varying;
  GeoCurrentData data = small_currents(9.9, 19.9, 20, 3);
  data.time_s = {0.0, 0.0, 86400.0};  // ensemble members concatenated along time
  auto env = build_environment(sc, readers_for(data));
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().field, "currents.time.mode");
}

TEST(EnvironmentFromData, ProjectedGridWithoutLonLatIsLocatedThroughProj) {
  // Arctic-20km-like polar stereographic lattice given only by native x/y (metres).
  GeoCurrentData d;
  d.grid.nx = 91;
  d.grid.ny = 51;
  d.grid.proj_definition = "+proj=stere +a=6371000 +b=6371000 +lat_0=90 +lat_ts=60 +lon_0=58";
  for (std::size_t i = 0; i < 91; ++i) d.grid.native_x_m.push_back(-1971e3 + 20e3 * static_cast<double>(i));
  for (std::size_t j = 0; j < 51; ++j) d.grid.native_y_m.push_back(-1757e3 + 20e3 * static_cast<double>(j));
  d.depth_m = {0.0, 100.0, 500.0};
  d.time_s = {0.0};
  d.east_mps.assign(3 * 51 * 91, 0.2);
  d.north_mps.assign(3 * 51 * 91, 0.1);
  d.provenance.path = "stere.nc";
  Scenario sc = file_scenario();
  sc.region = {5.0, 25.0, 71.0, 75.0};
  sc.depth_max_m = 400.0;
  sc.start = {8.0, 72.0, 100.0};
  sc.end = {22.0, 73.5, 100.0};
  auto env = build_environment(sc, readers_for(d));
  ASSERT_TRUE(env) << env.error().describe();
  // The region spans about 20 deg x cos(73 deg) x 111 km = 650 km east-west: about 30 cells of 20 km.
  EXPECT_NEAR(static_cast<double>(env->currents.nx()), 33.0, 6.0);
  const CurrentCell& c = env->currents.cell(0, env->currents.nz() - 1, 5, 5);
  ASSERT_TRUE(c.valid);
  // The nominal is the mean of footprint nodes rotated by slightly different convergences.
  EXPECT_NEAR(std::hypot(c.east_mps, c.north_mps), std::hypot(0.2, 0.1), 1e-4);
}

TEST(EnvironmentFromData, StartOnLandIsPositionOnLand) {
  Scenario sc = file_scenario();
  sc.start = {10.05, 21.0, 5.0};  // the three westernmost source columns are land
  auto env = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 1)));
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_on_land) << env.error().describe();
  EXPECT_EQ(env.error().field, "start");
  EXPECT_NE(env.error().message.find("land"), std::string::npos);
}

TEST(EnvironmentFromData, EndUnderTheSeabedIsReportedWithTheStart) {
  Scenario sc = file_scenario();
  sc.end = {11.0, 20.05, 50.0};  // shelf: the seabed is at 10 m there
  sc.start = {10.02, 21.0, 5.0}; // land
  auto env = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 1)));
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_on_land);
  EXPECT_NE(env.error().message.find("under the seabed"), std::string::npos) << env.error().message;
  EXPECT_NE(env.error().message.find("start"), std::string::npos);
  EXPECT_NE(env.error().message.find("end"), std::string::npos);
}

TEST(EnvironmentFromData, RegionOutsideTheFilesIsPositionOutsideData) {
  Scenario sc = file_scenario();
  auto env = build_environment(sc, readers_for(small_currents(10.5, 19.9, 20, 1)));  // data starts at 10.5 E
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_outside_data);
  EXPECT_EQ(env.error().field, "region");
  EXPECT_EQ(env.error().source, "synthetic.nc");
}

TEST(EnvironmentFromData, RegionDeeperThanTheDataIsPositionOutsideData) {
  Scenario sc = file_scenario();
  sc.depth_max_m = 500.0;
  auto env = build_environment(sc, readers_for(small_currents(9.9, 19.9, 20, 1)));
  ASSERT_FALSE(env);
  EXPECT_EQ(env.error().code, ErrorCode::position_outside_data);
  EXPECT_EQ(env.error().field, "region.depth_max_m");
}

TEST(EnvironmentFromData, EmptyAndAllMissingDataAreInvalidData) {
  GeoCurrentData empty = small_currents(9.9, 19.9, 20, 1);
  empty.east_mps.clear();
  auto a = build_environment(file_scenario(), readers_for(empty));
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().code, ErrorCode::invalid_data);
  GeoCurrentData nan = small_currents(9.9, 19.9, 20, 1);
  std::fill(nan.east_mps.begin(), nan.east_mps.end(), std::nan(""));
  auto b = build_environment(file_scenario(), readers_for(nan));
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code, ErrorCode::invalid_data);
}

TEST(EnvironmentFromData, ConservativeResamplingNeverLiesBelowTheSourceSurface) {
  // A rough source seabed; the conservative height field must be >= the source's bilinear
  // surface at every point checked, the bilinear one follows it.
  GeoBathymetry b;
  b.grid.nx = 34;
  b.grid.ny = 34;
  for (std::size_t i = 0; i < 34; ++i) b.grid.lon_deg.push_back(9.95 + 0.05 * static_cast<double>(i));
  for (std::size_t j = 0; j < 34; ++j) b.grid.lat_deg.push_back(19.95 + 0.05 * static_cast<double>(j));
  for (std::size_t j = 0; j < 34; ++j)
    for (std::size_t i = 0; i < 34; ++i)
      b.elevation_m.push_back(-500.0 + 300.0 * std::sin(1.7 * static_cast<double>(i)) * std::cos(2.3 * static_cast<double>(j)));
  auto frame = LocalFrame::create(10.75, 20.75);
  ASSERT_TRUE(frame);
  const RegionBox region = frame->inner_region({10.0, 11.5, 20.0, 21.5}, 0.0, 100.0);
  auto hf = height_field_from_geo(b, *frame, region, 23, 19, ResampleMode::conservative_max, 10.0);
  ASSERT_TRUE(hf) << hf.error().describe();
  std::size_t checked = 0;
  for (int sj = 0; sj <= 60; ++sj) {
    for (int si = 0; si <= 60; ++si) {
      const double x = region.min_x_m + (region.max_x_m - region.min_x_m) * si / 60.0;
      const double y = region.min_y_m + (region.max_y_m - region.min_y_m) * sj / 60.0;
      const GeoPoint g = frame->to_geographic({x, y, 0.0});
      const double fi = (g.lon_deg - 9.95) / 0.05, fj = (g.lat_deg - 19.95) / 0.05;
      const auto i0 = static_cast<std::size_t>(fi), j0 = static_cast<std::size_t>(fj);
      const double s = fi - static_cast<double>(i0), t = fj - static_cast<double>(j0);
      auto at = [&](std::size_t i, std::size_t j) { return b.elevation_m[j * 34 + i]; };
      const double source = (1 - s) * (1 - t) * at(i0, j0) + s * (1 - t) * at(i0 + 1, j0) + (1 - s) * t * at(i0, j0 + 1) +
                            s * t * at(i0 + 1, j0 + 1);
      auto e = seabed_elevation(FpEnvironmentGuard(), *hf, x, y);
      ASSERT_TRUE(e);
      ASSERT_GE(e->hi(), source - 1e-9) << "at (" << x << ", " << y << ")";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 61u * 61u);
}

// The bathymetry read band by band (height_field_from_rows, what build_environment does with the
// NetCDF readers) gives the same height field, bit for bit, as the whole grid in memory: both
// resampling modes, bands of 1, 7 and all rows, and a wide high-latitude region whose local rows
// cut across source rows (the frame's meridian convergence reaches about 9 degrees at its edges),
// so the window of rows slides and drops rows; and a north-first source, walked backwards. Every
// source row is read at most once.
TEST(EnvironmentFromData, BandByBandSeabedIsBitIdenticalToTheWholeResampling) {
  GeoBathymetry b;
  b.grid.nx = 161;
  b.grid.ny = 61;
  for (std::size_t i = 0; i < b.grid.nx; ++i) b.grid.lon_deg.push_back(-1.0 + 0.25 * static_cast<double>(i));
  for (std::size_t j = 0; j < b.grid.ny; ++j) b.grid.lat_deg.push_back(69.0 + 0.125 * static_cast<double>(j));
  for (std::size_t j = 0; j < b.grid.ny; ++j) {
    for (std::size_t i = 0; i < b.grid.nx; ++i) {
      const double e = -800.0 + 600.0 * std::sin(0.37 * static_cast<double>(i)) * std::cos(0.41 * static_cast<double>(j));
      b.elevation_m.push_back((i * 7 + j * 3) % 31 == 0 ? std::nan("") : e);  // some missing (land) nodes
    }
  }
  b.provenance.path = "bands.nc";
  auto frame = LocalFrame::create(19.0, 73.0);
  ASSERT_TRUE(frame);
  const RegionBox region = frame->inner_region({1.0, 37.0, 70.0, 76.0}, 0.0, 100.0);
  // Also north-first rows (latitude decreasing): local rows then walk the source backwards, and the
  // bands are read before the window.
  GeoBathymetry flipped = b;
  std::reverse(flipped.grid.lat_deg.begin(), flipped.grid.lat_deg.end());
  for (std::size_t j = 0; j < b.grid.ny; ++j) {
    std::copy_n(b.elevation_m.begin() + static_cast<std::ptrdiff_t>((b.grid.ny - 1 - j) * b.grid.nx), b.grid.nx,
                flipped.elevation_m.begin() + static_cast<std::ptrdiff_t>(j * b.grid.nx));
  }
  for (const bool north_first : {false, true}) {
  if (north_first) b = flipped;
  for (const ResampleMode mode : {ResampleMode::conservative_max, ResampleMode::bilinear}) {
    auto whole = height_field_from_geo(b, *frame, region, 90, 70, mode, 10.0);
    ASSERT_TRUE(whole) << whole.error().describe();
    for (const std::size_t band_rows : {std::size_t{1}, std::size_t{7}, b.grid.ny}) {
      BathymetryRowSource source;
      source.axes = b;
      source.axes.elevation_m.clear();
      source.band_bytes = band_rows * b.grid.nx * sizeof(double);
      std::size_t rows_read = 0, backwards = 0, last_first = 0;
      source.read_rows = [&](std::size_t first, std::size_t count) -> Expected<GeoBathymetry> {
        GeoBathymetry band = b;
        band.grid.ny = count;
        band.grid.lat_deg.assign(b.grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(first),
                                 b.grid.lat_deg.begin() + static_cast<std::ptrdiff_t>(first + count));
        band.elevation_m.assign(b.elevation_m.begin() + static_cast<std::ptrdiff_t>(first * b.grid.nx),
                                b.elevation_m.begin() + static_cast<std::ptrdiff_t>((first + count) * b.grid.nx));
        rows_read += count;
        backwards += first < last_first ? 1 : 0;
        last_first = first;
        return band;
      };
      auto banded = height_field_from_rows(source, *frame, region, 90, 70, mode, 10.0);
      ASSERT_TRUE(banded) << banded.error().describe();
      EXPECT_EQ(banded->elevations_m(), whole->elevations_m()) << "mode " << static_cast<int>(mode) << ", bands of "
                                                               << band_rows;
      EXPECT_EQ(banded->spacing_x_m(), whole->spacing_x_m());
      std::printf("[ bands    ] %s, mode %d, bands of %zu rows: %zu rows read for %zu source rows, %zu bands read "
                  "backwards\n", north_first ? "north first" : "south first", static_cast<int>(mode), band_rows, rows_read,
                  b.grid.ny, backwards);
      EXPECT_LE(rows_read, b.grid.ny);
      if (north_first && band_rows < b.grid.ny) {
        EXPECT_GT(backwards, 0u);
      }
    }
  }
  }
}

TEST(EnvironmentFromData, BathymetryBandsThatDoNotMatchTheGridAreInvalidDataNamingTheSource) {
  GeoBathymetry b;
  b.grid.nx = 34;
  b.grid.ny = 34;
  for (std::size_t i = 0; i < 34; ++i) b.grid.lon_deg.push_back(9.95 + 0.05 * static_cast<double>(i));
  for (std::size_t j = 0; j < 34; ++j) b.grid.lat_deg.push_back(19.95 + 0.05 * static_cast<double>(j));
  b.provenance.path = "short.nc";
  BathymetryRowSource source;
  source.axes = b;
  source.band_bytes = 1;
  source.read_rows = [&](std::size_t, std::size_t count) -> Expected<GeoBathymetry> {
    GeoBathymetry band = b;
    band.grid.ny = count;
    band.elevation_m.assign(count * 34 - 1, -100.0);  // one value short
    return band;
  };
  auto frame = LocalFrame::create(10.75, 20.75);
  ASSERT_TRUE(frame);
  const RegionBox region = frame->inner_region({10.0, 11.5, 20.0, 21.5}, 0.0, 100.0);
  auto hf = height_field_from_rows(source, *frame, region, 23, 19, ResampleMode::conservative_max, 10.0);
  ASSERT_FALSE(hf);
  EXPECT_EQ(hf.error().code, ErrorCode::invalid_data);
  EXPECT_EQ(hf.error().source, "short.nc");
  // All missing in the rows the region needs: invalid_data, as for a whole grid with no valid value.
  source.read_rows = [&](std::size_t, std::size_t count) -> Expected<GeoBathymetry> {
    GeoBathymetry band = b;
    band.grid.ny = count;
    band.elevation_m.assign(count * 34, std::nan(""));
    return band;
  };
  auto none = height_field_from_rows(source, *frame, region, 23, 19, ResampleMode::bilinear, 10.0);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::invalid_data);
  EXPECT_NE(none.error().message.find("no valid value"), std::string::npos);
}

}  // namespace
}  // namespace auvplan
