// The exchange formats parse back with independent parsers and keep every number exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <sstream>

#include "auvplan/output/route_export.hpp"

namespace auvplan {
namespace {

ExportedRoute sample_route() {
  ExportedRoute r;
  r.id = "route-1";
  r.chosen = true;
  r.waypoints = {{123.25, 1.25, 10.0}, {124.0, 2.0, 150.5}, {126.11, 3.91, 20.0}};
  r.numbers = {{"time_lo_s", 324092.3}, {"time_hi_s", std::numeric_limits<double>::infinity()}};
  r.texts = {{"feasibility", "feasible"}};
  return r;
}

TEST(RouteExport, GeoJsonIsAFeatureCollectionWithLonLatElevationOrder) {
  const auto doc = nlohmann::json::parse(to_geojson({sample_route()}));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  const auto& feature = doc["features"][0];
  EXPECT_EQ(feature["geometry"]["type"], "LineString");
  const auto& first = feature["geometry"]["coordinates"][0];
  EXPECT_DOUBLE_EQ(first[0].get<double>(), 123.25);
  EXPECT_DOUBLE_EQ(first[1].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(first[2].get<double>(), -10.0);  // elevation = -depth
  EXPECT_TRUE(feature["properties"]["chosen"].get<bool>());
  EXPECT_TRUE(feature["properties"]["time_hi_s"].is_null());
  EXPECT_EQ(feature["properties"]["time_hi_s_note"], "+infinity");
}

TEST(RouteExport, GpxParsesAndCarriesDepthInTheExtension) {
  const std::string gpx = to_gpx(sample_route(), "Map 1 <test> & co");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(gpx.c_str()));
  const auto root = doc.child("gpx");
  EXPECT_STREQ(root.attribute("version").value(), "1.1");
  EXPECT_STREQ(root.child("metadata").child("name").text().get(), "Map 1 <test> & co");
  std::size_t points = 0;
  for (const auto& pt : root.child("trk").child("trkseg").children("trkpt")) {
    const double depth = pt.child("extensions").child("auvplan:depth_m").text().as_double();
    EXPECT_DOUBLE_EQ(pt.child("ele").text().as_double(), -depth);
    ++points;
  }
  EXPECT_EQ(points, 3u);
}

TEST(RouteExport, CsvHasHeaderAndRoundTripsNumbers) {
  std::istringstream in(to_waypoints_csv(sample_route()));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "index,lon_deg,lat_deg,depth_m");
  std::getline(in, line);
  EXPECT_EQ(line, "0,123.25,1.25,10");
}

TEST(RouteExport, FormatDoubleIsShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(std::stod(format_double(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_double(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace auvplan
