// The reading rules on synthetic files written at test time: dimension orders, descending axes,
// longitude wrap, packing and valid ranges, units and positive conventions, rotation by an angle
// variable, projected grids without 2-D lon/lat, bathymetry sign rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "auvplan/io/netcdf_reader.hpp"
#include "support/synthetic_netcdf.hpp"

namespace {

using namespace auvplan;
using auvplan::testing::ScratchDir;
using auvplan::testing::SyntheticAttribute;
using auvplan::testing::SyntheticFile;
using auvplan::testing::SyntheticVariable;
using auvplan::testing::write_synthetic;

SyntheticAttribute text(const std::string& name, const std::string& value) { return {name, value, NC_CHAR, {}}; }
SyntheticAttribute number(const std::string& name, int type, std::vector<double> values) {
  return {name, "", type, std::move(values)};
}
std::vector<double> iota(std::size_t n, double start, double step) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = start + step * static_cast<double>(i);
  return v;
}
bool mentions(const std::vector<std::string>& notes, const std::string& word) {
  for (const auto& n : notes) {
    if (n.find(word) != std::string::npos) return true;
  }
  return false;
}

constexpr std::size_t NT = 2, NZ = 3, NY = 4, NX = 5;

// The value stored for (t, k, j, i): distinct everywhere, so any misplacement shows.
double code(std::size_t t, std::size_t k, std::size_t j, std::size_t i, double sign) {
  return sign * static_cast<double>(1000 * t + 100 * k + 10 * j + i);
}

// Current variables with dimensions in `order` (a permutation of "tzyx").
SyntheticFile currents_in_order(const std::string& order) {
  SyntheticFile f;
  f.dims = {{"time", NT}, {"depth", NZ}, {"lat", NY}, {"lon", NX}};
  f.variables.push_back({"time", NC_DOUBLE, {"time"}, {text("units", "days since 2000-01-01T00:00:00Z")}, {0.0, 1.5}});
  f.variables.push_back({"depth", NC_DOUBLE, {"depth"}, {text("units", "m"), text("positive", "down")}, {0.0, 10.0, 50.0}});
  f.variables.push_back({"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, iota(NY, 10.0, 0.5)});
  f.variables.push_back({"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, iota(NX, -60.0, 0.5)});
  auto dim_name = [](char c) {
    return c == 't' ? std::string("time") : c == 'z' ? std::string("depth") : c == 'y' ? std::string("lat") : std::string("lon");
  };
  std::vector<std::string> dims;
  for (char c : order) dims.push_back(dim_name(c));
  for (int component = 0; component < 2; ++component) {
    SyntheticVariable v{component == 0 ? "uo" : "vo", NC_DOUBLE, dims, {}, {}};
    v.attributes = {text("standard_name", component == 0 ? "eastward_sea_water_velocity" : "northward_sea_water_velocity"),
                    text("units", "cm/s")};
    // Fill in storage order for the permuted dimensions.
    const std::size_t len[4] = {NT, NZ, NY, NX};
    std::size_t perm[4];
    for (std::size_t d = 0; d < 4; ++d) perm[d] = std::string("tzyx").find(order[d]);
    v.values.resize(NT * NZ * NY * NX);
    std::size_t idx[4] = {0, 0, 0, 0};
    for (std::size_t n = 0; n < v.values.size(); ++n) {
      std::size_t rest = n;
      for (std::size_t d = 4; d-- > 0;) {
        idx[perm[d]] = rest % len[perm[d]];
        rest /= len[perm[d]];
      }
      v.values[n] = code(idx[0], idx[1], idx[2], idx[3], component == 0 ? 1.0 : -1.0);
    }
    f.variables.push_back(v);
  }
  return f;
}

Expected<GeoCurrentData> read_one(const std::string& path) {
  CurrentSource spec;
  spec.paths = {path};
  return read_currents(spec);
}

TEST(NetcdfLayouts, AnyDimensionOrderIsMappedToTimeDepthLatLon) {
  ScratchDir dir("layouts");
  for (const std::string order : {"tzyx", "xyzt", "ztxy", "tyxz"}) {
    const std::string path = dir.file("order_" + order + ".nc");
    ASSERT_TRUE(write_synthetic(path, currents_in_order(order)));
    auto c = read_one(path);
    ASSERT_TRUE(c) << order << ": " << c.error().describe();
    ASSERT_EQ(c->east_mps.size(), NT * NZ * NY * NX);
    for (std::size_t t = 0; t < NT; ++t)
      for (std::size_t k = 0; k < NZ; ++k)
        for (std::size_t j = 0; j < NY; ++j)
          for (std::size_t i = 0; i < NX; ++i) {
            const std::size_t n = ((t * NZ + k) * NY + j) * NX + i;
            // cm/s -> m/s
            ASSERT_DOUBLE_EQ(c->east_mps[n], 0.01 * code(t, k, j, i, 1.0)) << order;
            ASSERT_DOUBLE_EQ(c->north_mps[n], 0.01 * code(t, k, j, i, -1.0)) << order;
          }
    // "days since 2000-01-01T00:00:00Z": 946684800 s, and 1.5 days later.
    EXPECT_DOUBLE_EQ(c->time_s[0], 946684800.0);
    EXPECT_DOUBLE_EQ(c->time_s[1], 946684800.0 + 1.5 * 86400.0);
  }
}

TEST(NetcdfLayouts, DescendingLatitudeAndLongitudeAreFlippedToIncreasing) {
  ScratchDir dir("layouts");
  SyntheticFile f = currents_in_order("tzyx");
  f.variables[2].values = iota(NY, 11.5, -0.5);   // north to south, as GDAL writes
  f.variables[3].values = iota(NX, -58.0, -0.5);  // east to west
  const std::string path = dir.file("descending.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_DOUBLE_EQ(c->grid.lat_deg.front(), 10.0);
  EXPECT_DOUBLE_EQ(c->grid.lon_deg.front(), -60.0);
  // Output (j, i) is file (NY-1-j, NX-1-i).
  for (std::size_t j = 0; j < NY; ++j)
    for (std::size_t i = 0; i < NX; ++i)
      EXPECT_DOUBLE_EQ(c->east_mps[((1 * NZ + 2) * NY + j) * NX + i], 0.01 * code(1, 2, NY - 1 - j, NX - 1 - i, 1.0));
}

TEST(NetcdfLayouts, DepthPositiveUpInCentimetresBecomesMetresDownIncreasing) {
  ScratchDir dir("layouts");
  SyntheticFile f = currents_in_order("tzyx");
  f.variables[1].attributes = {text("units", "cm"), text("positive", "up")};
  f.variables[1].values = {-5000.0, -1000.0, 0.0};  // bottom level first
  const std::string path = dir.file("depth_up.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_EQ(c->depth_m, (std::vector<double>{0.0, 10.0, 50.0}));
  // Output level 0 (surface) is file level 2.
  EXPECT_DOUBLE_EQ(c->east_mps[((0 * NZ + 0) * NY + 1) * NX + 1], 0.01 * code(0, 2, 1, 1, 1.0));
}

TEST(NetcdfLayouts, LongitudesZeroTo360AreCutAcrossTheSeamForAMinus180To180Box) {
  ScratchDir dir("layouts");
  SyntheticFile f;
  const std::size_t nx = 36, ny = 3;
  f.dims = {{"lat", ny}, {"lon", nx}};
  f.variables.push_back({"lat", NC_FLOAT, {"lat"}, {text("units", "degrees_north")}, {-1.0, 0.0, 1.0}});
  f.variables.push_back({"lon", NC_FLOAT, {"lon"}, {text("units", "degrees_east")}, iota(nx, 0.0, 10.0)});
  SyntheticVariable z{"elevation", NC_FLOAT, {"lat", "lon"}, {text("units", "m"), text("positive", "up")}, {}};
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) z.values.push_back(-static_cast<double>(100 * j + i));
  f.variables.push_back(z);
  const std::string path = dir.file("global.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  BathymetrySource spec;
  spec.path = path;
  spec.region = LonLatBox{-25.0, 25.0, -1.0, 1.0};
  auto b = read_bathymetry(spec);
  ASSERT_TRUE(b) << b.error().describe();
  // Nodes -20, -10, 0, 10, 20: file columns 34, 35, 0, 1, 2.
  ASSERT_EQ(b->grid.nx, 5u);
  EXPECT_EQ(b->grid.lon_deg, (std::vector<double>{-20.0, -10.0, 0.0, 10.0, 20.0}));
  const double expected_columns[] = {34, 35, 0, 1, 2};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(b->elevation_m[2 * 5 + i], -(200.0 + expected_columns[i]));
}

TEST(NetcdfLayouts, PackingFillAndValidRangeAreAppliedInDouble) {
  ScratchDir dir("layouts");
  SyntheticFile f = currents_in_order("tzyx");
  for (int c = 4; c <= 5; ++c) {
    auto& v = f.variables[static_cast<std::size_t>(c)];
    v.type = NC_SHORT;
    v.attributes = {text("standard_name", c == 4 ? "eastward_sea_water_velocity" : "northward_sea_water_velocity"),
                    text("units", "m s-1"), number("scale_factor", NC_FLOAT, {0.5}), number("add_offset", NC_FLOAT, {0.25}),
                    number("_FillValue", NC_SHORT, {-999}), number("missing_value", NC_SHORT, {-998}),
                    number("valid_range", NC_SHORT, {-1500, 1500})};
    v.values[0] = -999;   // fill
    v.values[1] = -998;   // missing_value
    v.values[2] = 1600;   // outside valid_range
  }
  const std::string path = dir.file("packed.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_TRUE(std::isnan(c->east_mps[0]));
  EXPECT_TRUE(std::isnan(c->east_mps[1]));
  EXPECT_TRUE(std::isnan(c->east_mps[2]));
  EXPECT_DOUBLE_EQ(c->east_mps[3], 3 * 0.5 + 0.25);
  EXPECT_DOUBLE_EQ(c->north_mps[4], -4 * 0.5 + 0.25);
}

TEST(NetcdfLayouts, GridRelativeComponentsAreRotatedByTheAngleVariable) {
  ScratchDir dir("layouts");
  SyntheticFile f;
  f.dims = {{"eta_rho", 2}, {"xi_rho", 3}};
  std::vector<double> lon, lat, angle;
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t i = 0; i < 3; ++i) {
      lon.push_back(10.0 + static_cast<double>(i));
      lat.push_back(60.0 + static_cast<double>(j));
      angle.push_back(static_cast<double>(10 * (j * 3 + i)));  // degrees
    }
  f.variables.push_back({"lon_rho", NC_DOUBLE, {"eta_rho", "xi_rho"}, {text("standard_name", "longitude"), text("units", "degrees_east")}, lon});
  f.variables.push_back({"lat_rho", NC_DOUBLE, {"eta_rho", "xi_rho"}, {text("standard_name", "latitude"), text("units", "degrees_north")}, lat});
  f.variables.push_back({"angle", NC_DOUBLE, {"eta_rho", "xi_rho"}, {text("units", "degrees")}, angle});
  f.variables.push_back({"u", NC_DOUBLE, {"eta_rho", "xi_rho"}, {text("standard_name", "sea_water_x_velocity"), text("units", "m/s"), text("coordinates", "lon_rho lat_rho")}, std::vector<double>(6, 1.0)});
  f.variables.push_back({"v", NC_DOUBLE, {"eta_rho", "xi_rho"}, {text("standard_name", "sea_water_y_velocity"), text("units", "m/s"), text("coordinates", "lon_rho lat_rho")}, std::vector<double>(6, 0.5)});
  const std::string path = dir.file("roms.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  ASSERT_TRUE(c->grid.two_dimensional);
  for (std::size_t n = 0; n < 6; ++n) {
    // ROMS: east = u cos(angle) - v sin(angle), north = u sin(angle) + v cos(angle).
    const double a = angle[n] * std::numbers::pi / 180.0;
    EXPECT_NEAR(c->east_mps[n], std::cos(a) - 0.5 * std::sin(a), 1e-12);
    EXPECT_NEAR(c->north_mps[n], std::sin(a) + 0.5 * std::cos(a), 1e-12);
  }
  EXPECT_TRUE(mentions(c->provenance.assumptions, "angle"));
  EXPECT_TRUE(mentions(c->provenance.assumptions, "one level at 0 m"));
  EXPECT_TRUE(mentions(c->provenance.assumptions, "no time axis"));
}

TEST(NetcdfLayouts, ProjectedGridWithoutLonLatIsLocatedAndRotatedThroughPROJ) {
  ScratchDir dir("layouts");
  SyntheticFile f;
  const std::size_t nx = 4, ny = 3;
  f.dims = {{"y", ny}, {"x", nx}};
  f.variables.push_back({"x", NC_DOUBLE, {"x"}, {text("standard_name", "projection_x_coordinate"), text("units", "km")}, iota(nx, -1000.0, 50.0)});
  f.variables.push_back({"y", NC_DOUBLE, {"y"}, {text("standard_name", "projection_y_coordinate"), text("units", "km")}, iota(ny, -1500.0, 50.0)});
  f.variables.push_back({"crs", NC_INT, {}, {text("grid_mapping_name", "polar_stereographic"),
                                             number("straight_vertical_longitude_from_pole", NC_DOUBLE, {-45.0}),
                                             number("latitude_of_projection_origin", NC_DOUBLE, {90.0}),
                                             number("standard_parallel", NC_DOUBLE, {70.0}),
                                             number("earth_radius", NC_DOUBLE, {6371000.0})}, {}});
  for (const char* name : {"u", "v"}) {
    f.variables.push_back({name, NC_DOUBLE, {"y", "x"},
                           {text("standard_name", std::string(name) == "u" ? "x_sea_water_velocity" : "y_sea_water_velocity"),
                            text("units", "m s-1"), text("grid_mapping", "crs")},
                           std::vector<double>(nx * ny, std::string(name) == "u" ? 1.0 : 0.0)});
  }
  const std::string path = dir.file("stere.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  ASSERT_EQ(c->grid.lon_deg.size(), nx * ny);
  for (std::size_t n = 0; n < nx * ny; ++n) {
    // Polar stereographic: lon = lon_0 + atan2(x, -y); a unit grid-x vector points at alpha = lon - lon_0
    // clockwise of east, so east = cos(alpha), north = -sin(alpha).
    const double x = -1000e3 + 50e3 * static_cast<double>(n % nx), y = -1500e3 + 50e3 * static_cast<double>(n / nx);
    const double lon = -45.0 + std::atan2(x, -y) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(c->grid.lon_deg[n], lon, 1e-9);
    const double alpha = (lon + 45.0) * std::numbers::pi / 180.0;
    EXPECT_NEAR(c->east_mps[n], std::cos(alpha), 1e-7);
    EXPECT_NEAR(c->north_mps[n], -std::sin(alpha), 1e-7);
  }
  EXPECT_EQ(c->grid.native_x_m.front(), -1000e3);
  EXPECT_NE(c->grid.proj_definition.find("+lon_0=-45"), std::string::npos);
}

TEST(NetcdfLayouts, BathymetrySignFollowsPositiveStandardNameLongNameAndName) {
  ScratchDir dir("layouts");
  struct Case {
    std::string name;
    std::vector<SyntheticAttribute> attributes;
    double expected;  // elevation of a stored 100
    std::string note;
  };
  const std::vector<Case> cases = {
      {"depth", {text("units", "m"), text("positive", "down")}, -100.0, "positive = \"down\""},
      {"bathy", {text("units", "m"), text("standard_name", "sea_floor_depth_below_sea_surface")}, -100.0, "is a depth"},
      {"topo", {text("units", "m"), text("long_name", "Topography")}, 100.0, "topograph"},
      {"Band1", {}, 100.0, "assumed heights"},
      {"h", {text("units", "km")}, -100000.0, "read as a depth"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SyntheticFile f;
    f.dims = {{"lat", 2}, {"lon", 2}};
    f.variables.push_back({"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, {0.0, 1.0}});
    f.variables.push_back({"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, {0.0, 1.0}});
    f.variables.push_back({c.name, NC_FLOAT, {"lat", "lon"}, c.attributes, {100.0, 100.0, 100.0, 100.0}});
    const std::string path = dir.file("bathy_" + std::to_string(n++) + ".nc");
    ASSERT_TRUE(write_synthetic(path, f));
    BathymetrySource spec;
    spec.path = path;
    auto b = read_bathymetry(spec);
    ASSERT_TRUE(b) << c.name << ": " << b.error().describe();
    EXPECT_DOUBLE_EQ(b->elevation_m[3], c.expected) << c.name;
    EXPECT_TRUE(mentions(b->provenance.assumptions, c.note)) << c.name;
    // The caller can override the detected convention.
    spec.values_positive_up = true;
    auto forced = read_bathymetry(spec);
    ASSERT_TRUE(forced);
    EXPECT_DOUBLE_EQ(forced->elevation_m[3], c.name == "h" ? 100000.0 : 100.0);
  }
}

TEST(NetcdfLayouts, ALandMaskWithStatedMeaningMakesLandMissing) {
  ScratchDir dir("layouts");
  for (const bool land_is_one : {true, false}) {
    SyntheticFile f;
    f.dims = {{"lat", 2}, {"lon", 2}};
    f.variables.push_back({"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, {0.0, 1.0}});
    f.variables.push_back({"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, {0.0, 1.0}});
    f.variables.push_back({"h", NC_FLOAT, {"lat", "lon"}, {text("units", "m"), text("standard_name", "sea_floor_depth_below_sea_level")}, {10.0, 20.0, 30.0, 40.0}});
    f.variables.push_back({"lsm", NC_BYTE, {"lat", "lon"}, {text("standard_name", land_is_one ? "land_binary_mask" : "sea_binary_mask")},
                           land_is_one ? std::vector<double>{1, 0, 0, 0} : std::vector<double>{0, 1, 1, 1}});
    const std::string path = dir.file(land_is_one ? "lsm_land.nc" : "lsm_sea.nc");
    ASSERT_TRUE(write_synthetic(path, f));
    BathymetrySource spec;
    spec.path = path;
    auto b = read_bathymetry(spec);
    ASSERT_TRUE(b) << b.error().describe();
    EXPECT_TRUE(std::isnan(b->elevation_m[0]));
    EXPECT_DOUBLE_EQ(b->elevation_m[1], -20.0);
    EXPECT_TRUE(mentions(b->provenance.assumptions, "land mask 'lsm' applied"));
  }
}

TEST(NetcdfLayouts, MissingUnitsAreAssumedAndRecorded) {
  ScratchDir dir("layouts");
  SyntheticFile f = currents_in_order("tzyx");
  f.variables[1].attributes.clear();  // depth: no units, no positive
  f.variables[4].attributes = {text("standard_name", "eastward_sea_water_velocity")};
  f.variables[5].attributes = {text("standard_name", "northward_sea_water_velocity")};
  const std::string path = dir.file("no_units.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto c = read_one(path);
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_TRUE(mentions(c->provenance.assumptions, "no units attribute: assumed metres"));
  EXPECT_TRUE(mentions(c->provenance.assumptions, "assumed positive down"));
  EXPECT_TRUE(mentions(c->provenance.assumptions, "assumed m s-1"));
  EXPECT_DOUBLE_EQ(c->east_mps[1], 1.0);
}

// Reading by slabs of levels and bands of rows (CurrentSource::levels, BathymetrySource::rows, as
// build_environment reads files) on axes stored backwards: north-to-south latitude, bottom-first
// depth, plus a land mask: every slab and band holds exactly the values of the whole read.
TEST(NetcdfLayouts, SlabsAndBandsOfFlippedAxesHoldTheValuesOfTheWholeRead) {
  ScratchDir dir("layouts");
  SyntheticFile f = currents_in_order("tzyx");
  f.variables[1].attributes = {text("units", "m"), text("positive", "up")};
  f.variables[1].values = {-50.0, -10.0, 0.0};  // bottom level first
  f.variables[2].values = iota(NY, 11.5, -0.5);  // north to south
  const std::string currents = dir.file("flipped_currents.nc");
  ASSERT_TRUE(write_synthetic(currents, f));
  CurrentSource spec;
  spec.paths = {currents};
  const auto whole = read_currents(spec);
  ASSERT_TRUE(whole) << whole.error().describe();
  for (std::size_t first = 0; first < NZ; ++first) {
    for (std::size_t count = 1; first + count <= NZ; ++count) {
      CurrentSource slab_spec = spec;
      slab_spec.levels = CurrentSource::LevelRange{first, count};
      const auto slab = read_currents(slab_spec);
      ASSERT_TRUE(slab) << slab.error().describe();
      ASSERT_EQ(slab->depth_m.size(), count);
      EXPECT_EQ(slab->depth_m.front(), whole->depth_m[first]);
      for (std::size_t t = 0; t < NT; ++t)
        for (std::size_t k = 0; k < count; ++k)
          for (std::size_t c = 0; c < NY * NX; ++c) {
            ASSERT_EQ(slab->east_mps[(t * count + k) * NY * NX + c], whole->east_mps[(t * NZ + first + k) * NY * NX + c])
                << first << " " << count;
            ASSERT_EQ(slab->north_mps[(t * count + k) * NY * NX + c], whole->north_mps[(t * NZ + first + k) * NY * NX + c]);
          }
    }
  }
  constexpr std::size_t kRows = 7, kCols = 5;
  SyntheticFile b;
  b.dims = {{"lat", kRows}, {"lon", kCols}};
  b.variables.push_back({"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, iota(kRows, 3.0, -0.5)});
  b.variables.push_back({"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, iota(kCols, 0.0, 0.5)});
  std::vector<double> z(kRows * kCols), mask(kRows * kCols);
  for (std::size_t n = 0; n < z.size(); ++n) {
    z[n] = -10.0 * static_cast<double>(n + 1);
    mask[n] = n % 4 == 0 ? 1.0 : 0.0;
  }
  b.variables.push_back({"elevation", NC_FLOAT, {"lat", "lon"}, {text("units", "m"), text("positive", "up")}, z});
  b.variables.push_back({"lsm", NC_BYTE, {"lat", "lon"}, {text("standard_name", "land_binary_mask")}, mask});
  const std::string bathymetry = dir.file("flipped_bathymetry.nc");
  ASSERT_TRUE(write_synthetic(bathymetry, b));
  BathymetrySource bspec;
  bspec.path = bathymetry;
  const auto all = read_bathymetry(bspec);
  ASSERT_TRUE(all) << all.error().describe();
  EXPECT_DOUBLE_EQ(all->grid.lat_deg.front(), 0.0);  // flipped to south first
  for (std::size_t first = 0; first < kRows; ++first) {
    for (std::size_t count = 1; first + count <= kRows; ++count) {
      BathymetrySource band_spec = bspec;
      band_spec.rows = BathymetrySource::RowRange{first, count};
      const auto band = read_bathymetry(band_spec);
      ASSERT_TRUE(band) << band.error().describe();
      ASSERT_EQ(band->grid.ny, count);
      EXPECT_EQ(band->grid.lat_deg.front(), all->grid.lat_deg[first]);
      for (std::size_t n = 0; n < count * kCols; ++n) {
        const double x = band->elevation_m[n], y = all->elevation_m[first * kCols + n];
        ASSERT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << first << " " << count << " " << n;
      }
    }
  }
}

}  // namespace
