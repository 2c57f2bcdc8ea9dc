// GeoJSON and GPX of a run's track and route (geo_files.hpp).
#include "trackline/output/geo_files.hpp"

#include <array>
#include <charconv>
#include <optional>
#include <string_view>
#include <type_traits>

#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/geo/utc_time.hpp"

namespace trackline::io {

namespace {

/// `degrees` with 9 decimals (1e-9 deg is 0.1 mm of latitude): enough for 1 mm, in every
/// locale.
std::string degrees(double value) {
  std::array<char, 40> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed, 9).ptr;
  return std::string(text.data(), end);
}

/// `text` for XML character data and attribute values.
std::string xml_escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// `text` as a JSON string.
std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20) {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\u00";
      out += hex[byte >> 4];
      out += hex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out + '"';
}

/// "[lon, lat]" of north, east [m] (RFC 7946 section 3.1.1: longitude first).
std::string position(const geo::LocalFrame& frame, double north, double east) {
  const geo::Geodetic p = frame.to_geodetic(north, east);
  return "[" + degrees(p.longitude_deg) + ", " + degrees(p.latitude_deg) + "]";
}

/// `lat="..." lon="..."` of north, east [m].
std::string attributes(const geo::LocalFrame& frame, double north, double east) {
  const geo::Geodetic p = frame.to_geodetic(north, east);
  return "lat=\"" + degrees(p.latitude_deg) + "\" lon=\"" + degrees(p.longitude_deg) + "\"";
}

}  // namespace

std::vector<std::array<double, 2>> route_waypoints(const PathParams& path) {
  std::vector<std::array<double, 2>> points;
  path.visit_type([&]<class P>(std::type_identity<P>) {
    for_each_field(path.of<P>(), [&](const auto& field, const auto& owner) {
      using Field = std::remove_cvref_t<decltype(field)>;
      if constexpr (trackline::detail::is_a<Field, CoordinatesField>)
        if constexpr (Field::is_list)
          if (points.empty()) points = field.get(owner);
    });
  });
  return points;
}

std::string geojson_text(const geo::LocalFrame& frame, const std::string& name,
                         std::span<const std::array<double, 2>> route, std::span<const NamedGeoTrack> tracks) {
  std::string out = "{\"type\": \"FeatureCollection\", \"name\": " + json_string(name) + ", \"features\": [";
  bool first_feature = true;
  const auto feature = [&](std::string_view kind, const std::string& feature_name, const auto& points) {
    out += first_feature ? "\n" : ",\n";
    first_feature = false;
    out += "{\"type\": \"Feature\", \"properties\": {\"kind\": \"" + std::string(kind) +
           "\", \"name\": " + json_string(feature_name) +
           "}, \"geometry\": {\"type\": \"LineString\", \"coordinates\": [";
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& p = points[i];
      // A track's point is t, x, y; a route's x, y.
      const std::size_t x = p.size() == 3 ? 1 : 0;
      out += (i == 0 ? "\n" : ",\n") + position(frame, p[x], p[x + 1]);
    }
    out += "]}}";
  };
  if (!route.empty()) feature("route", "route", route);
  for (const NamedGeoTrack& track : tracks) feature("track", track.name, track.track->points());
  return out + "\n]}\n";
}

std::string gpx_text(const geo::LocalFrame& frame, const std::string& name, std::int64_t epoch_seconds,
                     std::span<const std::array<double, 2>> route, std::span<const NamedGeoTrack> tracks) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<gpx version=\"1.1\" creator=\"trackline\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n"
      "  <metadata><name>" +
      xml_escaped(name) + "</name><time>" + geo::format_utc(epoch_seconds, 0.0) + "</time></metadata>\n";
  if (!route.empty()) {
    out += "  <rte>\n    <name>route</name>\n";
    for (const auto& p : route) out += "    <rtept " + attributes(frame, p[0], p[1]) + "/>\n";
    out += "  </rte>\n";
  }
  for (const NamedGeoTrack& track : tracks) {
    out += "  <trk>\n    <name>" + xml_escaped(track.name) + "</name>\n    <trkseg>\n";
    for (const auto& p : track.track->points())
      out += "      <trkpt " + attributes(frame, p[1], p[2]) + "><time>" + geo::format_utc(epoch_seconds, p[0]) +
             "</time></trkpt>\n";
    out += "    </trkseg>\n  </trk>\n";
  }
  return out + "</gpx>\n";
}

std::size_t geo_track_rows(const Scenario& scenario) noexcept {
  return static_cast<std::size_t>(scenario.simulation.steps() / scenario.record_every()) + 2;
}

bool add_geo_files(OutputBatch& batch, const std::filesystem::path& dir, const std::string& stem,
                   const Scenario& scenario, std::span<const NamedGeoTrack> tracks) {
  const GeoReference& geo = scenario.path.geo;
  if (!geo.located()) return false;
  const geo::LocalFrame frame(geo::Geodetic{geo.origin[0], geo.origin[1]});
  // Validated when the scenario was read (output.epoch); a hand-built one is checked here.
  const std::optional<std::int64_t> epoch = geo::parse_utc(scenario.output.epoch);
  if (!epoch)
    throw ParameterError("output.epoch",
                         "output.epoch = \"" + scenario.output.epoch + "\" must be a UTC time YYYY-MM-DDTHH:MM:SSZ");
  const std::vector<std::array<double, 2>> route = route_waypoints(scenario.path);
  batch.write(dir / (stem + ".geojson"), geojson_text(frame, scenario.name, route, tracks));
  batch.write(dir / (stem + ".gpx"), gpx_text(frame, scenario.name, *epoch, route, tracks));
  return true;
}

}  // namespace trackline::io
