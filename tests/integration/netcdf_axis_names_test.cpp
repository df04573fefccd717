// Axes the file does not label, named by the caller (BathymetrySource::axes, CurrentSource::axes;
// the scenario's bathymetry.axes and currents.axes): a GMT/COARDS grid z(y, x) whose x and y carry
// no units (ETOPO2v2g .grd) was refused with "no longitude/latitude coordinates for dimensions
// 'y', 'x'" and no way to say which axis is which. Synthetic files written at test time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "support/synthetic_netcdf.hpp"

namespace {

using namespace auvplan;

auvplan::testing::SyntheticAttribute text(const std::string& name, const std::string& value) {
  return {name, value, NC_CHAR, {}};
}
using auvplan::testing::ScratchDir;
using auvplan::testing::SyntheticFile;
using auvplan::testing::SyntheticVariable;

// A GMT/COARDS grid as ETOPO2v2g ships it: z(y, x), x and y in degrees without any attribute.
// Rows south to north: z = -100 * (j + 1) - i, so (j, i) can be read back from a value.
SyntheticFile gmt_grid_without_units() {
  SyntheticFile f;
  f.dims = {{"y", 3}, {"x", 4}};
  std::vector<double> z;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) z.push_back(-100.0 * (j + 1) - i);
  f.variables = {{"x", NC_DOUBLE, {"x"}, {}, {10.0, 10.5, 11.0, 11.5}},
                 {"y", NC_DOUBLE, {"y"}, {}, {42.0, 42.5, 43.0}},
                 {"z", NC_FLOAT, {"y", "x"}, {text("long_name", "elevation")}, z},
                 {"weights", NC_DOUBLE, {"y", "x"}, {}, std::vector<double>(12, 1.0)}};
  return f;
}

BathymetrySource bathymetry_at(const std::string& path, AxisVariableNames axes = {}) {
  BathymetrySource spec;
  spec.path = path;
  spec.variable = "z";
  spec.axes = std::move(axes);
  return spec;
}

TEST(NetcdfAxisNames, UnlabelledGmtGridFailsWithAHintThatNamesTheAxesOption) {
  ScratchDir dir("axes_hint");
  const std::string path = dir.file("etopo2v2g.grd");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, gmt_grid_without_units()));
  auto b = read_bathymetry(bathymetry_at(path));
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code, ErrorCode::missing_variable);
  EXPECT_EQ(b.error().source, path);
  const std::string& m = b.error().message;
  EXPECT_NE(m.find("no longitude/latitude coordinates for dimensions 'y', 'x'"), std::string::npos) << m;
  const std::string hint = "say so with axes {\"lon\": \"x\", \"lat\": \"y\"} (bathymetry.axes or currents.axes in a scenario)";
  ASSERT_GE(m.size(), hint.size());
  EXPECT_EQ(m.substr(m.size() - hint.size()), hint) << m;  // the message ends with the hint
}

TEST(NetcdfAxisNames, NamedLonLatReadTheGridTheRightWayRound) {
  ScratchDir dir("axes_named");
  const std::string path = dir.file("etopo2v2g.grd");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, gmt_grid_without_units()));
  auto b = read_bathymetry(bathymetry_at(path, {"x", "y", "", ""}));
  ASSERT_TRUE(b) << b.error().describe();
  ASSERT_EQ(b->grid.nx, 4u);
  ASSERT_EQ(b->grid.ny, 3u);
  EXPECT_EQ(b->grid.lon_deg[3], 11.5);
  EXPECT_EQ(b->grid.lat_deg[2], 43.0);
  // Elevation positive up by the long_name rule: z is the elevation as stored.
  EXPECT_EQ(b->elevation_m[2 * 4 + 1], -301.0);
  bool noted = false;
  for (const auto& a : b->provenance.assumptions) noted = noted || a.find("as the caller named it") != std::string::npos;
  EXPECT_TRUE(noted);
  // A region cut works on the named axes as on labelled ones.
  auto cut_spec = bathymetry_at(path, {"x", "y", "", ""});
  cut_spec.region = LonLatBox{10.4, 11.1, 42.4, 43.1};
  auto cut = read_bathymetry(cut_spec);
  ASSERT_TRUE(cut) << cut.error().describe();
  EXPECT_EQ(cut->grid.nx, 2u);
  EXPECT_EQ(cut->grid.ny, 2u);
  EXPECT_EQ(cut->elevation_m[0], -201.0);
}

TEST(NetcdfAxisNames, NamesThatAreNotCoordinatesOfTheVariableAreErrorsNamingTheField) {
  ScratchDir dir("axes_bad");
  SyntheticFile f = gmt_grid_without_units();
  f.dims.push_back({"other", 2});
  f.variables.push_back({"elsewhere", NC_DOUBLE, {"other"}, {}, {0.0, 1.0}});
  const std::string path = dir.file("grid.nc");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, f));
  struct Case {
    AxisVariableNames axes;
    ErrorCode code;
    const char* field;
  };
  const Case cases[] = {
      {{"longitude", "y", "", ""}, ErrorCode::missing_variable, "axes.lon"},  // absent
      {{"x", "weights", "", ""}, ErrorCode::invalid_data, "axes.lat"},        // 2-D
      {{"elsewhere", "y", "", ""}, ErrorCode::invalid_data, "axes.lon"},      // not on z's dimensions
      {{"x", "x", "", ""}, ErrorCode::invalid_data, "axes.lat"},              // the same axis twice
      {{"x", "y", "y", ""}, ErrorCode::invalid_argument, "axes.depth"},       // a bathymetry has no depth axis
      {{"x", "y", "", "y"}, ErrorCode::invalid_argument, "axes.time"},
  };
  for (const Case& c : cases) {
    auto b = read_bathymetry(bathymetry_at(path, c.axes));
    ASSERT_FALSE(b) << c.field;
    EXPECT_EQ(b.error().code, c.code) << c.field << ": " << b.error().describe();
    EXPECT_EQ(b.error().field, c.field) << b.error().describe();
    EXPECT_EQ(b.error().source, path);
  }
}

TEST(NetcdfAxisNames, CurrentsWithNamedLonLatDepthAndTimeOnUnlabelledDimensions) {
  ScratchDir dir("axes_currents");
  SyntheticFile f;
  f.dims = {{"t", 2}, {"k", 2}, {"y", 2}, {"x", 3}};
  std::vector<double> u, v;
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
          u.push_back(0.1 * t + 0.01 * k + 0.001 * j + 0.0001 * i);
          v.push_back(-0.5);
        }
  // The depth and time values sit in variables whose names differ from their dimensions', so no
  // CF rule links them to 'k' and 't'; x and y have no attributes at all.
  f.variables = {{"x", NC_DOUBLE, {"x"}, {}, {5.0, 5.1, 5.2}},
                 {"y", NC_DOUBLE, {"y"}, {}, {60.0, 60.1}},
                 {"level_depth", NC_DOUBLE, {"k"}, {text("units", "m")}, {0.0, 25.0}},
                 {"hours", NC_DOUBLE, {"t"}, {text("units", "hours since 2020-01-01 00:00:00")}, {0.0, 6.0}},
                 {"u", NC_DOUBLE, {"t", "k", "y", "x"}, {text("units", "m/s")}, u},
                 {"v", NC_DOUBLE, {"t", "k", "y", "x"}, {text("units", "m/s")}, v}};
  const std::string path = dir.file("roms_like.nc");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, f));
  CurrentSource spec;
  spec.paths = {path};
  spec.east_variable = "u";
  spec.north_variable = "v";
  spec.vector_frame = VectorFrame::geographic;
  auto unnamed = read_currents(spec);
  ASSERT_FALSE(unnamed);
  EXPECT_NE(unnamed.error().message.find("currents.axes"), std::string::npos) << unnamed.error().describe();
  spec.axes = {"x", "y", "level_depth", "hours"};
  auto c = read_currents(spec);
  ASSERT_TRUE(c) << c.error().describe();
  ASSERT_EQ(c->depth_m.size(), 2u);
  EXPECT_EQ(c->depth_m[1], 25.0);
  ASSERT_EQ(c->time_s.size(), 2u);
  EXPECT_EQ(c->time_s[1] - c->time_s[0], 6.0 * 3600.0);
  EXPECT_EQ(c->time_s[0], 1577836800.0);  // 2020-01-01T00:00:00Z
  // (t 1, k 1, j 1, i 2)
  const std::size_t at = ((1 * 2 + 1) * 2 + 1) * 3 + 2;
  EXPECT_NEAR(c->east_mps[at], 0.1 + 0.01 + 0.001 + 0.0002, 1e-15);
}

TEST(NetcdfAxisNames, ScenarioAxesReachTheReaderAndItsErrorsNameTheScenarioField) {
  ScratchDir dir("axes_scenario");
  const std::string path = dir.file("etopo2v2g.grd");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, gmt_grid_without_units()));
  ScenarioBathymetry b;
  b.kind = BathymetrySourceKind::file;
  b.file = path;
  b.axes = {"x", "y", "", ""};
  auto read = default_data_readers().read_bathymetry(b);
  ASSERT_TRUE(read) << read.error().describe();
  auto rows = default_data_readers().open_bathymetry_by_rows(b);
  ASSERT_TRUE(rows) << rows.error().describe();
  b.axes.lon = "nothing";
  auto bad = default_data_readers().read_bathymetry(b);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().field, "bathymetry.axes.lon");
  auto bad_rows = default_data_readers().open_bathymetry_by_rows(b);
  ASSERT_FALSE(bad_rows);
  EXPECT_EQ(bad_rows.error().field, "bathymetry.axes.lon");
}

TEST(NetcdfAxisNames, ScenarioFieldsAreValidated) {
  const std::string head = R"({"name": "t", "region": {"lon_min_deg": 10, "lon_max_deg": 11, "lat_min_deg": 42,
    "lat_max_deg": 43, "depth_max_m": 100}, "start": {"lon_deg": 10.2, "lat_deg": 42.2, "depth_m": 5},
    "end": {"lon_deg": 10.8, "lat_deg": 42.8, "depth_m": 5}, )";
  const std::string builtin_currents = R"("currents": {"source": "builtin", "builtin": "paper-map1"}, )";
  auto ok = parse_scenario(head + builtin_currents +
                           R"("bathymetry": {"source": "builtin", "builtin": "paper-map1"}})");
  ASSERT_TRUE(ok) << ok.error().describe();
  EXPECT_TRUE(ok->bathymetry.axes.empty());
  // Only with a file source; only the axes a source has; at least one name.
  auto misplaced = parse_scenario(head + builtin_currents +
                                  R"("bathymetry": {"source": "builtin", "builtin": "paper-map1", "axes": {"lon": "x"}}})");
  ASSERT_FALSE(misplaced);
  EXPECT_EQ(misplaced.error().field, "bathymetry.axes");
  auto depth = parse_scenario(head + builtin_currents +
                              R"("bathymetry": {"source": "builtin", "builtin": "paper-map1", "axes": {"depth": "z"}}})");
  ASSERT_FALSE(depth);
  EXPECT_NE(depth.error().message.find("bathymetry.axes.depth"), std::string::npos) << depth.error().message;
  auto currents = parse_scenario(head + R"("currents": {"source": "builtin", "builtin": "paper-map1", "axes": {"lon": "x"}}, )" +
                                 R"("bathymetry": {"source": "builtin", "builtin": "paper-map1"}})");
  ASSERT_FALSE(currents);
  EXPECT_EQ(currents.error().field, "currents.axes");
  auto empty = parse_scenario(head + builtin_currents +
                              R"("bathymetry": {"source": "builtin", "builtin": "paper-map1", "axes": {}}})");
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("bathymetry.axes"), std::string::npos) << empty.error().message;
}

}  // namespace
