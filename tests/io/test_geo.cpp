// Geographic routes (docs/scenario-format.md, "Geographic routes"; model.md M88): the local
// tangent plane's conversions, geodetic scenarios resolved into metres, and GPX and RTZ
// route files with their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "trackline/geo/local_frame.hpp"
#include "trackline/geo/utc_time.hpp"
#include "trackline/scenario/reader_error.hpp"
#include "trackline/scenario/route_file.hpp"
#include "trackline/scenario/scenario_file.hpp"

namespace {

using trackline::geo::Geodetic;
using trackline::geo::LocalFrame;
using trackline::io::parse_route;
using trackline::io::ScenarioError;

/// The distance [m] between two nearby positions, from their differences in degrees on a
/// sphere of the WGS84 semi-major axis (ample for comparing within a millimetre).
double metres_between(Geodetic a, Geodetic b) {
  constexpr double radius = 6378137.0;
  constexpr double rad = std::numbers::pi / 180.0;
  const double north = (a.latitude_deg - b.latitude_deg) * rad * radius;
  const double east = (a.longitude_deg - b.longitude_deg) * rad * radius * std::cos(a.latitude_deg * rad);
  return std::hypot(north, east);
}

TEST(LocalFrame, RoundTripOverA20KmRouteWithinAMillimetre) {
  const LocalFrame frame(Geodetic{63.4480, 10.4100});
  double worst = 0.0;
  // A 20 km route out of the origin and back around it, every 100 m, in the four quadrants.
  for (int i = 0; i <= 200; ++i) {
    const double d = 100.0 * i;
    for (const double bearing : {0.3, 1.9, 3.5, 5.1}) {
      const Geodetic p = frame.to_geodetic(d * std::cos(bearing), d * std::sin(bearing));
      const auto ned = frame.to_ned(p.latitude_deg, p.longitude_deg);
      const Geodetic back = frame.to_geodetic(ned[0], ned[1]);
      worst = std::max(worst, metres_between(p, back));
      EXPECT_NEAR(ned[0], d * std::cos(bearing), 1e-3);
      EXPECT_NEAR(ned[1], d * std::sin(bearing), 1e-3);
    }
  }
  EXPECT_LT(worst, 1e-3);
  std::cout << "worst lat/lon -> NED -> lat/lon round trip over 20 km: " << worst * 1e3 << " mm\n";
}

TEST(LocalFrame, AxesAreNorthAndEast) {
  const LocalFrame frame(Geodetic{63.0, 10.0});
  const auto north = frame.to_ned(63.001, 10.0);  // about 111 m north
  EXPECT_GT(north[0], 100.0);
  EXPECT_NEAR(north[1], 0.0, 1e-6);
  const auto east = frame.to_ned(63.0, 10.001);  // about 50 m east at 63 degrees
  EXPECT_NEAR(east[0], 0.0, 1e-3);               // the parallel curves slightly south
  EXPECT_GT(east[1], 45.0);
  EXPECT_THROW(LocalFrame(Geodetic{91.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalFrame(Geodetic{0.0, 181.0}), std::invalid_argument);
}

TEST(UtcTime, ParsesAndFormatsTheEpoch) {
  using trackline::geo::format_utc;
  using trackline::geo::parse_utc;
  EXPECT_EQ(parse_utc("1970-01-01T00:00:00Z"), 0);
  EXPECT_EQ(parse_utc("2000-01-01T00:00:00Z"), 946684800);  // 10957 days
  EXPECT_EQ(parse_utc("2024-02-29T23:59:59Z"), 1709251199);
  for (const char* bad : {"2023-02-29T00:00:00Z", "2000-01-01T24:00:00Z", "2000-01-01 00:00:00Z", "2000-01-01T00:00:00",
                          "2000-01-01T00:00:00+01:00", "2000-13-01T00:00:00Z", "0000-01-01T00:00:00Z", ""})
    EXPECT_FALSE(parse_utc(bad).has_value()) << bad;
  EXPECT_EQ(format_utc(946684800, 0.0), "2000-01-01T00:00:00.000Z");
  EXPECT_EQ(format_utc(946684800, 0.1), "2000-01-01T00:00:00.100Z");
  EXPECT_EQ(format_utc(946684800, 86400.0 * 60 + 3661.5), "2000-03-01T01:01:01.500Z");  // 2000 is a leap year
}

TEST(GeodeticScenario, ResolvesIntoNedAtTheOrigin) {
  const std::string text = R"(path:
  type: waypoints
  frame: geodetic
  points: [[63.448, 10.41], [63.456, 10.40], [63.462, 10.37]]
initial: {x: 63.4475, y: 10.4105}
)";
  const auto loaded = trackline::io::parse_scenario(text, "geo.yaml");
  const auto& path = loaded.scenario.path;
  EXPECT_EQ(path.geo.frame, trackline::CoordinateFrame::ned);
  EXPECT_EQ(path.geo.origin[0], 63.448);  // the first point
  EXPECT_EQ(path.geo.origin[1], 10.41);
  const auto& points = path.of<trackline::WaypointRoute>().points;
  EXPECT_EQ(points[0][0], 0.0);
  EXPECT_EQ(points[0][1], 0.0);
  const LocalFrame frame(Geodetic{63.448, 10.41});
  const auto second = frame.to_ned(63.456, 10.40);
  EXPECT_EQ(points[1][0], second[0]);
  EXPECT_EQ(points[1][1], second[1]);
  EXPECT_LT(loaded.scenario.initial.x, 0.0);  // south of the origin
  EXPECT_GT(loaded.scenario.initial.y, 0.0);  // east of it
  // The resolved scenario reads back as itself (frame ned, the origin written out).
  const std::string yaml = trackline::io::to_yaml(loaded.scenario, false);
  EXPECT_EQ(trackline::io::to_yaml(trackline::io::parse_scenario(yaml, "resolved.yaml").scenario, false), yaml);
}

TEST(GeodeticScenario, RefusesWhatIsNotAPosition) {
  const auto message = [](const std::string& text) {
    try {
      (void)trackline::io::parse_scenario(text, "geo.yaml");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(
      message("path: {type: waypoints, frame: geodetic, points: [[63, 10], [95, 10]]}\ninitial: {x: 63, y: 10}\n"),
      "geo.yaml:1:61: path.points[1]: [95, 10] must be [latitude, longitude] in degrees (path.frame geodetic): a "
      "latitude in [-90, 90] and a longitude in [-180, 180]");
  EXPECT_NE(message("path: {type: waypoints, frame: geodetic, points: [[63, 10], [63.1, 10]]}\n")
                .find("initial.x: is required"),
            std::string::npos);
  EXPECT_NE(message("path: {type: line, frame: geodetic}\ninitial: {x: 63, y: 10}\n").find("path.origin: is required"),
            std::string::npos);
  EXPECT_NE(message("output: {epoch: 2000-01-01}\n").find("output.epoch: \"2000-01-01\" must be a UTC time"),
            std::string::npos);
  EXPECT_NE(message("path: {origin: [63, 10]}\n").find("path.origin: [63, 10] is unused with frame local"),
            std::string::npos);
}

TEST(RouteFile, GpxRouteOrFirstTrackAndRtzRadii) {
  const auto gpx = parse_route(R"(<?xml version="1.0"?>
<gpx xmlns="http://www.topografix.com/GPX/1/1"><trk><trkseg><trkpt lat="1" lon="2"/></trkseg>
<trkseg><trkpt lat="3" lon="4"/></trkseg></trk><trk><trkseg><trkpt lat="9" lon="9"/></trkseg></trk></gpx>)",
                               "t.gpx");
  ASSERT_EQ(gpx.points.size(), 2u);
  EXPECT_EQ(gpx.points[1][0], 3.0);
  EXPECT_EQ(gpx.points[1][1], 4.0);
  const auto rte = parse_route(R"(<gpx><trk><trkseg><trkpt lat="9" lon="9"/></trkseg></trk>
<rte><rtept lat="-1.5" lon="+2.25"/><rtept lat="5" lon="6"/></rte></gpx>)",
                               "r.gpx");
  ASSERT_EQ(rte.points.size(), 2u);  // the route, not the track
  EXPECT_EQ(rte.points[0][0], -1.5);
  EXPECT_EQ(rte.points[0][1], 2.25);
  const auto rtz = parse_route(R"(<route version="1.1"><waypoints><defaultWaypoint radius="0.1"/>
<waypoint radius="0.5"><position lat="1" lon="2"/></waypoint><waypoint><position lat="3" lon="4"/></waypoint>
</waypoints></route>)",
                               "r.rtz");
  ASSERT_EQ(rtz.radius.size(), 2u);
  EXPECT_EQ(*rtz.radius[0], 0.5 * 1852.0);
  EXPECT_EQ(*rtz.radius[1], 0.1 * 1852.0);
}

TEST(RouteFile, ErrorsNameTheLineColumnAndElement) {
  const auto message = [](const std::string& text) {
    try {
      (void)parse_route(text, "bad.gpx");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("<gpx><rte>\n  <rtept lat=\"1\" lon=\"2\"/>\n  <rtept lon=\"3\"/></rte></gpx>"),
            "bad.gpx:3:3: <rtept> 2: missing attribute 'lat'");  // at its '<'
  EXPECT_EQ(message("<gpx>\n<rte>\n</gpx>"), "bad.gpx:3:3: malformed XML: Start-end tags mismatch");
  EXPECT_EQ(message("<gpx><rte>\n<rtept lat=\"1\" lon=\"2\"></rte></gpx>"),
            "bad.gpx:2:26: malformed XML: Start-end tags mismatch");
  EXPECT_EQ(message("<gpx><rte><rtept lat=\"x\" lon=\"2\"/></rte></gpx>"),
            "bad.gpx:1:11: <rtept> 1: attribute lat=\"x\" is not a number");
  EXPECT_EQ(message("<gpx><rte><rtept lat=\"1\" lon=\"200\"/></rte></gpx>"),
            "bad.gpx:1:11: <rtept> 1: attribute lon=\"200\" must be in [-180, 180]");
  EXPECT_EQ(message("<!DOCTYPE gpx [<!ENTITY a \"aaaa\">]>\n<gpx/>"),
            "bad.gpx:1:1: a DOCTYPE (DTD) is not read in a route file: it is data, give the XML without one");
  EXPECT_EQ(message("<kml/>"),
            "bad.gpx:1:1: the root element <kml> is neither <gpx> (GPX) nor <route> (RTZ, IEC 61174)");
  EXPECT_EQ(message("<route><waypoints><waypoint/></waypoints></route>"),
            "bad.gpx:1:19: <waypoint> 1: missing its <position lat lon>");
}

}  // namespace
