#pragma once
/// @file
/// The output redefinition w_e = psi + atan(k y) (paper eq. 18, model.md M5-M8) and the
/// derivatives of its drift term that trajectory linearisation needs. Pure math, shared by
/// guidance (to report w_e) and control (to invert and linearise it).

#include <cmath>

namespace trackline {

/// w_e = psi + atan(k y) with its drift h(w_e, y) = k lambda / (1 + (k y)^2).
/// arcsin(k y / sqrt(1 + (k y)^2)) of paper eq. 18 equals atan(k y) exactly (model.md M5).
struct OutputRedefinition {
  double gain = 0.005;  ///< k [1/m] (paper section 5); TlcLaw gives it a validated TlcParams k > 0
  double speed = 5.0;   ///< U_n [m/s] used in lambda = y'; from a validated design model, > 0

  /// w_e [rad] from cross-track error y [m] and heading psi [rad] (model.md M5).
  [[nodiscard]] double output(double cross_track, double heading) const noexcept {
    return heading + std::atan(gain * cross_track);
  }

  /// Heading psi [rad] that gives output w_e [rad] at cross-track error y [m] (model.md M6).
  [[nodiscard]] double heading(double output_we, double cross_track) const noexcept {
    return output_we - std::atan(gain * cross_track);
  }

  /// The drift term and its partial derivatives at (w_e, y), with psi = w_e - atan(k y).
  struct Drift {
    double h;         ///< h = k U sin(psi) / (1 + (k y)^2) [rad/s] (model.md M7)
    double scale;     ///< k U / (1 + (k y)^2) [1/s]: h at any other heading is scale sin(psi)
    double dh_dwe;    ///< dh/dw_e = k U cos(psi) / (1 + (k y)^2) [1/s] (model.md M8)
    double dh_dy;     ///< dh/dy [1/(m s)] (model.md M8)
  };

  /// Evaluates h and its partials at heading psi [rad] and cross-track error y [m]; the
  /// caller passes psi so that one atan serves both w_e and psi (model.md M7-M8).
  [[nodiscard]] Drift drift_at_heading(double heading_psi, double cross_track) const noexcept {
    const double ky = gain * cross_track;
    const double inv = 1.0 / (1.0 + ky * ky);
    const double s = std::sin(heading_psi);
    const double c = std::cos(heading_psi);
    const double kU_inv = gain * speed * inv;
    return Drift{kU_inv * s, kU_inv, kU_inv * c, -gain * kU_inv * inv * (c + 2.0 * ky * s)};
  }

  /// h = k U sin(psi) / (1 + (k y)^2) alone, from sin psi [-] and y [m] (M7).
  [[nodiscard]] double drift_from_sine(double sin_psi, double cross_track) const noexcept {
    const double ky = gain * cross_track;
    return gain * speed / (1.0 + ky * ky) * sin_psi;
  }

  /// h and its partials at output w_e [rad] and cross-track error y [m].
  [[nodiscard]] Drift drift(double output_we, double cross_track) const noexcept {
    return drift_at_heading(heading(output_we, cross_track), cross_track);
  }
};

}  // namespace trackline
