#pragma once
/// @file
/// The output redefinition w_e = psi + atan(k y) (paper eq. 18, model.md M5-M8) and the
/// derivatives of its drift term that trajectory linearisation needs. Pure math, shared by
/// guidance (to report w_e) and control (to invert and linearise it).

#include <cmath>
#include <tuple>

#include "trackline/core/lanes.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

/// w_e = psi + atan(k y) with its drift h(w_e, y) = k lambda / (1 + (k y)^2).
/// arcsin(k y / sqrt(1 + (k y)^2)) of paper eq. 18 equals atan(k y) exactly (model.md M5).
/// Generic over the scalar (core/lanes.hpp): OutputRedefinition is the double form.
template <class T>
struct BasicOutputRedefinition {
  T gain = 0.005;  ///< k [1/m] (paper section 5); TlcLaw gives it a validated TlcParams k > 0
  T speed = 5.0;   ///< U_n [m/s] used in lambda = y'; from a validated design model, > 0

  static constexpr std::tuple components{&BasicOutputRedefinition::gain, &BasicOutputRedefinition::speed};

  /// w_e [rad] from cross-track error y [m] and heading psi [rad] (model.md M5).
  [[nodiscard]] T output(T cross_track, T heading) const noexcept { return heading + math::atan(gain * cross_track); }

  /// Heading psi [rad] that gives output w_e [rad] at cross-track error y [m] (model.md M6).
  [[nodiscard]] T heading(T output_we, T cross_track) const noexcept {
    return output_we - math::atan(gain * cross_track);
  }

  /// The drift term and its partial derivatives at (w_e, y), with psi_e = w_e - atan(k y)
  /// the heading relative to the path tangent, on a path of curvature kappa [1/m]
  /// (model.md M7, M8; M30 for kappa != 0):
  ///   h = k U sin(psi_e) / (1 + (k y)^2) - kappa U cos(psi_e) / (1 - kappa y).
  /// On a straight line (kappa = 0) the curvature terms are skipped, so h is the paper's.
  struct Drift {
    T h;                ///< h [rad/s] (model.md M7, M30)
    T scale;            ///< k U / (1 + (k y)^2) [1/s]: the first term at any heading is scale sin(psi_e)
    T curvature_scale;  ///< kappa U / (1 - kappa y) [1/s]: the second is -curvature_scale cos(psi_e)
    T dh_dwe;           ///< dh/dw_e [1/s] (model.md M8, M30)
    T dh_dy;            ///< dh/dy [1/(m s)] (model.md M8, M30)
  };
  /// Evaluates h and its partials at relative heading psi_e [rad], cross-track error y [m]
  /// and path curvature kappa [1/m]; the caller passes psi_e so that one atan serves both w_e
  /// and psi_e (model.md M7-M8, M30). kappa y < 1 (the vessel inside the radius of curvature).
  [[nodiscard, gnu::always_inline]] Drift drift_at_heading(T heading_psi, T cross_track,
                                                           T curvature = T(0.0)) const noexcept {
    return drift_at_heading(heading_psi, cross_track, curvature, speed);
  }
  /// The same at the speed `at_speed` [m/s] in place of the design's U_n: the measured U(t)
  /// of model.md M75 (`controller.speed_source: measured`); with at_speed = speed bit for bit
  /// the drift above.
  [[nodiscard, gnu::always_inline]] Drift drift_at_heading(T heading_psi, T cross_track, T curvature,
                                                           T at_speed) const noexcept {
    const T ky = gain * cross_track;
    const T inv = 1.0 / (1.0 + ky * ky);
    const auto [s, c] = math::sincos(heading_psi);
    const T kU_inv = gain * at_speed * inv;  // U of M75
    Drift d{kU_inv * s, kU_inv, 0.0, kU_inv * c, -gain * kU_inv * inv * (c + 2.0 * ky * s)};
    // Lane by lane: a lane on a straight part keeps the line's terms bit for bit.
    const auto curved = curvature != 0.0;
    if (any(curved)) {
      // -kappa U cos(psi_e) / (1 - kappa y), with d psi_e / dy = -k / (1 + (k y)^2) (M30).
      const T inv_gap = 1.0 / (1.0 - curvature * cross_track);
      const T kappa_U = curvature * at_speed * inv_gap;
      d.curvature_scale = select(curved, kappa_U, d.curvature_scale);
      d.h = select(curved, d.h - kappa_U * c, d.h);
      d.dh_dwe = select(curved, d.dh_dwe + kappa_U * s, d.dh_dwe);
      d.dh_dy = select(curved, d.dh_dy - kappa_U * (gain * inv * s + curvature * inv_gap * c), d.dh_dy);
    }
    return d;
  }
  /// h and its partials at output w_e [rad], cross-track error y [m] and curvature kappa [1/m].
  [[nodiscard]] Drift drift(T output_we, T cross_track, T curvature = T(0.0)) const noexcept {
    return drift_at_heading(heading(output_we, cross_track), cross_track, curvature);
  }
};
using OutputRedefinition = BasicOutputRedefinition<double>;

}  // namespace trackline
