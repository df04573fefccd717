// The NetCDF readers against the real files in ../shared/data, read in place.
//
// Expected numbers come from ncdump 4.9.0 on the same files. ncdump has no hyperslab option, so
// each value was taken from `ncdump -b c -v VAR FILE`, whose comments label every row with its C
// indices (e.g. "// uo(0,0,40, 0-48)"); the comment at each expectation names VAR, FILE and the
// element. Packed values are what ncdump prints (the stored integers); the tests unpack them by
// hand with the file's scale_factor.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/environment/current_envelope.hpp"
#include "auvplan/io/medslik_bathymetry.hpp"
#include "auvplan/io/netcdf_file_summary.hpp"
#include "auvplan/io/netcdf_reader.hpp"

namespace {

using namespace auvplan;

const std::string kData = AUVPLAN_SHARED_DATA_DIR;
const std::string kParia = kData + "/currents_cmems_glo12_paria_4x4deg/";
const std::string kArctic = kData + "/currents_metno_arctic20_zlevels/Arctic20_1to5Feb_2016.nc";
const std::string kEtopo20 = kData + "/bathy_etopo20_global/etopo20.cdf";
const std::string kTut = kData + "/bathy_etopo5_small_tiles/tut_bathy.nc";
const std::string kGuinea = kData + "/bathy_etopo5_small_tiles/guinea_bay.nc";

// uo:scale_factor = vo:scale_factor = 0.00061037018895149231 (ncdump -h -p 9,17 on each Paria file;
// plain ncdump -h prints only 15 digits, which is not the stored double).
constexpr double kPariaScale = 0.00061037018895149231;
// u:scale_factor = v:scale_factor = 0.000305222347f (ncdump -h -p 9,17 Arctic20_1to5Feb_2016.nc), a float.
constexpr double kArcticScale = static_cast<double>(0.000305222347f);

#define REQUIRE_FILE(path)                                                                         \
  do {                                                                                             \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "real data file absent (skipped): " << (path); \
  } while (0)

std::string paria_day(int day) { return kParia + "Sea_Med_slice_201704" + std::to_string(day) + "_Paria.nc"; }

std::vector<std::string> paria_days() {
  std::vector<std::string> p;
  for (int d = 22; d <= 29; ++d) p.push_back(paria_day(d));
  return p;
}


CurrentSource currents_of(std::vector<std::string> paths, VectorFrame frame = VectorFrame::from_metadata) {
  CurrentSource spec;
  spec.paths = std::move(paths);
  spec.vector_frame = frame;
  return spec;
}

BathymetrySource bathymetry_of(const std::string& path, std::optional<LonLatBox> region = std::nullopt) {
  BathymetrySource spec;
  spec.path = path;
  spec.region = region;
  return spec;
}

std::size_t at(const GeoCurrentData& c, std::size_t t, std::size_t k, std::size_t j, std::size_t i) {
  return ((t * c.depth_m.size() + k) * c.grid.ny + j) * c.grid.nx + i;
}

bool mentions(const std::vector<std::string>& notes, const std::string& word) {
  for (const auto& n : notes) {
    if (n.find(word) != std::string::npos) return true;
  }
  return false;
}

TEST(NetcdfRealData, PariaSingleDayUnpacksPackedCurrentsAtNamedCell) {
  REQUIRE_FILE(paria_day(22));
  auto c = read_currents(currents_of({paria_day(22)}));
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_EQ(c->grid.nx, 49u);
  EXPECT_EQ(c->grid.ny, 49u);
  EXPECT_FALSE(c->grid.two_dimensional);
  ASSERT_EQ(c->depth_m.size(), 4u);
  EXPECT_EQ(c->depth_m, (std::vector<double>{0, 10, 30, 120}));  // ncdump -v depth: 0, 10, 30, 120
  ASSERT_EQ(c->time_s.size(), 1u);
  // time = 590004 "hours since 1950-01-01" (ncdump -v time) = 2017-04-22T12:00:00Z = 1492862400 s.
  EXPECT_DOUBLE_EQ(c->time_s[0], 1492862400.0);
  // ncdump -v lon,lat: lon[10] = -65.16666, lat[40] = 12.33333 (floats, printed to 7 digits).
  EXPECT_NEAR(c->grid.lon_deg[10], -65.16666, 1e-5);
  EXPECT_NEAR(c->grid.lat_deg[40], 12.33333, 1e-5);
  // ncdump -b c -v uo Sea_Med_slice_20170422_Paria.nc: uo(0,0,40,10) = -756; vo(0,0,40,10) = -85.
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 0, 0, 40, 10)], -756 * kPariaScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 0, 0, 40, 10)], -85 * kPariaScale);
  // uo(0,3,45,30) = -244, vo(0,3,45,30) = -262 (same command).
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 0, 3, 45, 30)], -244 * kPariaScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 0, 3, 45, 30)], -262 * kPariaScale);
}

TEST(NetcdfRealData, PariaFillValuesBecomeNaNOnLandAndUnderTheSeabed) {
  REQUIRE_FILE(paria_day(22));
  auto c = read_currents(currents_of({paria_day(22)}));
  ASSERT_TRUE(c) << c.error().describe();
  // ncdump -b c -v uo Sea_Med_slice_20170422_Paria.nc: uo(0,k,0,0) = _ for every k (land).
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_TRUE(std::isnan(c->east_mps[at(*c, 0, k, 0, 0)]));
    EXPECT_TRUE(std::isnan(c->north_mps[at(*c, 0, k, 0, 0)]));
  }
  // Column (lat 12, lon 47): uo = -642, -549, _, _ over the 4 levels (seabed between 10 and 30 m).
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 0, 1, 12, 47)], -549 * kPariaScale);
  EXPECT_TRUE(std::isnan(c->east_mps[at(*c, 0, 2, 12, 47)]));
  EXPECT_TRUE(std::isnan(c->east_mps[at(*c, 0, 3, 12, 47)]));
}

TEST(NetcdfRealData, PariaDepthAxisWithoutAttributesIsAssumedMetresDownAndRecorded) {
  REQUIRE_FILE(paria_day(22));
  auto c = read_currents(currents_of({paria_day(22)}));
  ASSERT_TRUE(c) << c.error().describe();
  // ncdump -h: "int64 depth(depth) ;" with no attributes.
  EXPECT_TRUE(mentions(c->provenance.assumptions, "no units attribute: assumed metres"));
  EXPECT_TRUE(mentions(c->provenance.assumptions, "assumed positive down"));
  EXPECT_NE(c->provenance.variable.find("eastward_sea_water_velocity"), std::string::npos);
}

TEST(NetcdfRealData, PariaEightDailyFilesConcatenateAlongTime) {
  REQUIRE_FILE(paria_day(29));
  auto c = read_currents(currents_of(paria_days()));
  ASSERT_TRUE(c) << c.error().describe();
  ASSERT_EQ(c->time_s.size(), 8u);
  for (std::size_t t = 0; t < 8; ++t) EXPECT_DOUBLE_EQ(c->time_s[t], 1492862400.0 + 86400.0 * static_cast<double>(t));
  // ncdump -b c -v uo/vo Sea_Med_slice_20170425_Paria.nc: uo(0,0,40,10) = -711, vo(0,0,40,10) = 65.
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 3, 0, 40, 10)], -711 * kPariaScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 3, 0, 40, 10)], 65 * kPariaScale);
  // ... Sea_Med_slice_20170429_Paria.nc: uo(0,0,40,10) = -777, vo(0,0,40,10) = 133.
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 7, 0, 40, 10)], -777 * kPariaScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 7, 0, 40, 10)], 133 * kPariaScale);
}

TEST(NetcdfRealData, PariaFilesInTheWrongOrderAreRejected) {
  REQUIRE_FILE(paria_day(23));
  auto c = read_currents(currents_of({paria_day(23), paria_day(22)}));
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::invalid_data);
  EXPECT_EQ(c.error().source, paria_day(22));
  EXPECT_EQ(c.error().field, "time");
}

// The envelope over the 8 days at named cells. Raw (uo, vo) per day 22..29 from
// `ncdump -b c -v uo FILE` / `-v vo FILE` on Sea_Med_slice_201704{22..29}_Paria.nc:
//   (0,0,40,10): (-756,-85) (-688,-67) (-619,-75) (-711,65) (-728,-8) (-801,36) (-656,78) (-777,133)
//   (0,0,45,30): (-410,-31) (-181,72) (-233,25) (-128,47) (-273,-87) (-224,-3) (-187,-48) (-266,-91)
//   (0,3,45,30): (-244,-262) (-201,-292) (-169,-266) (-107,-299) (-79,-298) (-23,-306) (-10,-307) (24,-290)
// Expected bounds computed by hand (Python 3, math.hypot and math.atan2 on raw * scale_factor):
// speed [min, max]; direction = the complement of the largest gap between sorted directions.
struct EnvelopeCase {
  std::size_t k, j, i;
  double speed_min, speed_max, arc_lo, arc_hi;
};

TEST(NetcdfRealData, PariaEnvelopeOverEightDaysMatchesHandComputedRangesIncludingWrapAtPi) {
  REQUIRE_FILE(paria_day(29));
  auto c = read_currents(currents_of(paria_days()));
  ASSERT_TRUE(c) << c.error().describe();
  auto env = current_envelope_over_times(*c);
  ASSERT_TRUE(env) << env.error().describe();
  const EnvelopeCase cases[] = {
      // Flow towards the west, turning either side of pi: the arc crosses +-pi (170.29 .. 186.91 deg).
      {0, 40, 10, 0.3805823320949709, 0.48940005487275823, 2.9720644421318716, 3.262168075921079},
      {0, 45, 30, 0.08322772983961374, 0.2509660821218202, 2.762992851860313, 3.4712170610105355},
      {3, 45, 30, 0.17761248117733217, 0.21852616677626507, -2.320636361580887, -1.4882258711001797},
  };
  for (const auto& e : cases) {
    const CurrentCell& cell = env->cell(e.k, e.j, e.i);
    ASSERT_TRUE(cell.valid);
    EXPECT_LE(cell.speed_mps.lo(), e.speed_min);
    EXPECT_NEAR(cell.speed_mps.lo(), e.speed_min, 1e-12);
    EXPECT_GE(cell.speed_mps.hi(), e.speed_max);
    EXPECT_NEAR(cell.speed_mps.hi(), e.speed_max, 1e-12);
    EXPECT_LE(cell.direction_rad.lo(), e.arc_lo);
    EXPECT_NEAR(cell.direction_rad.lo(), e.arc_lo, 1e-12);
    EXPECT_GE(cell.direction_rad.hi(), e.arc_hi);
    EXPECT_NEAR(cell.direction_rad.hi(), e.arc_hi, 1e-12);
    // Every day's vector lies in the box.
    for (std::size_t t = 0; t < 8; ++t) {
      const double u = c->east_mps[at(*c, t, e.k, e.j, e.i)], v = c->north_mps[at(*c, t, e.k, e.j, e.i)];
      EXPECT_TRUE(cell.speed_mps.contains(std::hypot(u, v)));
      EXPECT_TRUE(direction_in_interval(std::atan2(v, u), cell.direction_rad));
    }
  }
  EXPECT_GT(env->cell(0, 40, 10).direction_rad.hi(), std::numbers::pi);  // the arc passes pi
  EXPECT_FALSE(env->cell(0, 0, 0).valid);                                 // land: NaN on every day
  EXPECT_FALSE(env->cell(2, 12, 47).valid);                               // under the seabed
}

CurrentBoxOptions paper_box() {
  CurrentBoxOptions o;
  o.speed_halfwidth_mps = 0.05;
  o.direction_halfwidth_rad = 10.0 * std::numbers::pi / 180.0;
  return o;
}

TEST(NetcdfRealData, PariaBoxAtOneTimeIsThePapersSpeedAndDirectionBox) {
  REQUIRE_FILE(paria_day(22));
  auto c = read_currents(currents_of({paria_day(22)}));
  ASSERT_TRUE(c) << c.error().describe();
  auto box = current_box_at_time(*c, 0, paper_box());
  ASSERT_TRUE(box) << box.error().describe();
  // uo(0,0,40,10) = -756, vo = -85 (ncdump -b c -v uo/vo Sea_Med_slice_20170422_Paria.nc).
  const double u = -756 * kPariaScale, v = -85 * kPariaScale;
  const CurrentCell& cell = box->cell(0, 40, 10);
  ASSERT_TRUE(cell.valid);
  EXPECT_NEAR(cell.speed_mps.lo(), std::hypot(u, v) - 0.05, 1e-12);
  EXPECT_NEAR(cell.speed_mps.hi(), std::hypot(u, v) + 0.05, 1e-12);
  EXPECT_NEAR(cell.direction_rad.lo(), std::atan2(v, u) - 10.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(cell.direction_rad.hi(), std::atan2(v, u) + 10.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(cell.east_mps, u);
  EXPECT_DOUBLE_EQ(cell.north_mps, v);
}

TEST(NetcdfRealData, PariaRegionAndDepthLimitCutTheGrid) {
  REQUIRE_FILE(paria_day(22));
  CurrentSource spec = currents_of({paria_day(22)});
  spec.region = LonLatBox{-65.0, -63.0, 10.0, 12.0};
  spec.max_depth_m = 20.0;
  auto c = read_currents(spec);
  ASSERT_TRUE(c) << c.error().describe();
  // lon -65 .. -63 are lon[12] .. lon[36], lat 10 .. 12 are lat[12] .. lat[36] (ncdump -v lon,lat).
  EXPECT_EQ(c->grid.nx, 25u);
  EXPECT_EQ(c->grid.ny, 25u);
  EXPECT_DOUBLE_EQ(c->grid.lon_deg.front(), -65.0);
  EXPECT_DOUBLE_EQ(c->grid.lat_deg.front(), 10.0);
  // 20 m lies between 10 and 30 m: 0, 10 and the bracketing 30 m level are kept.
  EXPECT_EQ(c->depth_m, (std::vector<double>{0, 10, 30}));
  // Cut cell (k=0, j=18, i=8) is file cell (0,0,30,20): uo = -1185, vo = 47 (ncdump -b c -v uo/vo, day 22).
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 0, 0, 18, 8)], -1185 * kPariaScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 0, 0, 18, 8)], 47 * kPariaScale);
}

TEST(NetcdfRealData, PariaSeabedFromFillMaskIsTheDeepestValidLevel) {
  REQUIRE_FILE(paria_day(29));
  auto c = read_currents(currents_of(paria_days()));
  ASSERT_TRUE(c) << c.error().describe();
  auto seabed = derive_seabed_from_fill_mask(*c);
  ASSERT_TRUE(seabed) << seabed.error().describe();
  auto z = [&](std::size_t j, std::size_t i) { return seabed->elevation_m[j * 49 + i]; };
  // Columns from ncdump -b c -v uo Sea_Med_slice_20170422_Paria.nc (levels 0, 10, 30, 120 m):
  EXPECT_TRUE(std::isnan(z(0, 0)));     // _, _, _, _
  EXPECT_DOUBLE_EQ(z(12, 47), -10.0);   // -642, -549, _, _
  EXPECT_DOUBLE_EQ(z(20, 21), -30.0);   // -430, -188, 133, _
  EXPECT_DOUBLE_EQ(z(45, 30), -120.0);  // -410, -326, -255, -244
  EXPECT_TRUE(mentions(seabed->provenance.assumptions, "fill mask"));
}

TEST(NetcdfRealData, PariaGebcoGridReadsElevationPositiveUpWithLandAsNaN) {
  REQUIRE_FILE(kParia + "paria_gebco_bathymetry.nc");
  auto b = read_bathymetry(bathymetry_of(kParia + "paria_gebco_bathymetry.nc"));
  ASSERT_TRUE(b) << b.error().describe();
  ASSERT_EQ(b->grid.nx, 49u);
  ASSERT_EQ(b->grid.ny, 49u);
  // ncdump -b c -v elevation paria_gebco_bathymetry.nc: elevation(40,10) = -4239, (45,30) = -1004, (0,0) = _.
  EXPECT_DOUBLE_EQ(b->elevation_m[40 * 49 + 10], -4239.0);
  EXPECT_DOUBLE_EQ(b->elevation_m[45 * 49 + 30], -1004.0);
  EXPECT_TRUE(std::isnan(b->elevation_m[0]));
  EXPECT_TRUE(mentions(b->provenance.assumptions, "positive = \"up\""));
}

TEST(NetcdfRealData, PariaMedslikDtmBathEqualsItsNetcdfConversionEverywhere) {
  REQUIRE_FILE(kParia + "dtm.bath");
  REQUIRE_FILE(kParia + "paria_gebco_bathymetry.nc");
  auto ascii = read_medslik_bathymetry(kParia + "dtm.bath");
  ASSERT_TRUE(ascii) << ascii.error().describe();
  auto nc = read_bathymetry(bathymetry_of(kParia + "paria_gebco_bathymetry.nc"));
  ASSERT_TRUE(nc) << nc.error().describe();
  ASSERT_EQ(ascii->grid.nx, 49u);
  ASSERT_EQ(ascii->grid.ny, 49u);
  // SOURCE.md: the .nc is dtm.bath rewritten (depth -> -elevation, 9999 -> fill, rows south->north).
  for (std::size_t n = 0; n < 49 * 49; ++n) {
    if (std::isnan(nc->elevation_m[n])) {
      EXPECT_TRUE(std::isnan(ascii->elevation_m[n])) << n;
    } else {
      EXPECT_DOUBLE_EQ(ascii->elevation_m[n], nc->elevation_m[n]) << n;
    }
  }
  for (std::size_t i = 0; i < 49; ++i) EXPECT_NEAR(ascii->grid.lon_deg[i], nc->grid.lon_deg[i], 1e-5);
  // dtm.bath line 4 is the north-west node (13N, 66W): 4952 m (head -4 dtm.bath).
  EXPECT_DOUBLE_EQ(ascii->elevation_m[48 * 49 + 0], -4952.0);
}

TEST(NetcdfRealData, ArcticGridRelativeVectorsAreRotatedToEastNorth) {
  REQUIRE_FILE(kArctic);
  auto c = read_currents(currents_of({kArctic}));
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_TRUE(c->grid.two_dimensional);
  EXPECT_EQ(c->grid.nx, 91u);
  EXPECT_EQ(c->grid.ny, 51u);
  ASSERT_EQ(c->depth_m.size(), 17u);
  EXPECT_DOUBLE_EQ(c->depth_m.back(), 3000.0);
  ASSERT_EQ(c->time_s.size(), 5u);
  EXPECT_DOUBLE_EQ(c->time_s[0], 1454328000.0);  // ncdump -v time: 1454328000 seconds since 1970-01-01
  ASSERT_EQ(c->grid.native_x_m.size(), 91u);
  EXPECT_DOUBLE_EQ(c->grid.native_x_m[0], -1971000.0);  // ncdump -v X: -1971 km
  EXPECT_NE(c->grid.proj_definition.find("+proj=stere"), std::string::npos);
  // ncdump -b c -v u,v,longitude Arctic20_1to5Feb_2016.nc: u(0,0,25,45) = 273, v(0,0,25,45) = -51,
  // longitude(25,45) = 17.6223717 (ncdump -p 9,17). On a north polar stereographic grid with lon_0 = 58 (proj4_string),
  // the grid x axis points at alpha = lon - lon_0 clockwise of east, so by hand:
  //   east = u cos(alpha) + v sin(alpha),  north = -u sin(alpha) + v cos(alpha).
  const double u = 273 * kArcticScale, v = -51 * kArcticScale;
  const double alpha = (static_cast<double>(17.6223717f) - 58.0) * std::numbers::pi / 180.0;
  const double east = u * std::cos(alpha) + v * std::sin(alpha);
  const double north = -u * std::sin(alpha) + v * std::cos(alpha);
  EXPECT_NEAR(c->east_mps[at(*c, 0, 0, 25, 45)], east, 1e-9);    // 0.07356 m/s
  EXPECT_NEAR(c->north_mps[at(*c, 0, 0, 25, 45)], north, 1e-9);  // 0.04212 m/s
  EXPECT_NEAR(std::hypot(c->east_mps[at(*c, 0, 0, 25, 45)], c->north_mps[at(*c, 0, 0, 25, 45)]), std::hypot(u, v), 1e-12);
  // u(2,0,10,80) = 219, v(2,0,10,80) = 269, longitude(10,80) = 44.393898 (ncdump -p 9,17).
  const double u2 = 219 * kArcticScale, v2 = 269 * kArcticScale;
  const double a2 = (static_cast<double>(44.393898f) - 58.0) * std::numbers::pi / 180.0;
  EXPECT_NEAR(c->east_mps[at(*c, 2, 0, 10, 80)], u2 * std::cos(a2) + v2 * std::sin(a2), 1e-9);
  EXPECT_NEAR(c->north_mps[at(*c, 2, 0, 10, 80)], -u2 * std::sin(a2) + v2 * std::cos(a2), 1e-9);
  EXPECT_TRUE(mentions(c->provenance.assumptions, "grid-relative"));
}

TEST(NetcdfRealData, ArcticRegionCutOfTheCurvilinearGridKeepsValuesAndRotation) {
  REQUIRE_FILE(kArctic);
  auto whole = read_currents(currents_of({kArctic}));
  ASSERT_TRUE(whole) << whole.error().describe();
  CurrentSource spec = currents_of({kArctic});
  spec.region = LonLatBox{10.0, 30.0, 74.0, 80.0};  // Svalbard and the Barents Sea opening
  spec.max_depth_m = 100.0;
  auto cut = read_currents(spec);
  ASSERT_TRUE(cut) << cut.error().describe();
  EXPECT_LT(cut->grid.nx, 91u);
  EXPECT_LT(cut->grid.ny, 51u);
  EXPECT_EQ(cut->depth_m.back(), 100.0);
  ASSERT_EQ(cut->grid.lon_deg.size(), cut->grid.nx * cut->grid.ny);
  // Locate the cut's first node in the whole grid, then compare every value (rotation included).
  std::size_t j0 = 0, i0 = 0;
  for (std::size_t n = 0; n < 91 * 51; ++n) {
    if (whole->grid.lon_deg[n] == cut->grid.lon_deg[0] && whole->grid.lat_deg[n] == cut->grid.lat_deg[0]) {
      j0 = n / 91;
      i0 = n % 91;
    }
  }
  bool any_inside = false;
  for (std::size_t j = 0; j < cut->grid.ny; ++j) {
    for (std::size_t i = 0; i < cut->grid.nx; ++i) {
      const double lon = cut->grid.lon_deg[j * cut->grid.nx + i], lat = cut->grid.lat_deg[j * cut->grid.nx + i];
      any_inside = any_inside || (lon >= 10.0 && lon <= 30.0 && lat >= 74.0 && lat <= 80.0);
      for (std::size_t k = 0; k < cut->depth_m.size(); ++k) {
        const double a = cut->east_mps[at(*cut, 4, k, j, i)], b = whole->east_mps[at(*whole, 4, k, j0 + j, i0 + i)];
        if (std::isnan(b)) {
          EXPECT_TRUE(std::isnan(a));
        } else {
          EXPECT_DOUBLE_EQ(a, b);
        }
      }
    }
  }
  EXPECT_TRUE(any_inside);
}

TEST(NetcdfRealData, ArcticComponentsAreLeftAloneWhenDeclaredGeographic) {
  REQUIRE_FILE(kArctic);
  auto c = read_currents(currents_of({kArctic}, VectorFrame::geographic));
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_DOUBLE_EQ(c->east_mps[at(*c, 0, 0, 25, 45)], 273 * kArcticScale);
  EXPECT_DOUBLE_EQ(c->north_mps[at(*c, 0, 0, 25, 45)], -51 * kArcticScale);
}

TEST(NetcdfRealData, ArcticSeabedFromFillMaskFollowsTheModelBathymetry) {
  REQUIRE_FILE(kArctic);
  auto c = read_currents(currents_of({kArctic}));
  ASSERT_TRUE(c) << c.error().describe();
  auto seabed = derive_seabed_from_fill_mask(*c);
  ASSERT_TRUE(seabed) << seabed.error().describe();
  // ncdump -b c -v u: column (0,k,25,45) valid for k = 0..11 (down to 300 m), _ from 500 m on;
  // ncdump -b c -v h: h(25,45) = 328 m, between the 300 and 500 m levels.
  EXPECT_DOUBLE_EQ(seabed->elevation_m[25 * 91 + 45], -300.0);
  // The model's own bathymetry, read as a bathymetry grid (sea_floor_depth_below_sea_level, positive down).
  auto h = read_bathymetry(bathymetry_of(kArctic));
  ASSERT_TRUE(h) << h.error().describe();
  EXPECT_NE(h->provenance.variable.find("h "), std::string::npos);
  EXPECT_DOUBLE_EQ(h->elevation_m[25 * 91 + 45], -328.0);
  // `mask` (option_0 = land, option_1 = water) makes land missing: SOURCE.md says the surface level is
  // filled exactly where mask == 0, so h is NaN exactly where the fill-mask seabed is.
  EXPECT_TRUE(mentions(h->provenance.assumptions, "land mask 'mask' applied"));
  std::size_t land = 0;
  for (std::size_t n = 0; n < 91 * 51; ++n) {
    EXPECT_EQ(std::isnan(h->elevation_m[n]), std::isnan(seabed->elevation_m[n])) << n;
    land += std::isnan(h->elevation_m[n]) ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(land) / (91 * 51), 0.078, 0.005);  // SOURCE.md: 7.8 % land
}

// CurrentSource::levels: reading slab by slab (how build_environment reads) gives every value of
// the whole read, bit for bit, with the depths of the slab; and read_current_axes gives the axes
// alone. On the 8 Paria days (4 levels, concatenated along time) and the Arctic grid (17 levels,
// grid-relative vectors rotated per node) with a depth cut. Levels outside the data are an error.
TEST(NetcdfRealData, ReadingSlabsOfLevelsGivesTheValuesOfTheWholeRead) {
  REQUIRE_FILE(paria_day(22));
  REQUIRE_FILE(kArctic);
  CurrentSource arctic = currents_of({kArctic});
  arctic.max_depth_m = 800.0;
  for (const CurrentSource& spec : {currents_of(paria_days()), arctic}) {
    const auto whole = read_currents(spec);
    ASSERT_TRUE(whole) << whole.error().describe();
    const auto axes = read_current_axes(spec);
    ASSERT_TRUE(axes) << axes.error().describe();
    EXPECT_TRUE(axes->east_mps.empty() && axes->north_mps.empty());
    EXPECT_EQ(axes->depth_m, whole->depth_m);
    EXPECT_EQ(axes->time_s, whole->time_s);
    EXPECT_EQ(axes->grid.lon_deg, whole->grid.lon_deg);
    EXPECT_EQ(axes->provenance.assumptions, whole->provenance.assumptions);
    const std::size_t nz = whole->depth_m.size(), nt = whole->time_s.size();
    const std::size_t plane = whole->grid.nx * whole->grid.ny;
    ASSERT_GE(nz, 4u);
    for (const std::size_t per_slab : {std::size_t{1}, std::size_t{3}}) {
      std::size_t mismatches = 0;
      for (std::size_t first = 0; first < nz; first += per_slab) {
        CurrentSource slab_spec = spec;
        slab_spec.levels = CurrentSource::LevelRange{first, std::min(per_slab, nz - first)};
        const auto slab = read_currents(slab_spec);
        ASSERT_TRUE(slab) << slab.error().describe();
        const std::size_t count = slab_spec.levels->count;
        ASSERT_EQ(slab->depth_m.size(), count);
        EXPECT_EQ(slab->depth_m.front(), whole->depth_m[first]);
        ASSERT_EQ(slab->east_mps.size(), nt * count * plane);
        for (std::size_t t = 0; t < nt; ++t) {
          for (std::size_t k = 0; k < count; ++k) {
            for (std::size_t c = 0; c < plane; ++c) {
              const std::size_t a = (t * count + k) * plane + c, b = (t * nz + first + k) * plane + c;
              const double e1 = slab->east_mps[a], e2 = whole->east_mps[b];
              const double n1 = slab->north_mps[a], n2 = whole->north_mps[b];
              const bool same = (e1 == e2 || (std::isnan(e1) && std::isnan(e2))) &&
                                (n1 == n2 || (std::isnan(n1) && std::isnan(n2)));
              mismatches += same ? 0 : 1;
            }
          }
        }
      }
      EXPECT_EQ(mismatches, 0u) << spec.paths.front() << ", " << per_slab << " levels per slab";
    }
    CurrentSource beyond = spec;
    beyond.levels = CurrentSource::LevelRange{nz - 1, 2};
    const auto bad = read_currents(beyond);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(bad.error().field, "levels");
    EXPECT_NE(bad.error().message.find(std::to_string(nz) + " depth levels"), std::string::npos) << bad.error().message;
  }
}

// BathymetrySource::rows: reading bands of rows (how build_environment reads a bathymetry file)
// gives every value of the whole read, with the y coordinates of the band; read_bathymetry_axes
// gives the grid alone. GEBCO (Paria), ETOPO20 whole and across the Greenwich seam (two x pieces),
// and both GMT tiles. Rows outside the grid are an error.
TEST(NetcdfRealData, ReadingBandsOfRowsGivesTheValuesOfTheWholeRead) {
  const std::string gebco = kParia + "paria_gebco_bathymetry.nc";
  REQUIRE_FILE(gebco);
  REQUIRE_FILE(kEtopo20);
  REQUIRE_FILE(kTut);
  REQUIRE_FILE(kGuinea);
  for (const BathymetrySource& spec : {bathymetry_of(gebco), bathymetry_of(kEtopo20),
                                       bathymetry_of(kEtopo20, LonLatBox{-10.0, 10.0, -5.0, 5.0}), bathymetry_of(kTut),
                                       bathymetry_of(kGuinea)}) {
    const auto whole = read_bathymetry(spec);
    ASSERT_TRUE(whole) << whole.error().describe();
    const auto axes = read_bathymetry_axes(spec);
    ASSERT_TRUE(axes) << axes.error().describe();
    EXPECT_TRUE(axes->elevation_m.empty());
    EXPECT_EQ(axes->grid.lat_deg, whole->grid.lat_deg);
    EXPECT_EQ(axes->grid.lon_deg, whole->grid.lon_deg);
    const std::size_t nx = whole->grid.nx, ny = whole->grid.ny;
    for (const std::size_t per_band : {std::size_t{1}, std::size_t{17}}) {
      std::size_t mismatches = 0;
      for (std::size_t first = 0; first < ny; first += per_band) {
        BathymetrySource band_spec = spec;
        band_spec.rows = BathymetrySource::RowRange{first, std::min(per_band, ny - first)};
        const auto band = read_bathymetry(band_spec);
        ASSERT_TRUE(band) << band.error().describe();
        const std::size_t count = band_spec.rows->count;
        ASSERT_EQ(band->grid.ny, count);
        ASSERT_EQ(band->grid.nx, nx);
        ASSERT_EQ(band->elevation_m.size(), count * nx);
        EXPECT_EQ(band->grid.lat_deg.front(), whole->grid.lat_deg[first]);
        for (std::size_t n = 0; n < count * nx; ++n) {
          const double a = band->elevation_m[n], b = whole->elevation_m[first * nx + n];
          mismatches += (a == b || (std::isnan(a) && std::isnan(b))) ? 0 : 1;
        }
      }
      EXPECT_EQ(mismatches, 0u) << spec.path << ", " << per_band << " rows per band";
    }
    BathymetrySource beyond = spec;
    beyond.rows = BathymetrySource::RowRange{ny - 1, 2};
    const auto bad = read_bathymetry(beyond);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
    EXPECT_EQ(bad.error().field, "rows");
  }
}

TEST(NetcdfRealData, Etopo20RegionCutsFindTheNamedNodes) {
  REQUIRE_FILE(kEtopo20);
  // Celebes Sea box of the paper's Map 1.
  auto b = read_bathymetry(bathymetry_of(kEtopo20, LonLatBox{123.0, 127.0, 1.0, 5.0}));
  ASSERT_TRUE(b) << b.error().describe();
  EXPECT_EQ(b->grid.nx, 12u);
  EXPECT_EQ(b->grid.ny, 12u);
  // ncdump -b c -v ROSE,ETOPO20X1_1081,ETOPO20Y etopo20.cdf: ROSE(278,314) = -3865.125 at
  // ETOPO20X1_1081[314] = 124.8333229, ETOPO20Y[278] = 2.8333241. Box node (j=5, i=5).
  EXPECT_NEAR(b->grid.lon_deg[5], 124.8333229, 1e-6);
  EXPECT_NEAR(b->grid.lat_deg[5], 2.8333241, 1e-6);
  EXPECT_DOUBLE_EQ(b->elevation_m[5 * 12 + 5], -3865.125);
  EXPECT_TRUE(mentions(b->provenance.assumptions, "relief"));  // long_name "RELIEF OF ...": positive up
}

TEST(NetcdfRealData, Etopo20BoxAcrossTheGreenwichSeamIsStitchedFromBothEnds) {
  REQUIRE_FILE(kEtopo20);
  // ETOPO20X1_1081 runs 20.1667 .. 380.1667; a box 10W..10E needs the columns 340.17..360.17 shifted by -360.
  auto b = read_bathymetry(bathymetry_of(kEtopo20, LonLatBox{-10.0, 10.0, 0.0, 1.0}));
  ASSERT_TRUE(b) << b.error().describe();
  EXPECT_EQ(b->grid.nx, 60u);
  for (std::size_t i = 1; i < b->grid.nx; ++i) EXPECT_GT(b->grid.lon_deg[i], b->grid.lon_deg[i - 1]);
  EXPECT_NEAR(b->grid.lon_deg.front(), -9.8333, 1e-3);
  EXPECT_NEAR(b->grid.lon_deg.back(), 9.8333, 1e-3);
  // ncdump: ROSE(270,1020) = -4859.625 at ETOPO20X1_1081[1020] = 360.1666327 (0.1666 E), ETOPO20Y[270] = 0.1666577.
  std::size_t i = 0;
  while (i < b->grid.nx && std::fabs(b->grid.lon_deg[i] - 0.1666327) > 1e-6) ++i;
  ASSERT_LT(i, b->grid.nx);
  EXPECT_DOUBLE_EQ(b->elevation_m[0 * 60 + i], -4859.625);
  // ROSE(270,1019) = -4905 at 359.8332994 (-0.1667 E), just west of the seam.
  EXPECT_DOUBLE_EQ(b->elevation_m[0 * 60 + i - 1], -4905.0);
}

TEST(NetcdfRealData, GmtEtopo5TilesReadAsElevation) {
  REQUIRE_FILE(kTut);
  auto t = read_bathymetry(bathymetry_of(kTut));
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_EQ(t->grid.nx, 73u);
  EXPECT_EQ(t->grid.ny, 61u);
  // ncdump -b c -v z tut_bathy.nc: z(0,0) = -4815 (30N, 66W); z(27,14) = -89, the Bermuda pedestal.
  EXPECT_DOUBLE_EQ(t->elevation_m[0], -4815.0);
  EXPECT_DOUBLE_EQ(t->elevation_m[27 * 73 + 14], -89.0);
  EXPECT_NEAR(t->grid.lon_deg[14], -64.8333, 1e-4);
  REQUIRE_FILE(kGuinea);
  auto g = read_bathymetry(bathymetry_of(kGuinea));
  ASSERT_TRUE(g) << g.error().describe();
  // ncdump -b c -v z guinea_bay.nc: z(0,0) = -4876, z(60,60) = -100.
  EXPECT_DOUBLE_EQ(g->elevation_m[0], -4876.0);
  EXPECT_DOUBLE_EQ(g->elevation_m[60 * 61 + 60], -100.0);
}

TEST(NetcdfRealData, DescribeSaysWhatEachFileHoldsAndHowItWouldBeRead) {
  REQUIRE_FILE(paria_day(22));
  auto p = describe_netcdf_file(paria_day(22));
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->current_variables, "uo, vo");
  EXPECT_EQ(p->time_count, 1u);
  ASSERT_TRUE(p->min_lon_deg);
  EXPECT_NEAR(*p->min_lon_deg, -66.0, 1e-6);
  EXPECT_NEAR(*p->max_lat_deg, 13.0, 1e-6);
  bool packed_uo = false;
  for (const auto& v : p->variables) {
    if (v.name == "uo") packed_uo = v.packed && v.fill_value && *v.fill_value == -32767.0;
  }
  EXPECT_TRUE(packed_uo);
  const std::string text = p->to_text();
  EXPECT_NE(text.find("auvplan would read"), std::string::npos);
  EXPECT_NE(text.find("2017-04-22T12:00:00Z"), std::string::npos);
  std::cout << text;

  REQUIRE_FILE(kArctic);
  auto a = describe_netcdf_file(kArctic);
  ASSERT_TRUE(a) << a.error().describe();
  EXPECT_EQ(a->current_variables, "u, v");
  EXPECT_NE(a->current_reason.find("grid-relative"), std::string::npos);
  EXPECT_EQ(a->bathymetry_variable, "h");
  std::cout << a->to_text();

  REQUIRE_FILE(kEtopo20);
  auto e = describe_netcdf_file(kEtopo20);
  ASSERT_TRUE(e) << e.error().describe();
  EXPECT_EQ(e->bathymetry_variable, "ROSE");
  EXPECT_TRUE(e->current_variables.empty());
  std::cout << e->to_text();
}

}  // namespace
