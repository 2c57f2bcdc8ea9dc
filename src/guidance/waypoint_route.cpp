#include "trackline/guidance/waypoint_route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

using Point = std::array<double, 2>;

/// A turn within this of pi [rad] is a reversal, which no fillet can round (its tangent
/// length rho tan(|delta| / 2) is unbounded).
constexpr double reversal_tolerance = 1e-9;
/// A turn of at most this [rad] is no turn: the corner gets no arc.
constexpr double collinear_tolerance = 1e-12;

std::string point_name(std::string_view where, std::size_t i) {
  return std::string(where) + ".points[" + std::to_string(i) + "]";
}

std::string point_text(const Point& p) { return "(" + format_number(p[0]) + ", " + format_number(p[1]) + ")"; }

double leg_length(const Point& p, const Point& q) { return math::hypot(q[0] - p[0], q[1] - p[1]); }

/// The turn delta_i [rad] at inner point i, in [-pi, pi], positive to starboard (the tangent
/// angle increasing): the angle from leg i-1 to leg i.
double turn_angle(const std::vector<Point>& p, std::size_t i) {
  const double ax = p[i][0] - p[i - 1][0];
  const double ay = p[i][1] - p[i - 1][1];
  const double bx = p[i + 1][0] - p[i][0];
  const double by = p[i + 1][1] - p[i][1];
  return math::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

bool is_reversal(double delta) { return std::numbers::pi - std::abs(delta) <= reversal_tolerance; }

/// t_i = rho tan(|delta_i| / 2) [m]; 0 for a corner with no turn.
double tangent_length(double rho, double delta) {
  return std::abs(delta) <= collinear_tolerance ? 0.0 : rho * math::tan(0.5 * std::abs(delta));
}

}  // namespace

void WaypointRoutePath::validate(const char* where) const {
  const std::string base(where);
  const std::size_t n = points.size();
  if (n < 2)
    throw ParameterError(base + ".points",
                         base + ".points has " + std::to_string(n) + " point" + (n == 1 ? "" : "s") +
                             ": a route needs at least 2");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(points[i][0]) || !std::isfinite(points[i][1])) {
      const std::string name = point_name(base, i);
      throw ParameterError(name, name + " = " + point_text(points[i]) + " must be finite");
    }
    if (i > 0 && points[i] == points[i - 1]) {
      const std::string name = point_name(base, i);
      throw ParameterError(name, name + " = " + point_text(points[i]) + " repeats " + point_name(base, i - 1) +
                                     ": a leg needs two distinct points");
    }
  }
  check_fields(*this, where);
  if (turn_radius == 0.0) {
    // Every leg, the last too when there is a switch before it: the vessel reaches the last
    // leg up to R_s before its start, so an R_s not shorter than the last leg puts it past the
    // end normal at once and the route "ended" short of the last waypoint.
    for (std::size_t k = 0; k + 1 < n && n > 2; ++k) {
      const double length = leg_length(points[k], points[k + 1]);
      if (!(switch_radius < length))
        throw ParameterError(base + ".switch_radius",
                             base + ".switch_radius = " + format_number(switch_radius) + " must be < the length " +
                                 format_number(length) + " of leg " + std::to_string(k) + " (" + point_name(base, k) +
                                 " to " + point_name(base, k + 1) + ")" +
                                 (k + 2 < n ? ", which the route leaves"
                                            : ", the last: the vessel reaches it up to switch_radius before its start, "
                                              "and the route ends when it passes the normal through its end"));
    }
    return;
  }
  // A subnormal radius fits every leg but its curvature 1/rho is infinite.
  if (!std::isfinite(1.0 / turn_radius))
    throw_parameter_error(base + ".turn_radius", turn_radius,
                          "must be 0 or large enough that the fillets' curvature 1/rho is finite");
  double t_start = 0.0;  // tangent length at the start of leg k (0 at points[0])
  for (std::size_t k = 0; k + 1 < n; ++k) {
    double t_end = 0.0;  // ... and at its end (0 at the last point)
    if (k + 2 < n) {
      const double delta = turn_angle(points, k + 1);
      if (is_reversal(delta)) {
        const std::string name = point_name(base, k + 1);
        throw ParameterError(name, name + " = " + point_text(points[k + 1]) +
                                       " turns the route by 180 degrees, which no fillet of " + base +
                                       ".turn_radius can round");
      }
      t_end = tangent_length(turn_radius, delta);
    }
    const double length = leg_length(points[k], points[k + 1]);
    if (t_start + t_end > length)
      throw ParameterError(base + ".turn_radius",
                           base + ".turn_radius = " + format_number(turn_radius) + " needs tangent lengths " +
                               format_number(t_start) + " at " + point_name(base, k) + " and " + format_number(t_end) +
                               " at " + point_name(base, k + 1) + ", together more than the length " +
                               format_number(length) + " of the leg between them");
    t_start = t_end;
  }
}

WaypointRoute::WaypointRoute(const Validated<WaypointRoutePath>& path) : path_(*path) {
  const std::vector<Point>& p = path_.points;
  const std::size_t n = p.size();
  const bool fillets = path_.turn_radius > 0.0;
  const double rho = path_.turn_radius;

  // The legs' tangents as StraightLine has them: std::cos and std::sin of the atan2 angle.
  std::vector<double> tangent(n - 1);
  std::vector<double> cos_t(n - 1);
  std::vector<double> sin_t(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    tangent[k] = math::atan2(p[k + 1][1] - p[k][1], p[k + 1][0] - p[k][0]);
    const math::SineCosine t = math::sincos(tangent[k]);
    cos_t[k] = t.cos;
    sin_t[k] = t.sin;
  }
  // Turns and tangent lengths at the inner corners (0 at the ends and without fillets).
  std::vector<double> turn(n, 0.0);
  std::vector<double> t(n, 0.0);
  if (fillets)
    for (std::size_t i = 1; i + 1 < n; ++i) {
      turn[i] = turn_angle(p, i);
      t[i] = tangent_length(rho, turn[i]);
    }

  segments_.reserve(2 * n - 3);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Point start = t[k] > 0.0 ? Point{p[k][0] + t[k] * cos_t[k], p[k][1] + t[k] * sin_t[k]} : p[k];
    const Point end =
        t[k + 1] > 0.0 ? Point{p[k + 1][0] - t[k + 1] * cos_t[k], p[k + 1][1] - t[k + 1] * sin_t[k]} : p[k + 1];
    if (t[k] > 0.0) {
      // The fillet at corner k: tangent to leg k-1 at the end of its line, to leg k at start.
      const RouteSegment& before = segments_.back();
      const double d = turn[k] > 0.0 ? 1.0 : -1.0;
      RouteSegment arc;
      arc.kind = RouteSegment::Kind::arc;
      arc.start = before.end;
      arc.end = start;
      arc.tangent = tangent[k - 1];
      arc.cos_tangent = cos_t[k - 1];
      arc.sin_tangent = sin_t[k - 1];
      arc.radius = rho;
      arc.direction = d;
      arc.curvature = d / rho;
      // The centre lies rho to the turn's side of the start: d times the starboard normal
      // (-sin chi_p, cos chi_p) of leg k-1.
      arc.center = {arc.start[0] - d * rho * sin_t[k - 1], arc.start[1] + d * rho * cos_t[k - 1]};
      // The radial from the centre to the start, (d sin chi_p, -d cos chi_p): phi_0.
      arc.start_angle = math::atan2(-d * cos_t[k - 1], d * sin_t[k - 1]);
      arc.sweep = std::abs(turn[k]);
      arc.length = rho * arc.sweep;
      arc.switch_at = arc.sweep;
      segments_.push_back(arc);
    }
    RouteSegment line;
    line.kind = RouteSegment::Kind::line;
    line.start = start;
    line.end = end;
    line.tangent = tangent[k];
    line.cos_tangent = cos_t[k];
    line.sin_tangent = sin_t[k];
    // The length as frame() measures x_e, so that x_e at the end point is exactly the length.
    line.length = (end[0] - start[0]) * cos_t[k] + (end[1] - start[1]) * sin_t[k];
    line.switch_at = fillets ? line.length : line.length - path_.switch_radius;
    segments_.push_back(line);
  }
  // The corners' spans (M87): the arc at corner i and line i after it have the side of turn i.
  std::size_t leg = 0;
  for (RouteSegment& s : segments_) {
    if (s.kind == RouteSegment::Kind::arc) {
      s.corner_side = s.direction;
      continue;
    }
    if (leg > 0) {
      const double delta = turn_angle(p, leg);
      s.corner_side = delta > 0.0 ? 1.0 : delta < 0.0 ? -1.0 : 0.0;
    }
    ++leg;
  }
  active_kernel_ = kernel_of(0);
}

FarthestCoordinate WaypointRoute::farthest_coordinate(const WaypointRoutePath& path) {
  FarthestCoordinate farthest;
  for (std::size_t i = 0; i < path.points.size(); ++i)
    for (const double c : path.points[i]) farthest.consider("points[" + std::to_string(i) + "]", c);
  return farthest;
}

namespace {

/// The largest angle [rad] between neighbouring points of a drawn fillet arc (2 degrees): a
/// 90-degree corner becomes 45 chords, which look round at any size the figure is drawn.
constexpr double arc_sample_angle = 2.0 * std::numbers::pi / 180.0;

/// The path a waypoint route is followed on, as one polyline: the segments WaypointRoute
/// builds (the library's geometry, so the figure shows what the runner followed), lines by
/// their end points and each fillet arc sampled every arc_sample_angle or closer. Without
/// fillets the segments' end points are the waypoints, so this is the polyline through them.
/// Above max_drawn_arc_points chords in all (thousands of fillets), the chord angle is
/// widened so that the arcs share that budget: the figure's size stays bounded.
Polyline route_polyline(const WaypointRoute& route) {
  const auto chords_of = [](const RouteSegment& segment, double angle) {
    return std::max(1, static_cast<int>(std::ceil(segment.sweep / angle - 1e-9)));
  };
  double angle = arc_sample_angle;
  std::size_t total = 0;
  for (std::size_t i = 0; i < route.segment_count(); ++i)
    if (route.segment(i).kind == RouteSegment::Kind::arc) total += static_cast<std::size_t>(chords_of(route.segment(i), angle));
  if (total > max_drawn_arc_points) angle *= static_cast<double>(total) / static_cast<double>(max_drawn_arc_points);
  Polyline points{route.segment(0).start};
  for (std::size_t i = 0; i < route.segment_count(); ++i) {
    const RouteSegment& segment = route.segment(i);
    if (segment.kind == RouteSegment::Kind::arc) {
      // The radial's angle is phi_0 + d sigma at the swept angle sigma (M27); the end point
      // is the segment's own, so that the arc meets the next line exactly. A sweep within
      // round-off of a multiple of 2 degrees (a right-angle corner) gets no extra chord.
      const int chords = chords_of(segment, angle);
      for (int k = 1; k < chords; ++k) {
        const double phi = segment.start_angle + segment.direction * segment.sweep * k / chords;
        points.push_back({segment.center[0] + segment.radius * math::sincos(phi).cos,
                          segment.center[1] + segment.radius * math::sincos(phi).sin});
      }
    }
    points.push_back(segment.end);
  }
  return points;
}

/// The route's last line beyond the last waypoint, where WaypointRoute goes on along its
/// bearing and the vessel keeps following it: from the last waypoint to the farthest the
/// tracks got along it (x_e on the last segment), with the span_margin of the tracks' box
/// projected onto it, as a line's sketch spans its tracks. Empty unless a track passed the
/// normal through the last waypoint.
Polyline last_leg_continued(const WaypointRoute& route, const TrackReach& tracks) {
  const std::size_t last_index = route.segment_count() - 1;
  const RouteSegment& last = route.segment(last_index);
  const auto span = projected_span(last.start, last.cos_tangent, last.sin_tangent, tracks.plane);
  if (!span || tracks.last_segment != static_cast<std::int64_t>(last_index) || !(tracks.last_along_track > last.length))
    return {};
  const double to = tracks.last_along_track + span_margin(*span);
  return {last.end, {last.start[0] + to * last.cos_tangent, last.start[1] + to * last.sin_tangent}};
}

}  // namespace

PathSketch WaypointRoute::sketch(const WaypointRoutePath& params, const TrackReach& tracks) {
  const WaypointRoute route(params);
  PathSketch sketch;
  sketch.lines.push_back(route_polyline(route));
  sketch.continued = last_leg_continued(route, tracks);
  sketch.waypoints = params.points;
  sketch.title = "waypoint route";
  if (params.turn_radius > 0.0) {
    std::size_t arcs = 0;
    for (std::size_t i = 0; i < route.segment_count(); ++i) arcs += route.is_arc(i) ? 1 : 0;
    sketch.title += " with " + std::to_string(arcs) + " fillet arc" + (arcs == 1 ? "" : "s") + ", turn radius " +
                    format_number(params.turn_radius) + " m";
  } else if (params.switch_radius > 0.0) {
    // The switch radius is unused with fillets (the arcs end where the legs are left), so its
    // circles are drawn only without them, and only up to max_drawn_switch_circles: beyond,
    // 181 points each would make the script hundreds of MB; the legend says so.
    const std::size_t circles = params.points.size() - std::min<std::size_t>(params.points.size(), 2);
    if (circles > max_drawn_switch_circles)
      sketch.title += ", switch radius " + format_number(params.switch_radius) + " m (" + std::to_string(circles) +
                      " switch circles not drawn: more than " + std::to_string(max_drawn_switch_circles) + ")";
    else
      for (std::size_t i = 1; i + 1 < params.points.size(); ++i)
        sketch.circles.push_back(circle_points(params.points[i], params.switch_radius));
    sketch.circles_title = "switch circles, R_s = " + format_number(params.switch_radius) + " m";
  }
  return sketch;
}

std::size_t WaypointRoute::sketch_points(const WaypointRoutePath& path) noexcept {
  const std::size_t n = path.points.size();
  std::size_t points = 2 * n;  // the waypoints, and the polyline's segment ends
  if (path.turn_radius > 0.0)
    points += n + std::min(max_drawn_arc_points + n, n * circle_sketch_points);  // a line and an arc a corner
  else if (path.switch_radius > 0.0 && n <= max_drawn_switch_circles + 2)
    points += n * circle_sketch_points;
  return points;
}

}  // namespace trackline
