#pragma once
/// @file
/// A circle followed in one direction, and the path frame of a vessel relative to it (model.md
/// M26-M28, path frames). A Path (guidance/path.hpp) without discrete state: it never
/// switches.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/guidance/arc_frame.hpp"
#include "trackline/guidance/path.hpp"

namespace trackline {

/// The direction a circle is followed in, d in the frame formulas below.
enum class CircleDirection : std::uint8_t {
  /// d = +1: the tangent angle chi_p = phi + pi/2 increases, a turn to starboard in the
  /// clockwise-from-north frame; counter-clockwise when drawn with x (north) to the right and
  /// y (east) up (default).
  ccw,
  /// d = -1: the tangent angle chi_p = phi - pi/2 decreases, a turn to port; clockwise when
  /// drawn with x to the right and y up.
  cw,
};

/// The scenario spelling of a CircleDirection: "ccw" or "cw".
[[nodiscard]] constexpr std::string_view to_string(CircleDirection direction) noexcept {
  return direction == CircleDirection::ccw ? "ccw" : "cw";
}

/// Every CircleDirection, in the docs' order.
inline constexpr std::array all_circle_directions{CircleDirection::ccw, CircleDirection::cw};

/// Parses the scenario spelling; nullopt if unknown.
[[nodiscard]] constexpr std::optional<CircleDirection> parse_circle_direction(std::string_view name) noexcept {
  if (name == "ccw") return CircleDirection::ccw;
  if (name == "cw") return CircleDirection::cw;
  return std::nullopt;
}

/// Parameters of the circle with centre c and radius R, followed in `direction`.
struct CirclePathParams {
  std::array<double, 2> center{0.0, 0.0};  ///< c = (north, east) [m], finite
  double radius = 100.0;                   ///< R [m], finite and > 0, 1/R finite
  CircleDirection direction = CircleDirection::ccw;  ///< d = +1 (ccw) or -1 (cw)

  /// Throws `ParameterError` naming `where`.center (either coordinate not finite),
  /// `where`.radius (not finite, <= 0, or 1/R not finite) or `where`.direction (not ccw or cw).
  void validate(const char* where = "path") const;
};

/// CirclePathParams' fields (core/fields.hpp); `center` is a list of two numbers that
/// validate() checks by hand.
[[nodiscard]] constexpr auto fields(std::type_identity<CirclePathParams>) noexcept {
  return std::tuple{
      coordinates<&CirclePathParams::center>(
          {.key = "center", .doc = "the centre [north, east] of `type: circle`", .source = "model.md M27"}, "m"),
      number<&CirclePathParams::radius>({.key = "radius",
                                         .unit = "m",
                                         .range = Range::positive(),
                                         .doc = "radius R of the circle",
                                         .source = "library",
                                         .extra_rule = "; 1/R finite"}),
      choice<all_circle_directions, &CirclePathParams::direction>(
          {.key = "direction",
           .doc = "ccw: tangent angle increasing (turning to starboard), cw: decreasing",
           .source = "library"}),
  };
}

/// The circle with its direction d = +1 (ccw) or -1 (cw) and curvature d / R computed once.
///
/// Path frame of a vessel at (x, y) (model.md M26-M28, path frames), with
/// phi = atan2(y - c_y, x - c_x) [rad] in (-pi, pi] and rho = |(x, y) - c| [m]:
///   cross-track  y_e = d (R - rho) [m] (positive to starboard of the direction of travel:
///                inside a ccw circle, outside a cw one),
///   along-track  x_e = d R phi [m] (the arc length from the radial phi = 0, increasing in the
///                direction of travel; it wraps by 2 pi R where phi wraps, on the radial
///                pointing south, phi = +-pi: harmless on a closed path),
///   tangent      chi_p = phi + d pi/2 [rad] (so it also jumps by 2 pi where phi wraps),
///   curvature    kappa = d / R [1/m],
///   cos chi_p = -d sin phi, sin chi_p = d cos phi, from the radial unit vector (no libm call;
///   arc_frame, guidance/arc_frame.hpp, shared with a route's fillet arcs).
/// At the exact centre (rho = 0) the frame is undefined; frame() then takes phi = 0
/// (atan2(0, 0)), radial unit vector (1, 0), so the result is finite: y_e = d R, x_e = 0,
/// chi_p = d pi/2. A scenario refuses starts that are too_close_to_centre().
class CirclePath {
 public:
  using Params = CirclePathParams;

  /// Throws `ParameterError` naming "path".field unless `params` is valid.
  explicit CirclePath(const CirclePathParams& params);

  /// The path frame of `pose` (see the class comment). noexcept, allocation-free.
  [[nodiscard]] PathFrame frame(const Pose& pose) const noexcept {
    return arc_frame(params_.center, params_.radius, d_, curvature_, pose,
                     [this](double phi) noexcept { return d_ * params_.radius * phi; });
  }

  /// True when (x, y) [m] is closer to the centre than 1 % of the radius, where the frame's
  /// tangent turns by up to pi over a few metres (undefined at the centre itself).
  [[nodiscard]] bool too_close_to_centre(double x, double y) const noexcept {
    const double dx = x - params_.center[0];
    const double dy = y - params_.center[1];
    const double limit = 0.01 * params_.radius;
    return dx * dx + dy * dy < limit * limit;
  }

  /// d [-]: +1 for ccw, -1 for cw.
  [[nodiscard]] double direction_sign() const noexcept { return d_; }
  [[nodiscard]] const CirclePathParams& params() const noexcept { return params_; }

 private:
  CirclePathParams params_;
  double d_;
  double curvature_;
};

static_assert(Path<CirclePath> && !SwitchingPath<CirclePath>);

}  // namespace trackline
