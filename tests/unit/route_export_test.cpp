// The exchange formats parse back with independent parsers and keep every number exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <sstream>
#include <string>
#include <vector>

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

NavigationRoute sample_navigation(bool certified) {
  NavigationRoute r;
  r.id = "route-1";
  r.name = certified ? "Map 1 <test> & co" : "Map 1 <test> & co (uncertified)";
  r.description = certified ? "proven" : "UNCERTIFIED";
  r.certified = certified;
  r.verdict = certified ? "proven" : "unknown";
  r.departure_s = 1492819200.0;  // 2017-04-22T00:00:00Z
  r.points = {{{123.25, 1.25, 10.0}, 0.0, 1492819200.0, 1492819200.0},
              {{124.0, 2.0, 150.5}, 1000.25, 1492819200.0 + 1000.4, 1492819200.0 + 1500.6},
              {{126.11, 3.91, 1e-7}, 2000.0, 1492819200.0 + 2000.0, std::numeric_limits<double>::infinity()}};
  r.track = {{123.25, 1.25, 10.0}, {124.5, 2.5, 80.0}, {126.11, 3.91, 20.0}};
  return r;
}

TEST(RouteExport, GpxHasARouteOfTimedPointsAndATrackOfTheCurve) {
  const std::string gpx = to_gpx(sample_navigation(true));
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(gpx.c_str()));
  const auto root = doc.child("gpx");
  EXPECT_STREQ(root.attribute("version").value(), "1.1");
  EXPECT_STREQ(root.child("metadata").child("name").text().get(), "Map 1 <test> & co");
  EXPECT_STREQ(root.child("rte").child("type").text().get(), "certified");
  std::vector<std::string> times, latest;
  for (const auto& pt : root.child("rte").children("rtept")) {
    const double depth = pt.child("extensions").child("auvplan:depth_m").text().as_double();
    EXPECT_DOUBLE_EQ(pt.child("ele").text().as_double(), -depth);
    times.emplace_back(pt.child("time").text().get());
    latest.emplace_back(pt.child("extensions").child("auvplan:latest_arrival").text().get());
  }
  ASSERT_EQ(times.size(), 3u);
  // Earliest arrivals rounded down to the second, latest ones up; an unbounded latest says so.
  EXPECT_EQ(times[0], "2017-04-22T00:00:00Z");
  EXPECT_EQ(times[1], "2017-04-22T00:16:40Z");
  EXPECT_EQ(latest[1], "2017-04-22T00:25:01Z");
  EXPECT_EQ(latest[2], "unbounded");
  std::size_t track = 0;
  for (const auto& pt : root.child("trk").child("trkseg").children("trkpt")) {
    EXPECT_FALSE(std::string(pt.attribute("lat").value()).find('e') != std::string::npos);
    ++track;
  }
  EXPECT_EQ(track, 3u);
  // xsd:decimal has no exponent: 1e-7 m of depth is written in fixed notation.
  EXPECT_EQ(gpx.find("e-07"), std::string::npos);
}

TEST(RouteExport, UncertifiedRoutesSayItInNameTypeAndCsvHeader) {
  const NavigationRoute r = sample_navigation(false);
  const std::string gpx = to_gpx(r);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(gpx.c_str()));
  EXPECT_NE(std::string(doc.child("gpx").child("rte").child("name").text().get()).find("uncertified"),
            std::string::npos);
  EXPECT_STREQ(doc.child("gpx").child("rte").child("type").text().get(), "uncertified");
  EXPECT_STREQ(doc.child("gpx").child("trk").child("type").text().get(), "uncertified");
  const std::string csv = to_navigation_csv(r);
  EXPECT_NE(csv.substr(0, csv.find('\n')).find("uncertified"), std::string::npos);
  EXPECT_NE(csv.find("certificate: unknown"), std::string::npos);
}

TEST(RouteExport, CsvHasARowPerRoutePointWithArrivalWindows) {
  std::istringstream in(to_navigation_csv(sample_navigation(true)));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# ", 0), 0u);
  std::getline(in, line);
  EXPECT_EQ(line, "index,lon_deg,lat_deg,depth_m,distance_m,earliest_utc,latest_utc,earliest_s,latest_s");
  std::getline(in, line);
  EXPECT_EQ(line, "0,123.25,1.25,10,0,2017-04-22T00:00:00Z,2017-04-22T00:00:00Z,0,0");
  std::getline(in, line);
  EXPECT_EQ(line.rfind("1,124,2,150.5,1000.25,2017-04-22T00:16:40Z,2017-04-22T00:25:01Z,", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.size() - 1), ",") << "an unbounded latest arrival is left empty: " << line;
}

TEST(RouteExport, FormatDoubleIsShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(std::stod(format_double(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_double(std::numeric_limits<double>::infinity()), "inf");
}

}  // namespace
}  // namespace auvplan
