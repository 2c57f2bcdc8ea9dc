#pragma once
/// @file
/// The nonlinear first-order Nomoto model's parameters, shared by the plant (the true vessel)
/// and by every controller (its own design model). docs/model.md eq. (M3).

namespace trackline {

/// Parameters of r' = -r/T - (alpha/T) r^3 + (K/T) delta + eta (paper eq. 3-4, model.md M3).
/// Defaults are the paper's "LanXin" USV (paper section 5, Table 1).
struct NomotoParams {
  double K = 0.707;      ///< rudder gain [1/s] (paper section 5)
  double T = 0.332;      ///< yaw time constant [s] (paper section 5)
  double alpha = 0.001;  ///< cubic (Norrbin) coefficient [s^2] (paper section 5)
  double speed = 5.0;    ///< resultant speed U_n [m/s] (paper Table 1)

  /// Rudder effectiveness b = K/T [1/s^2] (paper eq. 24).
  [[nodiscard]] constexpr double rudder_effectiveness() const noexcept { return K / T; }

  /// Throws `ParameterError` naming `where` + field unless K != 0 and T, speed > 0, alpha >= 0,
  /// all finite. (T < 0 and alpha < 0, course-unstable vessels, are refused for now.)
  void validate(const char* where = "NomotoParams") const;
};

}  // namespace trackline
