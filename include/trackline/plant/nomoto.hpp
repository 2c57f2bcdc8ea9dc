#pragma once
/// @file
/// The true vessel: planar kinematics and the nonlinear Nomoto yaw model with the
/// yaw-channel uncertainty eta (paper eq. 2-4, model.md M1-M4). Stateless: the simulator
/// owns time and state.

#include <cmath>

#include "trackline/core/vessel_params.hpp"

namespace trackline {

/// Vessel pose and yaw rate in the earth-fixed frame of paper Figure 1.
struct VesselState {
  double x = 0.0;    ///< along-track (north) position [m]
  double y = 0.0;    ///< across-track (east) position [m]
  double psi = 0.0;  ///< heading = course (drift angle neglected, paper eq. 2) [rad]
  double r = 0.0;    ///< yaw rate [rad/s]
};

/// The nonlinear Nomoto plant. Construct once (validates), then call `derivative` freely.
class Nomoto {
 public:
  /// @throws ParameterError if `params` breaks NomotoParams::validate.
  explicit Nomoto(const NomotoParams& params);

  /// Time derivative of the state for rudder delta [rad] and uncertainty eta [rad/s^2]
  /// (model.md M1-M4, paper eq. 4).
  [[nodiscard]] VesselState derivative(const VesselState& s, double rudder, double eta) const noexcept {
    return derivative(s, std::sin(s.psi), std::cos(s.psi), rudder, eta);
  }

  /// The same with sin psi and cos psi supplied by a caller that needs them anyway.
  [[nodiscard]] VesselState derivative(const VesselState& s, double sin_psi, double cos_psi, double rudder,
                                       double eta) const noexcept {
    return VesselState{params_.speed * cos_psi, params_.speed * sin_psi, s.r, yaw_acceleration(s.r, rudder, eta)};
  }

  /// r' = f2(r) + b delta + eta [rad/s^2] (model.md M3).
  [[nodiscard]] double yaw_acceleration(double r, double rudder, double eta) const noexcept {
    return -(r + params_.alpha * r * r * r) / params_.T + params_.K / params_.T * rudder + eta;
  }

  [[nodiscard]] const NomotoParams& params() const noexcept { return params_; }

 private:
  NomotoParams params_;
};

}  // namespace trackline
