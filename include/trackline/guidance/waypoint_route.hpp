#pragma once
/// @file
/// A route through waypoints: straight legs, switched near each waypoint or joined by circular
/// fillets, and the path frame of a vessel relative to its active segment (model.md M24-M27
/// (path frames)). A SwitchingPath (guidance/path.hpp): the runner advances it from segment to
/// segment at the zero crossings of its switching function.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "trackline/core/fields.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/arc_frame.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/path_sketch.hpp"

namespace trackline {

/// Parameters of a route through the waypoints p_0 ... p_{n-1}, legs k from p_k to p_{k+1}
/// of length d_k [m]; the last leg goes on beyond p_{n-1} along its bearing.
struct WaypointRoutePath {
  /// The waypoints (north, east) [m]: at least 2, finite, no two equal in a row.
  std::vector<std::array<double, 2>> points;
  /// R_s [m], finite and >= 0: without fillets, leg k is left when the vessel is within R_s
  /// of the normal through p_{k+1}, i.e. d_k - x_e <= R_s (0: on the normal itself). Must
  /// be < d_k of every leg when there are 3 points or more (the last leg too: the vessel
  /// reaches it up to R_s before its start, and the route ends at its end's normal). Unused
  /// with fillets.
  double switch_radius = 0.0;
  /// rho [m], finite and >= 0 (and 1/rho finite): 0 = no fillets; > 0 joins the legs at each inner corner i by
  /// a circular arc of radius rho tangent to both, with tangent length
  /// t_i = rho tan(|delta_i| / 2) [m] (delta_i the turn at p_i). The tangent lengths at the
  /// two ends of a leg (0 at p_0 and p_{n-1}) must sum to at most its length, and no corner
  /// may turn by 180 degrees.
  double turn_radius = 0.0;

  /// Throws `ParameterError` naming `where`.points (fewer than 2), `where`.points[i] (not
  /// finite, equal to point i-1, or a 180-degree turn with fillets), `where`.switch_radius
  /// (not finite, < 0, or not shorter than a leg; the message names the leg) or
  /// `where`.turn_radius (not finite, < 0, 1/rho not finite, or the fillets at the ends of a
  /// leg overlap; the message names the corners).
  void validate(const char* where = "path") const;
};

/// WaypointRoutePath's fields (core/fields.hpp); `points` is a list of pairs that validate()
/// checks by hand.
[[nodiscard]] constexpr auto fields(std::type_identity<WaypointRoutePath>) noexcept {
  return std::tuple{
      coordinates<&WaypointRoutePath::points>(
          {.doc = "the waypoints [north, east] of `type: waypoints`, at least 2, no two equal in a row",
           .source = "model.md M26"},
          "m"),
      number<&WaypointRoutePath::switch_radius>({.unit = "m",
                                                 .range = Range::nonnegative(),
                                                 .doc = "switch legs within this distance of the waypoint's normal",
                                                 .source = "library",
                                                 .extra_rule = "; < every leg, without fillets"}),
      number<&WaypointRoutePath::turn_radius>({.unit = "m",
                                               .range = Range::nonnegative(),
                                               .doc = "radius of the fillet arcs at the corners, 0 for none",
                                               .source = "library",
                                               .extra_rule = "; fillets of a leg must fit on it, 1/ρ finite"}),
  };
}

/// One segment of a route: a line or a circular arc, with what its frame needs.
struct RouteSegment {
  enum class Kind : std::uint8_t { line, arc };
  Kind kind = Kind::line;
  std::array<double, 2> start{};  ///< first point (north, east) [m]
  /// Last point [m]: where the segment is left (for the last line, the last waypoint; the
  /// line goes on beyond it).
  std::array<double, 2> end{};
  /// Line: its tangent angle chi_p = atan2(q_y - p_y, q_x - p_x) of the leg from p to q
  /// [rad]. Arc: the tangent angle at its start (that of the leg before it) [rad].
  double tangent = 0.0;
  double cos_tangent = 1.0;  ///< cos(tangent), math::sincos [-] (for an arc, of its start tangent)
  double sin_tangent = 0.0;  ///< sin(tangent), math::sincos [-] (for an arc, of its start tangent)
  /// Line: (end - start) . (cos chi_p, sin chi_p) [m], its length. Arc: R * sweep [m].
  double length = 0.0;
  std::array<double, 2> center{};  ///< arc: centre c (north, east) [m]
  double radius = 0.0;             ///< arc: R [m]
  double direction = 0.0;          ///< arc: d = +1 turning to starboard, -1 to port
  double curvature = 0.0;          ///< kappa [1/m]: arc d / R, line 0
  double start_angle = 0.0;        ///< arc: phi_0 [rad], direction of the radial from c to start
  double sweep = 0.0;              ///< arc: the angle it turns through, |delta| [rad], in (0, pi)
  /// Where the segment is left: the value of x_e [m] (line) or of the swept angle [rad]
  /// (arc) at which the switching function is 0.
  double switch_at = 0.0;
  /// The side of the turn of the corner whose span the segment is in (M87: a corner's fillet
  /// arc and the leg after it): +1 to starboard, -1 to port, 0 for none (the first leg, a
  /// leg after a corner in line).
  double corner_side = 0.0;
};

/// The path frame of a line from `start` (north, east) [m] with tangent angle chi_p [rad]
/// (its cosine and sine given) (M26): generic over the scalar (core/lanes.hpp).
template <class T>
[[nodiscard, gnu::always_inline]] inline BasicPathFrame<T> line_segment_frame(const std::array<T, 2>& start,
                                                                              const T& tangent, const T& cos_tangent,
                                                                              const T& sin_tangent,
                                                                              const BasicPose<T>& pose) noexcept {
  const T dx = pose.x - start[0];
  const T dy = pose.y - start[1];
  return BasicPathFrame<T>{-dx * sin_tangent + dy * cos_tangent,
                           dx * cos_tangent + dy * sin_tangent,
                           tangent,
                           0.0,
                           cos_tangent,
                           sin_tangent};
}

/// A fillet arc's swept angle sigma = d (phi - phi_0) [rad] at radial angle phi [rad], taken
/// within pi of the arc's middle sweep / 2 (M27): generic over the scalar.
template <class T>
[[nodiscard, gnu::always_inline]] inline T swept_angle_of(const T& direction, const T& start_angle, const T& sweep,
                                                          T phi) noexcept {
  using std::remainder;  // and trackline's for lanes, by argument-dependent lookup
  const T half = 0.5 * sweep;
  return half + remainder(direction * (phi - start_angle) - half, T(2.0 * std::numbers::pi));
}

/// The active segment of a WaypointRoute as the batch engine's lanes hold it (core/lanes.hpp,
/// sim/batch.hpp): its per-stage numbers, each lane its case's active segment (a lane's switch
/// is taken in double and the lane repacked). A lane on a line computes line_segment_frame, a
/// lane on an arc arc_frame: both, and a select, only where the lanes differ.
template <class T>
class WaypointRouteKernel {
 public:
  /// The lane form, filled by pack_lane (core/lanes.hpp).
  WaypointRouteKernel() = default;
  /// The double form of segment `s`, the route's last when `last` (it never switches).
  WaypointRouteKernel(const RouteSegment& s, bool last) noexcept requires std::is_same_v<T, double>
      : arc_(s.kind == RouteSegment::Kind::arc ? 1.0 : 0.0),
        start_(s.start),
        tangent_(s.tangent),
        cos_tangent_(s.cos_tangent),
        sin_tangent_(s.sin_tangent),
        center_(s.center),
        radius_(s.radius),
        direction_(s.direction),
        curvature_(s.curvature),
        start_angle_(s.start_angle),
        sweep_(s.sweep),
        switch_at_(s.switch_at),
        last_(last ? 1.0 : 0.0) {}

  /// The path frame of `pose` relative to the segment (WaypointRoute's class comment).
  [[nodiscard, gnu::always_inline]] BasicPathFrame<T> frame(const BasicPose<T>& pose) const noexcept {
    const auto on_arc = arc_ != 0.0;
    if (!any(on_arc)) return line_segment_frame(start_, tangent_, cos_tangent_, sin_tangent_, pose);
    const BasicPathFrame<T> arc = arc_frame(center_, radius_, direction_, curvature_, pose, [this](T phi) noexcept {
      return radius_ * swept_angle_of(direction_, start_angle_, sweep_, phi);
    });
    if (all(on_arc)) return arc;
    const BasicPathFrame<T> line = line_segment_frame(start_, tangent_, cos_tangent_, sin_tangent_, pose);
    return BasicPathFrame<T>{
        select(on_arc, arc.cross_track, line.cross_track), select(on_arc, arc.along_track, line.along_track),
        select(on_arc, arc.tangent, line.tangent),         select(on_arc, arc.curvature, line.curvature),
        select(on_arc, arc.cos_tangent, line.cos_tangent), select(on_arc, arc.sin_tangent, line.sin_tangent)};
  }

  /// >= 0 once the segment is to be left (WaypointRoute's class comment): x_e - switch_at on a
  /// line, sigma - switch_at on an arc, -1 on the last segment.
  [[nodiscard, gnu::always_inline]] T switching_function(const BasicPose<T>& pose) const noexcept {
    T value = (pose.x - start_[0]) * cos_tangent_ + (pose.y - start_[1]) * sin_tangent_ - switch_at_;
    const auto on_arc = arc_ != 0.0;
    if (any(on_arc)) {
      const T dx = pose.x - center_[0];
      const T dy = pose.y - center_[1];
      // At the exact centre phi = 0, as the frame takes it.
      const T phi = select(dx == 0.0 && dy == 0.0, T(0.0), math::atan2(dy, dx));
      value = select(on_arc, swept_angle_of(direction_, start_angle_, sweep_, phi) - switch_at_, value);
    }
    return select(last_ != 0.0, T(-1.0), value);
  }

 protected:
  T arc_ = 0.0;                ///< 1 on a fillet arc, 0 on a line
  std::array<T, 2> start_{};   ///< RouteSegment::start [m]
  T tangent_ = 0.0;            ///< RouteSegment::tangent [rad]
  T cos_tangent_ = 1.0;        ///< [-]
  T sin_tangent_ = 0.0;        ///< [-]
  std::array<T, 2> center_{};  ///< arc: RouteSegment::center [m]
  T radius_ = 0.0;             ///< arc: R [m]
  T direction_ = 0.0;          ///< arc: d [-]
  T curvature_ = 0.0;          ///< kappa [1/m]
  T start_angle_ = 0.0;        ///< arc: phi_0 [rad]
  T sweep_ = 0.0;              ///< arc: |delta| [rad]
  T switch_at_ = 0.0;          ///< RouteSegment::switch_at [m or rad]
  T last_ = 1.0;               ///< 1 on the route's last segment (it never switches), else 0

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{
      &WaypointRouteKernel::arc_,         &WaypointRouteKernel::start_,       &WaypointRouteKernel::tangent_,
      &WaypointRouteKernel::cos_tangent_, &WaypointRouteKernel::sin_tangent_, &WaypointRouteKernel::center_,
      &WaypointRouteKernel::radius_,      &WaypointRouteKernel::direction_,   &WaypointRouteKernel::curvature_,
      &WaypointRouteKernel::start_angle_, &WaypointRouteKernel::sweep_,       &WaypointRouteKernel::switch_at_,
      &WaypointRouteKernel::last_};
};

/// A route through waypoints (WaypointRoutePath) as segments built at construction: line 0,
/// [arc 1], line 1, [arc 2], ..., line n-2 (arcs only with fillets, and none at a corner
/// with no turn). One segment is active; frame() is its path frame and along_track is
/// measured along it from its start (model.md M26-M28, path frames):
///
/// Line from its start s with tangent chi_p:
///   x_e = (x - s_x) cos chi_p + (y - s_y) sin chi_p [m],
///   y_e = -(x - s_x) sin chi_p + (y - s_y) cos chi_p [m] (positive to starboard),
///   tangent chi_p [rad], curvature 0.
/// Arc with centre c, radius R, direction d, phi = atan2(y - c_y, x - c_x), rho = |(x, y) - c|:
///   y_e = d (R - rho) [m], tangent chi_p = phi + d pi/2 [rad] (in (-pi, pi] + d pi/2: it may
///   differ by 2 pi from the lines' atan2 angles), curvature kappa = d / R [1/m],
///   cos chi_p = -d sin phi, sin chi_p = d cos phi (from the radial unit vector; arc_frame,
///   guidance/arc_frame.hpp, shared with CirclePath),
///   x_e = R sigma [m] with the swept angle sigma = d (phi - phi_0) [rad] taken within pi of
///   the arc's middle (continuous on and near the arc; it jumps only on the far side of
///   the circle). At rho = 0 the frame takes phi = 0 and the radial unit vector (1, 0).
///
/// Switching function (continuous along a trajectory near the switch):
///   no fillets, leg k but the last: x_e - (d_k - R_s) [m];
///   fillets: line x_e - length [m], arc sigma - sweep [rad];
///   last segment: -1 (never switches).
/// frame(), switching_function(), end_function() and advance() are noexcept and
/// allocation-free; construction allocates the segments.
class WaypointRoute {
 public:
  using Params = WaypointRoutePath;
  /// The scenario's `path.type` (the path registry, guidance/path_params.hpp).
  static constexpr std::string_view name = "waypoints";
  /// Its end (M39): past the normal through the last waypoint, on the last segment (guidance/path.hpp).
  using EndClock = LastSegmentEndClock<WaypointRoute>;
  /// Its active segment's per-stage part over another scalar: the batch engine's lanes
  /// (sim/batch.hpp), packed from active_kernel().
  template <class S>
  using Kernel = WaypointRouteKernel<S>;

  /// Throws `ParameterError` naming "path".field unless `path` is valid.
  explicit WaypointRoute(const WaypointRoutePath& path) : WaypointRoute(Validated<WaypointRoutePath>(path, "path")) {}
  /// From parameters already checked (a validated scenario's `path`): no check.
  explicit WaypointRoute(const Validated<WaypointRoutePath>& path);

  /// The path frame of `pose` relative to the active segment (see the class comment). Always
  /// inlined: it runs in every RK4 stage, and a call returns the frame through memory.
  [[nodiscard, gnu::always_inline]] PathFrame frame(const Pose& pose) const noexcept {
    return active_kernel_.frame(pose);
  }

  /// The path frame of `pose` relative to segment `i` (< segment_count()), active or not.
  [[nodiscard]] PathFrame frame_of(std::size_t i, const Pose& pose) const noexcept { return kernel_of(i).frame(pose); }

  /// >= 0 once the active segment is to be left (see the class comment); -1 on the last.
  [[nodiscard]] double switching_function(const Pose& pose) const noexcept {
    return active_kernel_.switching_function(pose);
  }

  /// Makes the next segment active (the last stays active).
  void advance() noexcept {
    if (active_ + 1 < segments_.size()) ++active_;
    active_kernel_ = kernel_of(active_);
  }

  /// Makes the first segment active again.
  void reset() noexcept {
    active_ = 0;
    active_kernel_ = kernel_of(0);
  }

  /// x_e on the last line minus its length [m], whichever segment is active: >= 0 once the
  /// vessel has passed the normal through the last waypoint.
  [[nodiscard]] double end_function(const Pose& pose) const noexcept {
    const RouteSegment& last = segments_.back();
    return along_line(last, pose) - last.length;
  }

  [[nodiscard]] std::size_t active_segment() const noexcept { return active_; }
  /// The active segment's per-stage part, which frame() and switching_function() evaluate
  /// and the lanes are packed from (WaypointRouteKernel).
  [[nodiscard]] const WaypointRouteKernel<double>& active_kernel() const noexcept { return active_kernel_; }
  /// The active segment's corner_side (M87): the outside of its corner's turn is -corner_side.
  [[nodiscard]] double corner_side() const noexcept { return segments_[active_].corner_side; }
  [[nodiscard]] std::size_t segment_count() const noexcept { return segments_.size(); }
  /// Segment `i` (< segment_count()).
  [[nodiscard]] const RouteSegment& segment(std::size_t i) const noexcept { return segments_[i]; }
  /// True when segment `i` (< segment_count()) is a fillet arc.
  [[nodiscard]] bool is_arc(std::size_t i) const noexcept { return segments_[i].kind == RouteSegment::Kind::arc; }
  [[nodiscard]] const WaypointRoutePath& params() const noexcept { return path_; }

  /// The waypoints' coordinates.
  [[nodiscard]] static FarthestCoordinate farthest_coordinate(const WaypointRoutePath& path);
  /// The route as the runner follows it (the polyline through the waypoints, or with a turn
  /// radius its lines and fillet arcs, each arc sampled at least every 2 degrees), its last
  /// leg continued beyond the last waypoint as far as the tracks went along it, the waypoints
  /// as markers, and the switch circles of radius switch_radius around the inner waypoints
  /// (only without fillets, where the switch radius is used; at most max_drawn_switch_circles).
  [[nodiscard]] static PathSketch sketch(const WaypointRoutePath& path, const TrackReach& tracks);
  /// An upper bound of the points sketch() draws, without building the route.
  [[nodiscard]] static std::size_t sketch_points(const WaypointRoutePath& path) noexcept;

 private:
  [[nodiscard]] static double along_line(const RouteSegment& s, const Pose& pose) noexcept {
    return (pose.x - s.start[0]) * s.cos_tangent + (pose.y - s.start[1]) * s.sin_tangent;
  }

  /// Segment i's kernel (the last segment's never switches).
  [[nodiscard]] WaypointRouteKernel<double> kernel_of(std::size_t i) const noexcept {
    return WaypointRouteKernel<double>(segments_[i], i + 1 >= segments_.size());
  }

  WaypointRoutePath path_;
  std::vector<RouteSegment> segments_;
  std::size_t active_ = 0;
  WaypointRouteKernel<double> active_kernel_;  ///< segments_[active_]'s
};

static_assert(SwitchingPath<WaypointRoute>);

}  // namespace trackline
