#pragma once
/// @file
/// What flows between the simulation (or a real vessel) and a controller.

namespace trackline {

/// What a path-following controller measures, relative to the path being followed.
struct Measurement {
  /// Signed cross-track error y [m], positive to starboard of the path's direction (east of a
  /// northbound line, paper Figure 1).
  double cross_track = 0.0;
  double heading = 0.0;      ///< heading relative to the path's course, psi [rad]
  double yaw_rate = 0.0;     ///< r [rad/s]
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

/// True when every field of `m` is finite.
[[nodiscard]] inline bool is_finite(const Measurement& m) noexcept {
  // x * 0 is 0 for finite x and NaN otherwise, so the sum is 0 exactly when all are finite.
  return m.cross_track * 0.0 + m.heading * 0.0 + m.yaw_rate * 0.0 == 0.0;
}

}  // namespace trackline
