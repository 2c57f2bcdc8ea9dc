#pragma once
/// @file
/// What flows between the simulation (or a real vessel) and a controller.

#include <bit>
#include <cmath>
#include <cstdint>

#include "trackline/core/finite.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

/// What a path-following controller measures, relative to the path being followed.
struct Measurement {
  /// Signed cross-track error y [m], positive to starboard of the path's direction (east of a
  /// northbound line, paper Figure 1).
  double cross_track = 0.0;
  /// Heading relative to the path tangent, psi_e = ssa(psi - chi_p) [rad] (model.md M0, M29);
  /// on the paper's line (chi_p = 0) the heading psi itself.
  double heading = 0.0;
  double yaw_rate = 0.0;     ///< r [rad/s]
  /// Curvature kappa of the path at the vessel's nearest point [1/m], positive turning to
  /// starboard; 0 on a straight line and for a controller told nothing about the path.
  double curvature = 0.0;
  /// Speed over ground U(t) [m/s], the satellite receiver's (model.md M75): what the TLC
  /// family uses in place of the design model's constant U with `controller.speed_source:
  /// measured`. 0 from a caller that does not set it (the default `design` never reads it).
  /// Not in finite_probe: a law that reads it turns a NaN into a non-finite command, which
  /// the sampled mode refuses (UpdateStatus::numerical_fault).
  double speed = 0.0;
};

/// How a sampled `update()` treated its measurement.
enum class UpdateStatus : unsigned char {
  ok,                   ///< the measurement was used
  invalid_measurement,  ///< a NaN or infinite field (or dt): ignored, last valid command held
  /// The measurement and dt were finite, but the step would have made a state or the output
  /// non-finite (overflow, e.g. r^3 of |r| = 1e200, or an explicit RK4 step far beyond the
  /// controller's stability bound): the step is refused, the state is left unchanged bit for
  /// bit and the last valid command held, as for invalid_measurement.
  numerical_fault,
};

/// What a controller returns each evaluation: the command and the signals worth logging.
struct ControlOutput {
  double rudder = 0.0;                ///< commanded rudder angle delta [rad]
  double output_we = 0.0;             ///< measured redefined output w_e [rad] (model.md M5)
  double nominal_we = 0.0;            ///< nominal output w̄_e from the SOLD [rad] (model.md M9)
  double disturbance_estimate = 0.0;  ///< eta_hat [rad/s^2]; 0 for plain TLC
  UpdateStatus status = UpdateStatus::ok;  ///< sampled mode only; the continuous mode is always ok
};

/// Terms of one stage that the closed loop computes anyway and a controller may reuse rather
/// than call libm again: the sine of the heading error (shared with the vessel's kinematics)
/// and the atan that the metrics need for w_e = psi + atan(k_m y) (model.md M5, M22). Exact:
/// `atan(a)` returns the stored value only when `a` is bitwise the stored argument, so a
/// controller whose gain k equals the metrics' k_m gets math::atan(k y) bit for bit, and any
/// other gain computes its own.
struct SharedTerms {
  double sin_heading = 0.0;    ///< sin(m.heading) [-]
  double cos_heading = 1.0;    ///< cos(m.heading) [-] (the curvature term of h, M30)
  double atan_argument = 0.0;  ///< a of `atan_value` [-]
  double atan_value = 0.0;     ///< math::atan(atan_argument) [rad]

  /// The terms of measurement `m` computed from scratch, with atan(gain * y) stored.
  [[nodiscard]] static SharedTerms of(const Measurement& m, double gain) noexcept {
    const double argument = gain * m.cross_track;
    const math::SineCosine heading = math::sincos(m.heading);
    return SharedTerms{heading.sin, heading.cos, argument, math::atan(argument)};
  }

  /// math::atan(a) [rad], from the store when `a` is bitwise its argument.
  [[nodiscard]] double atan(double a) const noexcept {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(atan_argument) ? atan_value : math::atan(a);
  }
};

/// 0 when every field of `m` is finite, NaN otherwise (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const Measurement& m) noexcept {
  return m.cross_track * 0.0 + m.heading * 0.0 + m.yaw_rate * 0.0 + m.curvature * 0.0;
}

/// 0 when every field of `o` is finite, NaN otherwise (core/finite.hpp).
[[nodiscard]] constexpr double finite_probe(const ControlOutput& o) noexcept {
  return o.rudder * 0.0 + o.output_we * 0.0 + o.nominal_we * 0.0 + o.disturbance_estimate * 0.0;
}

}  // namespace trackline
