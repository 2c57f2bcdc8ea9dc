// GPX and RTZ route files (route_file.hpp) through pugixml, as data.
#include "trackline/scenario/route_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <pugixml.hpp>
#include <string_view>
#include <system_error>

#include "trackline/core/error.hpp"
#include "trackline/scenario/reader_error.hpp"
#include "trackline/scenario/yaml_reader.hpp"

namespace trackline::io {

namespace route_parts {

/// One nautical mile [m]: RTZ gives radii in nautical miles.
constexpr double metres_per_nautical_mile = 1852.0;

/// Line and column (1-based, the column in bytes) of byte `offset` of `text`.
std::pair<int, int> line_column(const std::string& text, std::ptrdiff_t offset) {
  const std::size_t end = std::min(text.size(), static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)));
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < end; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, static_cast<int>(end - line_start) + 1};
}

/// An element's name without a namespace prefix ("gpx:rte" is "rte").
std::string_view local_name(const pugi::xml_node& node) {
  const std::string_view name = node.name();
  const std::size_t colon = name.find(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

class RouteReader {
 public:
  RouteReader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(std::ptrdiff_t offset, const std::string& problem) const {
    const auto [line, column] = line_column(text_, offset);
    throw ScenarioError(file_, line, column, "", problem);
  }
  /// At the node's '<' (pugixml's offset is that of its name or content, a little after it).
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& problem) const {
    std::ptrdiff_t offset = node.offset_debug();
    const std::ptrdiff_t name_at = offset;
    while (offset > 0 && static_cast<std::size_t>(offset) <= text_.size() &&
           text_[static_cast<std::size_t>(offset) - 1] != '<' && name_at - offset < 16)
      --offset;
    fail(offset > 0 && text_[static_cast<std::size_t>(offset) - 1] == '<' ? offset - 1 : name_at, problem);
  }

  /// The first child element of `node` named `name` (any prefix).
  static pugi::xml_node child(const pugi::xml_node& node, std::string_view name) {
    for (const pugi::xml_node& c : node.children())
      if (c.type() == pugi::node_element && local_name(c) == name) return c;
    return {};
  }

  /// Attribute `name` of `node` as a number in [low, high]; `what` names the element.
  double number(const pugi::xml_node& node, const char* name, double low, double high, const std::string& what,
                bool required = true) const {
    const pugi::xml_attribute attribute = node.attribute(name);
    if (!attribute) {
      if (!required) return std::nan("");
      fail(node, what + ": missing attribute '" + name + "'");
    }
    const std::string_view value = attribute.value();
    double parsed = 0.0;
    const char* end = value.data() + value.size();
    const char* begin = value.data() + (value.starts_with('+') ? 1 : 0);
    const auto [stop, ec] = std::from_chars(begin, end, parsed);
    if (ec != std::errc{} || stop != end || value.empty())
      fail(node, what + ": attribute " + name + "=\"" + detail::printable_text(value) + "\" is not a number");
    if (!(parsed >= low && parsed <= high))
      fail(node, what + ": attribute " + name + "=\"" + detail::printable_text(value) + "\" must be in [" +
                     format_number(low) + ", " + format_number(high) + "]");
    return parsed;
  }

  void add(RouteFile& route, const pugi::xml_node& point, const std::string& what, std::optional<double> radius) const {
    if (route.points.size() >= route_max_points)
      fail(point,
           what + ": more than " + std::to_string(route_max_points) + " points; a route file is limited to that many");
    route.points.push_back({number(point, "lat", -90.0, 90.0, what), number(point, "lon", -180.0, 180.0, what)});
    route.radius.push_back(radius);
  }

  RouteFile gpx(const pugi::xml_node& root) const {
    RouteFile route;
    route.format = "GPX";
    if (const pugi::xml_node rte = child(root, "rte")) {
      std::size_t n = 0;
      for (const pugi::xml_node& p : rte.children())
        if (p.type() == pugi::node_element && local_name(p) == "rtept")
          add(route, p, "<rtept> " + std::to_string(++n), std::nullopt);
      if (route.points.empty()) fail(rte, "<rte> has no <rtept> waypoints");
      return route;
    }
    const pugi::xml_node trk = child(root, "trk");
    if (!trk) fail(root, "<gpx> has neither a <rte> nor a <trk>: no route to follow");
    std::size_t n = 0;
    for (const pugi::xml_node& segment : trk.children())
      if (segment.type() == pugi::node_element && local_name(segment) == "trkseg")
        for (const pugi::xml_node& p : segment.children())
          if (p.type() == pugi::node_element && local_name(p) == "trkpt")
            add(route, p, "<trkpt> " + std::to_string(++n), std::nullopt);
    if (route.points.empty()) fail(trk, "<trk> has no <trkpt> points");
    return route;
  }

  RouteFile rtz(const pugi::xml_node& root) const {
    RouteFile route;
    route.format = "RTZ";
    const pugi::xml_node waypoints = child(root, "waypoints");
    if (!waypoints) fail(root, "<route> has no <waypoints>");
    // The largest radius a corner may ask for [NM]: beyond it the number is surely not a radius.
    constexpr double max_radius_nm = 1000.0;
    std::optional<double> default_radius;
    if (const pugi::xml_node d = child(waypoints, "defaultWaypoint"))
      if (const double r = number(d, "radius", 0.0, max_radius_nm, "<defaultWaypoint>", false); !std::isnan(r))
        default_radius = r * metres_per_nautical_mile;
    std::size_t n = 0;
    for (const pugi::xml_node& w : waypoints.children()) {
      if (w.type() != pugi::node_element || local_name(w) != "waypoint") continue;
      const std::string what = "<waypoint> " + std::to_string(++n);
      const pugi::xml_node position = child(w, "position");
      if (!position) fail(w, what + ": missing its <position lat lon>");
      const double r = number(w, "radius", 0.0, max_radius_nm, what, false);
      add(route, position, what + " <position>",
          std::isnan(r) ? default_radius : std::optional(r * metres_per_nautical_mile));
    }
    if (route.points.empty()) fail(waypoints, "<waypoints> has no <waypoint>");
    return route;
  }

 private:
  const std::string& text_;
  const std::string& file_;
};

}  // namespace route_parts

RouteFile parse_route(const std::string& text, const std::string& file) {
  const route_parts::RouteReader reader(text, file);
  pugi::xml_document document;
  // parse_doctype keeps a DOCTYPE as a node so that it can be refused: a route is data, and
  // a DTD is where entity definitions (and their expansion) would come from. pugixml expands
  // only the five predefined entities and character references in any case.
  const pugi::xml_parse_result parsed =
      document.load_buffer(text.data(), text.size(), pugi::parse_default | pugi::parse_doctype, pugi::encoding_utf8);
  if (!parsed) reader.fail(parsed.offset, std::string("malformed XML: ") + parsed.description());
  for (const pugi::xml_node& node : document.children())
    if (node.type() == pugi::node_doctype)
      reader.fail(node, "a DOCTYPE (DTD) is not read in a route file: it is data, give the XML without one");
  const pugi::xml_node root = document.document_element();
  if (route_parts::local_name(root) == "gpx") return reader.gpx(root);
  if (route_parts::local_name(root) == "route") return reader.rtz(root);
  reader.fail(root, "the root element <" + detail::printable_text(root.name()) +
                        "> is neither <gpx> (GPX) nor <route> (RTZ, IEC 61174)");
}

RouteFile load_route(const std::filesystem::path& file) {
  return parse_route(detail::read_text_file(file, "route", route_max_bytes), file.string());
}

}  // namespace trackline::io
