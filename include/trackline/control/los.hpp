#pragma once
/// @file
/// The pieces of the baseline controllers LOS-PID, ILOS-PID and ALOS-PID (control/los_pid.hpp,
/// model.md section 7, M32-M37, M71-M74): line-of-sight guidance (Fossen 2021, section 12.4)
/// with and without the integral of Børhaug, Pavlov and Pettersen (CDC 2008), the adaptive
/// LOS of Fossen (IEEE TCST 31(6), 2023), the heading reference filters (the third-order
/// reference model, Fossen 2021 section 12.1, or MSS's LOS observer, LOSobserver.m) and a PID
/// heading autopilot placed on the design model's Nomoto (K, T) (Fossen 2021, section 15.3).
/// Every angle here is a heading relative to the path tangent, as the Measurement gives it
/// (M29).

#include <array>
#include <cmath>
#include <numbers>
#include <tuple>
#include <type_traits>

#include "trackline/core/angle.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/spelling.hpp"

namespace trackline {

// ---- guidance (M32, M33) -----------------------------------------------------------------

/// LOS and ILOS guidance parameters, the scenario's `controller.los`.
struct LosParams {
  /// Delta [m]: finite and > 0. 200 m = 1/k of the paper's k = 0.005 1/m, so that LOS's
  /// psi_ref = -atan(y/Delta) is the paper's w_e = 0 geometry (M5).
  double lookahead = 200.0;
  /// sigma of ILOS [m/s] (y_int of M33 is in seconds): finite and > 0. U/4 at the paper's
  /// U = 5 m/s, the value that makes the linearised integral loop s^2 + (U/Delta) s +
  /// U sigma/Delta^2 critically damped (model.md M33); Børhaug et al. ask 0 < sigma < U.
  double integral_gain = 1.25;
  /// gamma_h of ALOS [1/(m s)] (M71): finite and > 0. U/(4 Delta^2) at the paper's U = 5 m/s
  /// and Delta = 200 m, the value that makes the linearised adaptive loop s^2 + (U/Delta) s +
  /// U gamma_h critically damped (M72), as ILOS's default sigma does its integral loop. MSS's
  /// SIMotter.m:77 uses 0.001 with its Otter's Delta_h = 10 m.
  double adaptive_gain = 3.125e-5;
  /// beta_max of ALOS's projection [rad] (M71): finite, in (0, pi/2); the crab-angle estimate
  /// stays in [-beta_max, beta_max]. pi/4: a cross-current up to U/sqrt(2) is estimated in
  /// full, four times MSS's largest |beta_hat| in its ALOS demo (11.6 deg), so the bound does
  /// not act there; below pi/2, where the heading would turn across the path.
  double crab_angle_bound = std::numbers::pi / 4.0;
  /// Throws `ParameterError` naming `where`.key unless all are in range and Delta^2 finite.
  void validate(const char* where = "controller.los") const;
};

/// LosParams' fields (core/fields.hpp): `controller.los.*`.
[[nodiscard]] constexpr auto fields(std::type_identity<LosParams>) noexcept {
  return std::tuple{
      number<&LosParams::lookahead>({.unit = "m",
                                     .range = Range::positive(),
                                     .doc = "lookahead distance Δ of ψ_ref = -atan(y/Δ), M32",
                                     .source = "1/k of the paper's k = 0.005: the paper's w_e = 0 geometry"}),
      number<&LosParams::integral_gain>(
          {.unit = "m/s",
           .range = Range::positive(),
           .doc = "ILOS integral gain σ of ψ_ref = -atan((y + σ y_int)/Δ), M33 (ilos-pid)",
           .source = "U/4 at the paper's U = 5 m/s: the linearised integral loop critically damped"}),
      number<&LosParams::adaptive_gain>(
          {.unit = "1/(m s)",
           .range = Range::positive(),
           .doc = "ALOS adaptive gain γ_h of β̂' = γ_h Δ y/√(Δ² + y²), M71 (alos-pid)",
           .source = "U/(4Δ²) at the paper's U = 5 m/s, Δ = 200 m: the linearised adaptive loop critically damped, "
                     "M72; MSS SIMotter: 0.001 at Δ = 10 m"}),
      number<&LosParams::crab_angle_bound>(
          {.unit = "rad",
           .range = Range::positive().below(std::numbers::pi / 2.0, "π/2"),
           .doc = "projection bound β_max of ALOS: |β̂| ≤ β_max, M71 (alos-pid)",
           .source = "library: π/4, a cross-current up to U/√2; 4x MSS's largest |β̂| (11.6°) in its ALOS demo"}),
  };
}

/// The gains of the guidance laws (LosParams' numbers), generic over the scalar (core/lanes.hpp):
/// LosGains is the double form; the batch engine's lane form is packed from N of them.
template <class T>
struct BasicLosGains {
  T lookahead = 200.0;                          ///< Delta [m]
  T integral_gain = 1.25;                       ///< sigma of ILOS [m/s]
  T adaptive_gain = 3.125e-5;                   ///< gamma_h of ALOS [1/(m s)]
  T crab_angle_bound = std::numbers::pi / 4.0;  ///< beta_max of ALOS [rad]
  /// The members pack_lane fills lane by lane (core/lanes.hpp).
  static constexpr std::tuple components{&BasicLosGains::lookahead, &BasicLosGains::integral_gain,
                                         &BasicLosGains::adaptive_gain, &BasicLosGains::crab_angle_bound};
};
using LosGains = BasicLosGains<double>;

/// The gains of `p` (valid).
[[nodiscard]] inline LosGains los_gains(const LosParams& p) noexcept {
  return {p.lookahead, p.integral_gain, p.adaptive_gain, p.crab_angle_bound};
}

/// The LOS relative heading reference psi_ref = -atan(y/Delta) [rad] (M32), y [m], Delta [m].
template <class T>
[[nodiscard, gnu::always_inline]] inline T los_heading(T cross_track, T lookahead) noexcept {
  return -math::atan(cross_track / lookahead);
}

/// ILOS: psi_ref = -atan((y + sigma y_int)/Delta) [rad] (M33).
template <class T>
[[nodiscard, gnu::always_inline]] inline T ilos_heading(T cross_track, T integral, const BasicLosGains<T>& g) noexcept {
  return -math::atan((cross_track + g.integral_gain * integral) / g.lookahead);
}
[[nodiscard]] inline double ilos_heading(double cross_track, double integral, const LosParams& p) noexcept {
  return ilos_heading(cross_track, integral, los_gains(p));
}

/// ILOS: y_int' = Delta y / (Delta^2 + (y + sigma y_int)^2) [-] (M33).
template <class T>
[[nodiscard, gnu::always_inline]] inline T ilos_integral_rate(T cross_track, T integral,
                                                              const BasicLosGains<T>& g) noexcept {
  const T e = cross_track + g.integral_gain * integral;
  return g.lookahead * cross_track / (g.lookahead * g.lookahead + e * e);
}
[[nodiscard]] inline double ilos_integral_rate(double cross_track, double integral, const LosParams& p) noexcept {
  return ilos_integral_rate(cross_track, integral, los_gains(p));
}

/// ALOS (Fossen 2023): psi_ref = -beta_hat - atan(y/Delta) [rad] (M71), y [m], beta_hat [rad],
/// Delta [m]; relative to the path tangent pi_h, so the absolute reference is pi_h + psi_ref.
template <class T>
[[nodiscard, gnu::always_inline]] inline T alos_heading(T cross_track, T crab_estimate, T lookahead) noexcept {
  return -crab_estimate - math::atan(cross_track / lookahead);
}

/// ALOS: beta_hat' = gamma_h Delta y / sqrt(Delta^2 + y^2) [rad/s] (M71), cut to 0 by the
/// projection when |beta_hat| >= beta_max and the rate points further out.
template <class T>
[[nodiscard, gnu::always_inline]] inline T alos_crab_rate(T cross_track, T crab_estimate,
                                                          const BasicLosGains<T>& g) noexcept {
  using std::abs, std::sqrt;  // and trackline's for lanes, by argument-dependent lookup
  const T rate =
      g.adaptive_gain * g.lookahead * cross_track / sqrt(g.lookahead * g.lookahead + cross_track * cross_track);
  const auto outward = crab_estimate * rate > 0.0;
  return select(abs(crab_estimate) >= g.crab_angle_bound && outward, T(0.0), rate);
}
[[nodiscard]] inline double alos_crab_rate(double cross_track, double crab_estimate, const LosParams& p) noexcept {
  return alos_crab_rate(cross_track, crab_estimate, los_gains(p));
}

/// The projection at step boundaries (constrain): beta_hat clipped to [-beta_max, beta_max]
/// (within a step RK4's stages may carry it a little past the bound before the rate is cut).
template <class T>
[[nodiscard, gnu::always_inline]] inline T alos_project(T crab_estimate, const BasicLosGains<T>& g) noexcept {
  using std::abs, std::copysign;  // and trackline's for lanes
  return select(abs(crab_estimate) > g.crab_angle_bound, copysign(g.crab_angle_bound, crab_estimate), crab_estimate);
}
[[nodiscard]] inline double alos_project(double crab_estimate, const LosParams& p) noexcept {
  return alos_project(crab_estimate, los_gains(p));
}

// ---- reference filters (M34, M73) ---------------------------------------------------------

/// Which filter turns psi_ref into (psi_d, r_d, a_d): the scenario's `controller.reference.type`.
enum class ReferenceFilter : unsigned char {
  third_order,   ///< the third-order reference model (M34), default: every earlier result
  los_observer,  ///< MSS's LOS observer (LOSobserver.m, M73): (psi_d, r_d), a_d = 0
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<ReferenceFilter>) noexcept {
  return std::array{Spelling{ReferenceFilter::third_order, "third-order"},
                    Spelling{ReferenceFilter::los_observer, "los-observer"}};
}

/// What the third-order reference model does with a_d while r_d is held at its bound
/// (`controller.reference.at_max_rate`, M34).
enum class AtMaxRate : unsigned char {
  /// a_d set to 0 when it points further out (default): at the bound r_d is constant, so its
  /// derivative a_d, which the PID's feedforward (T/K) a_d turns into a moment, is 0 too.
  stop_acceleration,
  /// a_d left to its own equation, as MSS's refModel.m clips r_d alone: the feedforward then
  /// asks for an acceleration the reference no longer makes (SIMotter's mode 1 reproduced).
  keep_acceleration,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<AtMaxRate>) noexcept {
  return std::array{Spelling{AtMaxRate::stop_acceleration, "stop-acceleration"},
                    Spelling{AtMaxRate::keep_acceleration, "keep-acceleration"}};
}

/// The heading reference filter, the scenario's `controller.reference`.
struct ReferenceParams {
  /// The filter: `third-order` (M34, default) or `los-observer` (M73).
  ReferenceFilter type = ReferenceFilter::third_order;
  /// omega_d [rad/s]: finite and > 0, omega_d^3 finite. 0.3: a decade below the autopilot's
  /// omega_n = 3 rad/s and twelve times the LOS path mode U/Delta = 0.025 1/s.
  double omega = 0.3;
  /// zeta_d [-]: finite and > 0. 1: critically damped, no overshoot of a step of psi_ref.
  double zeta = 1.0;
  /// Bound on |r_d| [rad/s], finite and >= 0; 0 is no bound. Applied at step boundaries
  /// (constrain): r_d is clipped to +-max_rate, and a_d as `at_max_rate` says.
  double max_rate = 0.0;
  /// a_d at the rate bound: zeroed when it pushes further out (default), or kept (MSS).
  AtMaxRate at_max_rate = AtMaxRate::stop_acceleration;
  /// K_f of the LOS observer [1/s] (M73): finite and > 0. 0.3: MSS's SIMotter.m:82 (its
  /// LOSobserver.m: "typically 0.1-0.5").
  double observer_gain = 0.3;
  /// Throws `ParameterError` naming `where`.key unless every field is in range, and
  /// `where`.max_rate unless it is 0 with the LOS observer (which has no rate bound).
  void validate(const char* where = "controller.reference") const;
};

/// ReferenceParams' fields (core/fields.hpp): `controller.reference.*`.
[[nodiscard]] constexpr auto fields(std::type_identity<ReferenceParams>) noexcept {
  return std::tuple{
      choice<all_values<ReferenceFilter>, &ReferenceParams::type>(
          {.doc = "the heading reference filter: the third-order reference model (M34) or MSS's LOS observer (M73)",
           .source = "library: the third-order model, as before the observer"}),
      number<&ReferenceParams::omega>({.unit = "rad/s",
                                       .range = Range::positive(),
                                       .doc = "natural frequency ω_d of the heading reference model, M34",
                                       .source = "library: a decade below controller.omega_n"}),
      number<&ReferenceParams::zeta>({.unit = "–",
                                      .range = Range::positive(),
                                      .doc = "damping ζ_d of the heading reference model, M34",
                                      .source = "library: critically damped, no overshoot"}),
      number<&ReferenceParams::max_rate>({.unit = "rad/s",
                                          .range = Range::nonnegative(),
                                          .doc = "bound on the reference rate |r_d|, 0 = none, M34",
                                          .source = "library: no bound",
                                          .extra_rule = "; 0 with `type: los-observer`"}),
      choice<all_values<AtMaxRate>, &ReferenceParams::at_max_rate>(
          {.doc = "a_d while |r_d| is held at max_rate: set to 0 when it points further out, or kept to its own "
                  "equation as MSS's refModel.m does, M34",
           .source = "library: stop-acceleration, a consistent (r_d, a_d); MSS refModel.m: keep-acceleration"}),
      number<&ReferenceParams::observer_gain>({.unit = "1/s",
                                               .range = Range::positive(),
                                               .doc = "gain K_f of the LOS observer (`type: los-observer`), M73",
                                               .source = "MSS SIMotter.m:82"}),
  };
}

/// The LOS observer's differentiator time constant T_f = 1/(K_f + 2 sqrt(K_f) + 1) [s] (M73):
/// MSS's pole placement, which puts both poles of the observer at -(K_f + sqrt(K_f)).
[[nodiscard]] inline double los_observer_time_constant(double observer_gain) noexcept {
  return 1.0 / (observer_gain + 2.0 * std::sqrt(observer_gain) + 1.0);
}

/// The heading reference filter of `controller.reference.type`:
///   third-order (M34): psi_d''' = omega^3 ssa(psi_ref - psi_d) - (2 zeta + 1) omega^2 r_d
///     - (2 zeta + 1) omega a_d [rad/s^3], the filter (s + omega)(s^2 + 2 zeta omega s + omega^2);
///   LOS observer (M73): psi_d' = r_d + K_f ssa(psi_ref - psi_d), r_d' = psi_d' - r_d/T_f, a_d = 0.
/// Generic over the scalar (core/lanes.hpp): ReferenceModel is the double form, built from
/// ReferenceParams; the lane form is packed from N of them, the filter type a lane's own (a
/// lane mask: each lane computes its own filter's rates, the other's only where lanes differ).
template <class T>
class ReferenceModelKernel {
 public:
  /// (psi_d', r_d', a_d') of the filter for reference psi_ref and state (psi_d, r_d, a_d).
  [[nodiscard, gnu::always_inline]] std::array<T, 3> rates(T psi_ref, T psi_d, T r_d, T a_d) const noexcept {
    const auto observer = observer_ != 0.0;
    if (!any(observer)) return {r_d, a_d, jerk(psi_ref, psi_d, r_d, a_d)};
    const T psi_d_rate = r_d + observer_gain_ * ssa(psi_ref - psi_d);
    const T r_d_rate = psi_d_rate - inverse_time_constant_ * r_d;
    if (all(observer)) return {psi_d_rate, r_d_rate, T(0.0)};
    return {select(observer, psi_d_rate, r_d), select(observer, r_d_rate, a_d),
            select(observer, T(0.0), jerk(psi_ref, psi_d, r_d, a_d))};
  }

  /// a_d' of M34 for reference psi_ref and state (psi_d, r_d, a_d).
  [[nodiscard, gnu::always_inline]] T jerk(T psi_ref, T psi_d, T r_d, T a_d) const noexcept {
    return omega3_ * ssa(psi_ref - psi_d) - c2_ * r_d - c1_ * a_d;
  }

  /// The step-boundary projection: psi_d wrapped by ssa; with a rate bound, |r_d| clipped to
  /// it and (AtMaxRate::stop_acceleration) a_d zeroed when it points further out.
  [[gnu::always_inline]] void constrain(T& psi_d, T& r_d, T& a_d) const noexcept {
    using std::abs, std::copysign;  // and trackline's for lanes
    psi_d = ssa(psi_d);
    const auto clip = max_rate_ > 0.0 && abs(r_d) > max_rate_;
    if (!any(clip)) return;
    r_d = select(clip, copysign(max_rate_, r_d), r_d);
    a_d = select(clip && stop_acceleration_ != 0.0 && a_d * r_d > 0.0, T(0.0), a_d);
  }

 protected:
  T omega3_ = 0.0, c2_ = 0.0, c1_ = 0.0;  ///< omega^3 [1/s^3], (2 zeta + 1) omega^2 [1/s^2], (2 zeta + 1) omega [1/s]
  T max_rate_ = 0.0;                      ///< [rad/s], 0 = none
  T observer_gain_ = 0.0;                 ///< K_f [1/s]
  T inverse_time_constant_ = 0.0;         ///< 1/T_f [1/s]
  T observer_ = 0.0;                      ///< 1: the LOS observer (M73), 0: the third-order model (M34)
  T stop_acceleration_ = 1.0;             ///< 1: AtMaxRate::stop_acceleration, 0: keep_acceleration

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&ReferenceModelKernel::omega3_,
                                         &ReferenceModelKernel::c2_,
                                         &ReferenceModelKernel::c1_,
                                         &ReferenceModelKernel::max_rate_,
                                         &ReferenceModelKernel::observer_gain_,
                                         &ReferenceModelKernel::inverse_time_constant_,
                                         &ReferenceModelKernel::observer_,
                                         &ReferenceModelKernel::stop_acceleration_};
};

/// The heading reference filter built from ReferenceParams (see ReferenceModelKernel).
class ReferenceModel : public ReferenceModelKernel<double> {
 public:
  explicit ReferenceModel(const ReferenceParams& p) noexcept {
    omega3_ = p.omega * p.omega * p.omega;
    c2_ = (2.0 * p.zeta + 1.0) * p.omega * p.omega;
    c1_ = (2.0 * p.zeta + 1.0) * p.omega;
    max_rate_ = p.max_rate;
    observer_gain_ = p.observer_gain;
    inverse_time_constant_ = 1.0 / los_observer_time_constant(p.observer_gain);
    observer_ = p.type == ReferenceFilter::los_observer ? 1.0 : 0.0;
    stop_acceleration_ = p.at_max_rate == AtMaxRate::stop_acceleration ? 1.0 : 0.0;
  }
};

// ---- PID heading autopilot (M35, M36) ----------------------------------------------------

/// The PID's own parameter, the scenario's `controller.pid` (omega_n, zeta and the design
/// model are the TLC family's `controller.omega_n`, `controller.zeta`, `controller.model`).
struct PidParams {
  /// T_i [s]: finite and >= 0; 0 means the rule T_i = 10/omega_n (Fossen 2021, section
  /// 15.3). The resolved T_i must exceed 1/(2 zeta omega_n) (Routh, M35).
  double integral_time = 0.0;
};

/// PidParams' fields (core/fields.hpp): `controller.pid.*`.
[[nodiscard]] constexpr auto fields(std::type_identity<PidParams>) noexcept {
  return std::tuple{
      number<&PidParams::integral_time>({.unit = "s",
                                         .range = Range::nonnegative(),
                                         .doc = "integral time T_i of the PID heading autopilot, 0 = 10/ω_n, M35",
                                         .source = "Fossen 2021 section 15.3: T_i = 10/ω_n",
                                         .extra_rule = "; resolved T_i > 1/(2 ζ ω_n)"})};
}

/// The PID gains placed on the design model's Nomoto (K, T) (M35).
struct PidGains {
  double proportional;     ///< K_p = (T/K) omega_n^2 [-]
  double derivative_time;  ///< T_d = (T/(K K_p)) (2 zeta omega_n - 1/T) [s]
  double integral_time;    ///< T_i [s], resolved (10/omega_n for 0)
  double feedforward_acceleration;  ///< T/K [s^2]
  double feedforward_rate;          ///< 1/K [s]

  /// Pole placement: the linear Nomoto loop T psi'' + psi' = K delta under the PID has the
  /// characteristic polynomial s^3 + 2 zeta omega_n s^2 + omega_n^2 s + omega_n^2/T_i.
  [[nodiscard]] static PidGains place(double K, double T, double omega_n, double zeta, double integral_time) noexcept {
    const double kp = T / K * omega_n * omega_n;
    const double ti = integral_time > 0.0 ? integral_time : 10.0 / omega_n;
    return {kp, T / (K * kp) * (2.0 * zeta * omega_n - 1.0 / T), ti, T / K, 1.0 / K};
  }
};

/// delta = (T/K) a_d + (1/K) r_d - K_p (e + T_d (r - r_d) + z/T_i), e = ssa(psi_e - psi_d),
/// z = int e dt (M35), with the integral frozen while the rudder is clipped and e pushes
/// further into the clip (M36). Generic over the scalar (core/lanes.hpp): HeadingPid is the
/// double form, built from PidGains; the lane form is packed from N of them.
template <class T>
class HeadingPidKernel {
 public:
  /// The rudder command [rad] at heading error e [rad], yaw rate r, reference (r_d, a_d) and
  /// integral z [rad s].
  [[nodiscard, gnu::always_inline]] T command(T error, T r, T r_d, T a_d, T integral) const noexcept {
    return ff_a_ * a_d + ff_r_ * r_d - (kp_ * error + kp_td_ * (r - r_d) + kp_over_ti_ * integral);
  }

  /// How far below |commanded| the delivered |applied| must be for the steering to count as
  /// clipped, relative to |commanded|: 1e-9. A rudder's limit clips by far more; the Otter's
  /// allocation returns the commanded moment through a square root and a square (n =
  /// sqrt(T/k), T = k n|n|), a few ulps (1e-16 relative) short or long at random, which must
  /// not freeze the integral (it did, on every other step: docs/vessels.md, "Heading steps").
  static constexpr double clipped_fraction = 1e-9;

  /// z' (M36): e, or 0 when the steering clipped the command (|applied| short of |commanded|
  /// by more than clipped_fraction) and integrating e would move the command further from
  /// what was applied.
  [[nodiscard, gnu::always_inline]] T integral_rate(T error, T commanded, T applied) const noexcept {
    using std::abs;  // and trackline's for lanes
    const auto clipped = abs(commanded) - abs(applied) > clipped_fraction * abs(commanded);
    const auto outward = -kp_over_ti_ * error * (commanded - applied) > 0.0;
    return select(clipped && outward, T(0.0), error);
  }

 protected:
  T kp_ = 0.0;          ///< K_p [-]
  T kp_td_ = 0.0;       ///< K_p T_d [s]
  T kp_over_ti_ = 0.0;  ///< K_p / T_i [1/s]
  T ff_a_ = 0.0;        ///< T/K [s^2]
  T ff_r_ = 0.0;        ///< 1/K [s]

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&HeadingPidKernel::kp_, &HeadingPidKernel::kp_td_,
                                         &HeadingPidKernel::kp_over_ti_, &HeadingPidKernel::ff_a_,
                                         &HeadingPidKernel::ff_r_};
};

/// The PID heading autopilot built from PidGains (see HeadingPidKernel).
class HeadingPid : public HeadingPidKernel<double> {
 public:
  explicit HeadingPid(const PidGains& g) noexcept {
    kp_ = g.proportional;
    kp_td_ = g.proportional * g.derivative_time;
    kp_over_ti_ = g.proportional / g.integral_time;
    ff_a_ = g.feedforward_acceleration;
    ff_r_ = g.feedforward_rate;
  }
};

}  // namespace trackline
