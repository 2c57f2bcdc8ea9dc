// GeoJSON and GPX of a run's track and route (geo_files.hpp): the GPX through pugixml, the
// GeoJSON's strings through nlohmann (its coordinates are written here, 9 decimals each).
#include "trackline/output/geo_files.hpp"

#include <array>
#include <charconv>
#include <optional>
#include <pugixml.hpp>
#include <string_view>
#include <type_traits>
#include <utility>

#include "trackline/core/error.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/geo/utc_time.hpp"
#include "trackline/output/json.hpp"

namespace trackline::io {

namespace {

/// `degrees` with 9 decimals (1e-9 deg is 0.1 mm of latitude): enough for 1 mm, in every
/// locale.
std::string degrees(double value) {
  std::array<char, 40> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed, 9).ptr;
  return std::string(text.data(), end);
}

/// `text` as a JSON string (nlohmann's escaping: the project's one JSON writer, output/json.hpp).
std::string json_string(const std::string& text) {
  return Json(text).dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// A pugixml writer that appends the document to a string.
struct StringWriter final : pugi::xml_writer {
  std::string text;
  void write(const void* data, std::size_t size) override { text.append(static_cast<const char*>(data), size); }
};

/// "[lon, lat]" of north, east [m] (RFC 7946 section 3.1.1: longitude first).
std::string position(const geo::LocalFrame& frame, double north, double east) {
  const geo::Geodetic p = frame.to_geodetic(north, east);
  return "[" + degrees(p.longitude_deg) + ", " + degrees(p.latitude_deg) + "]";
}

/// The lat and lon attributes of north, east [m] on `node` (a <rtept> or <trkpt>).
void locate(pugi::xml_node node, const geo::LocalFrame& frame, double north, double east) {
  const geo::Geodetic p = frame.to_geodetic(north, east);
  node.append_attribute("lat") = degrees(p.latitude_deg).c_str();
  node.append_attribute("lon") = degrees(p.longitude_deg).c_str();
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
  // Built as a pugixml document, which escapes the names' markup characters, and saved
  // indented by two spaces.
  pugi::xml_document document;
  pugi::xml_node declaration = document.append_child(pugi::node_declaration);
  declaration.append_attribute("version") = "1.0";
  declaration.append_attribute("encoding") = "UTF-8";
  pugi::xml_node gpx = document.append_child("gpx");
  gpx.append_attribute("version") = "1.1";
  gpx.append_attribute("creator") = "trackline";
  gpx.append_attribute("xmlns") = "http://www.topografix.com/GPX/1/1";
  pugi::xml_node metadata = gpx.append_child("metadata");
  metadata.append_child("name").text() = name.c_str();
  metadata.append_child("time").text() = geo::format_utc(epoch_seconds, 0.0).c_str();
  if (!route.empty()) {
    pugi::xml_node rte = gpx.append_child("rte");
    rte.append_child("name").text() = "route";
    for (const auto& p : route) locate(rte.append_child("rtept"), frame, p[0], p[1]);
  }
  for (const NamedGeoTrack& track : tracks) {
    pugi::xml_node trk = gpx.append_child("trk");
    trk.append_child("name").text() = track.name.c_str();
    pugi::xml_node segment = trk.append_child("trkseg");
    for (const auto& p : track.track->points()) {
      pugi::xml_node point = segment.append_child("trkpt");
      locate(point, frame, p[1], p[2]);
      point.append_child("time").text() = geo::format_utc(epoch_seconds, p[0]).c_str();
    }
  }
  StringWriter out;
  document.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
  return std::move(out.text);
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
