#pragma once
/// @file
/// Trajectory linearisation control for the redefined output w_e (paper eq. 24-34,
/// model.md M9-M15): nominal control by dynamic inversion along the SOLD's nominal
/// trajectory plus an LTV stabiliser placed by PD-eigenvalues.

#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/control/sold.hpp"
#include "trackline/core/angle.hpp"
#include "trackline/core/output_redefinition.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/vessel_params.hpp"

namespace trackline {

/// Where the SOLD starts (the paper is silent; docs/reproduction.md, gap 1).
enum class SoldStart {
  output,   ///< s1(0) = w_e(0), s2(0) = 0: the nominal starts on the measured output (default)
  command,  ///< s1(0) = w_e*, s2(0) = 0: the nominal starts at the command
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<SoldStart>) noexcept {
  return std::array{Spelling{SoldStart::output, "output"}, Spelling{SoldStart::command, "command"}};
}

/// What the SOLD does at a path switch (model.md M31; issue 9 gives the restart for a leg
/// switch and is silent on the other transitions).
enum class SoldSwitch {
  /// Restart on the vessel's output (s1 = w_e, s2 = r + h) where w_e jumps (a corner);
  /// carry the SOLD over where the frame is continuous (a fillet's line/arc boundary), so
  /// that the nominal r̄ = s2 - h takes the new curvature's turn rate at once (default).
  smooth,
  /// Restart on the vessel's output at every transition, fillet boundaries included.
  restart,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<SoldSwitch>) noexcept {
  return std::array{Spelling{SoldSwitch::smooth, "smooth"}, Spelling{SoldSwitch::restart, "restart"}};
}

/// Which speed U the TLC family's drift terms and cross-track rate use (model.md M75-M76):
/// `controller.speed_source`.
enum class SpeedSource : unsigned char {
  design,    ///< the design model's constant U_n, controller.model.speed: the paper's law (default)
  measured,  ///< the measured speed over ground U(t) (Measurement::speed)
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<SpeedSource>) noexcept {
  return std::array{Spelling{SpeedSource::design, "design"}, Spelling{SpeedSource::measured, "measured"}};
}

/// Parameters shared by TLC, NDO-TLC and FDO-TLC.
struct TlcParams {
  NomotoParams model;  ///< the controller's design model (K, T, alpha, U_n): NomotoParams ranges
  /// k of w_e = psi + atan(k y) [1/m] (paper section 5): finite and > 0 (k <= 0 leaves y
  /// out of w_e or drives it away from the line, Theorem 3.1).
  double k = 0.005;
  /// zeta of the PD-eigenvalues [-] (paper section 5): finite and > 0 (A_cl Hurwitz, M13),
  /// with 2 zeta omega_n finite and > 0.
  double zeta = 0.7;
  /// omega_n of the PD-eigenvalues [rad/s] (paper section 5): finite and > 0, with omega_n^2
  /// finite and > 0.
  double omega_n = 3.0;
  SoldParams sold;           ///< the SOLD (time constant calibrated, see SoldParams)
  double command_we = 0.0;   ///< w_e* [rad], finite; 0 is path following (paper section 3.2)
  /// SOLD initial state, `output` or `command`; `output` reproduces Table 2 case 1
  /// (docs/reproduction.md, gap 1).
  SoldStart sold_start = SoldStart::output;
  /// The SOLD at a path switch, `smooth` or `restart` (M31): `smooth` keeps the curvature
  /// feedforward at fillet boundaries (docs/routes.md, measured).
  SoldSwitch sold_switch = SoldSwitch::smooth;
  /// The U of h's drift terms and of y' = U sin(psi_e), `design` (the paper's constant U_n)
  /// or `measured` (U(t), model.md M75-M76); with a constant true speed equal to U_n the two
  /// are the same law bit for bit.
  SpeedSource speed_source = SpeedSource::design;

  /// Throws `ParameterError` (naming `where`.field, the value and the rule) unless every
  /// field is in its range above (model.md section 5.2).
  void validate(const char* where = "controller") const;
};

/// TlcParams' fields (core/fields.hpp), in the order of the scenario's `controller` section,
/// whose keys they are (ControllerParams embeds them).
[[nodiscard]] constexpr auto fields(std::type_identity<TlcParams>) noexcept {
  return std::tuple{
      number<&TlcParams::k>({.unit = "1/m",
                             .range = Range::positive(),
                             .doc = "guidance gain k of w_e = ψ + atan(k y), M5",
                             .source = "paper section 5"}),
      number<&TlcParams::zeta>({.unit = "–",
                                .range = Range::positive(),
                                .doc = "damping ζ of the PD-eigenvalues",
                                .source = "paper section 5"}),
      number<&TlcParams::omega_n>(
          {.unit = "rad/s",
           .range = Range::positive(),
           .doc = "natural frequency ω_n of the PD-eigenvalues",
           .source = "paper section 5 for TLC and FDO-TLC; for NDO-TLC calibrated to Table 2, the paper prints 2"}),
      number<&TlcParams::sold, &SoldParams::time_constant>(SoldParams::time_constant_info),
      choice<all_values<SoldStart>, &TlcParams::sold_start>(
          {.doc = "SOLD initial state s1(0) = w_e(0) or w_e*, s2(0) = 0",
           .source = "the reading that gives Table 2 case 1, reproduction.md gap 1"}),
      choice<all_values<SoldSwitch>, &TlcParams::sold_switch>(
          {.doc = "SOLD at a path switch: smooth restarts it on the output only where w_e jumps, restart everywhere",
           .source = "library: M31; smooth measured better on fillets, docs/routes.md"}),
      choice<all_values<SpeedSource>, &TlcParams::speed_source>(
          {.doc = "the U of the TLC family's drift terms and cross-track rate: `design` U_n (controller.model.speed) "
                  "or `measured` U(t), the speed over ground (M75-M76)",
           .source = "the paper: design"}),
      number<&TlcParams::command_we>({.unit = "rad",
                                      .range = signed_angle_range,
                                      .doc = "command w_e*; 0 is path following",
                                      .source = "paper section 3.2"}),
      section<&TlcParams::model>({.doc = "the controller's design model, keys `K`, `T`, `alpha`, `speed`"},
                                 "the vessel", "as `vessel`"),
  };
}

/// The TLC law at one instant: everything that the command and the observers' rates need.
/// Generic over the scalar (core/lanes.hpp); TlcTerms is the double form.
template <class T>
struct BasicTlcTerms {
  T output_we;            ///< w_e [rad] (M5)
  T nominal_we;           ///< w̄_e = s1 [rad]
  T nominal_rate;         ///< r̄ [rad/s] (M10)
  T nominal_control;      ///< Ū [rad] (M11)
  T stabilising_control;  ///< Ũ [rad] (M14)
  T error_we;             ///< e1 = w_e - w̄_e [rad] (M12)
  T error_rate;           ///< e2 = r - r̄ [rad/s] (M12)
  T drift_we;             ///< h(w_e, y) at the measured state [rad/s] (M7)
  T sold_acceleration;    ///< s2' [rad/s^2] (M9)
};
using TlcTerms = BasicTlcTerms<double>;

/// What a stage of Tlc or NdoTlc evaluates: the command and the TLC terms it was made of.
template <class T>
struct BasicTlcEvaluation {
  BasicControlOutput<T> output;
  BasicTlcTerms<T> terms;
};
using TlcEvaluation = BasicTlcEvaluation<double>;

/// The TLC law's per-stage arithmetic (model.md M5-M14, paper eq. 27-34), generic over the
/// scalar: TlcLaw is its double form (built from validated TlcParams); its lane form is
/// packed from N laws (core/lanes.hpp), each lane the double computation of its case.
template <class T>
class TlcLawKernel {
 public:
  /// Evaluates model.md M5-M14 (paper eq. 27-34) at measurement `m` and SOLD state (s1, s2),
  /// with sin(m.heading) and an atan supplied by the closed loop, which has them
  /// (core/signals.hpp): each stage computes each libm call once. Always inlined: it is
  /// each stage's core, and a call would return its nine terms through memory.
  [[nodiscard, gnu::always_inline]] BasicTlcTerms<T> evaluate(const BasicMeasurement<T>& m,
                                                              const BasicSharedTerms<T>& shared, T s1,
                                                              T s2) const noexcept {
    const T sin_heading = shared.sin_heading;
    const T atan_ky = shared.atan(redefinition_.gain * m.cross_track);
    const T output_we = m.heading + atan_ky;
    const T nominal_heading = s1 - atan_ky;
    // U of M75: the design's U_n (the paper) or the measured speed over ground.
    const T speed = speed_of(m);
    const typename BasicOutputRedefinition<T>::Drift nominal =
        redefinition_.drift_at_heading(nominal_heading, m.cross_track, m.curvature, speed);
    const T sold_acceleration = sold_.acceleration(s1, s2, command_we_);

    // Nominal trajectory by inverting the first row of (M7): r̄ = w̄_e' - h(w̄_e, y), with the
    // measured y exogenous, its rate y' = U sin(psi) (M10).
    const T cross_track_rate = speed * sin_heading;  // M76
    // h at X (M7, M30) from the nominal's k U / (1 + (k y)^2) and kappa U / (1 - kappa y): the
    // same y, so one division serves both.
    const T measured_drift =
        select(m.curvature != 0.0, nominal.scale * sin_heading - nominal.curvature_scale * shared.cos_heading,
               nominal.scale * sin_heading);
    const T nominal_rate = s2 - nominal.h;
    const T nominal_rate_dot = sold_acceleration - nominal.dh_dwe * s2 - nominal.dh_dy * cross_track_rate;
    const T nominal_control = (nominal_rate_dot - yaw_drift(nominal_rate)) * inv_b_;  // M11

    // LTV stabiliser in canonical coordinates z = (e1, a11 e1 + e2) (M12-M14).
    const T a11 = nominal.dh_dwe;
    const T a2 = -(1.0 + 3.0 * alpha_ * nominal_rate * nominal_rate) * inv_T_;
    const T a21 = -a11 * a2;
    const T a22 = a11 + a2;
    const T error_we = output_we - s1;
    const T error_rate = m.yaw_rate - nominal_rate;
    const T z2 = a11 * error_we + error_rate;
    const T stabilising_control = (-(tau1_ + a21) * error_we - (tau2_ + a22) * z2) * inv_b_;

    return BasicTlcTerms<T>{output_we, s1,         nominal_rate,   nominal_control,  stabilising_control,
                            error_we,  error_rate, measured_drift, sold_acceleration};
  }

  /// The U [m/s] of the law at measurement `m` (M75): the design model's U_n, or with
  /// `speed_source: measured` the measured speed over ground m.speed.
  [[nodiscard]] T speed_of(const BasicMeasurement<T>& m) const noexcept {
    return select(measured_speed_ != 0.0, m.speed, redefinition_.speed);
  }

  /// f2(r) = -(r + alpha r^3)/T of the design model [rad/s^2] (M3).
  [[nodiscard]] T yaw_drift(T r) const noexcept { return -(r + alpha_ * r * r * r) * inv_T_; }
  /// b = K/T of the design model [1/s^2].
  [[nodiscard]] T rudder_effectiveness() const noexcept { return b_; }
  /// 1/b [s^2].
  [[nodiscard]] T inverse_rudder_effectiveness() const noexcept { return inv_b_; }
  /// tau1 = omega_n^2 [1/s^2] and tau2 = 2 zeta omega_n [1/s] of A_cl (M13).
  [[nodiscard]] T tau1() const noexcept { return tau1_; }
  [[nodiscard]] T tau2() const noexcept { return tau2_; }
  [[nodiscard]] const BasicOutputRedefinition<T>& redefinition() const noexcept { return redefinition_; }

 protected:
  BasicOutputRedefinition<T> redefinition_;
  BasicSold<T> sold_;
  T command_we_ = 0.0;      ///< w_e* [rad]
  T alpha_ = 0.0;           ///< the design model's alpha [s^2/rad^2]
  T measured_speed_ = 0.0;  ///< 1 with speed_source measured, 0 with design (M75)
  T b_ = 1.0, inv_b_ = 1.0, inv_T_ = 1.0, tau1_ = 1.0, tau2_ = 1.0;

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{
      &TlcLawKernel::redefinition_,   &TlcLawKernel::sold_, &TlcLawKernel::command_we_, &TlcLawKernel::alpha_,
      &TlcLawKernel::measured_speed_, &TlcLawKernel::b_,    &TlcLawKernel::inv_b_,      &TlcLawKernel::inv_T_,
      &TlcLawKernel::tau1_,           &TlcLawKernel::tau2_};
};

/// The TLC law without state: evaluated on a measurement and a SOLD state (s1, s2).
class TlcLaw : public TlcLawKernel<double> {
 public:
  /// @throws ParameterError if `params` is invalid.
  explicit TlcLaw(const TlcParams& params) : TlcLaw(Validated<TlcParams>(params)) {}
  /// From parameters already checked (make_controller, the observers' constructors): no
  /// second check.
  explicit TlcLaw(const Validated<TlcParams>& params);

  using TlcLawKernel::evaluate;
  /// Evaluates model.md M5-M14 (paper eq. 27-34) at measurement `m` and SOLD state.
  [[nodiscard]] TlcTerms evaluate(const Measurement& m, double s1, double s2) const noexcept {
    return evaluate(m, shared_terms(m), s1, s2);
  }
  /// The closed loop's shared terms of `m` as this law takes them (the atan of k y).
  [[nodiscard]] SharedTerms shared_terms(const Measurement& m) const noexcept {
    return SharedTerms::of(m, redefinition_.gain);
  }

  [[nodiscard]] const TlcParams& params() const noexcept { return params_; }

  /// SOLD state after a path switch (model.md M31): restarted on the vessel's output,
  /// s1 = w_e and s2 = w_e' = r + h(w_e, y, kappa) in the new path's frame `after`, so that
  /// both tracking errors e1 = w_e - s1 and e2 = r - r̄ are zero just after the switch and
  /// the jump of w_e is not taken as an error to correct at once.
  [[nodiscard]] std::array<double, 2> restarted_sold(const Measurement& after) const noexcept {
    const double output_we = redefinition_.output(after.cross_track, after.heading);
    const double rate =
        after.yaw_rate +
        redefinition_.drift_at_heading(after.heading, after.cross_track, after.curvature, speed_of(after)).h;
    return {output_we, rate};
  }

  /// The SOLD after a path switch from `before` to `after` (M31). With `sold_switch` smooth,
  /// at a transition where the frame is continuous (heading error and cross-track equal to
  /// round-off: a fillet's line/arc boundary, a collinear corner) it carries over, shifted by
  /// the change of w_e (round-off), so the nominal rate s2 stays and r̄ = s2 - h takes the new
  /// curvature at once; otherwise, and always with `restart`, restarted_sold(after).
  [[nodiscard]] std::array<double, 2> switched_sold(const std::array<double, 2>& sold, const Measurement& before,
                                                    const Measurement& after) const noexcept {
    const bool continuous =
        std::abs(ssa(after.heading - before.heading)) <= 1e-9 &&
        std::abs(after.cross_track - before.cross_track) <= 1e-9 * (1.0 + std::abs(before.cross_track));
    if (params_.sold_switch == SoldSwitch::restart || !continuous) return restarted_sold(after);
    return {sold[0] + redefinition_.output(after.cross_track, after.heading) -
                redefinition_.output(before.cross_track, before.heading),
            sold[1]};
  }

  /// SOLD state at the first measurement: s1 = w_e(0) or w_e*, s2 = 0 (see SoldStart).
  [[nodiscard]] std::array<double, 2> initial_sold(const Measurement& m) const noexcept {
    const double s1 = params_.sold_start == SoldStart::output ? redefinition_.output(m.cross_track, m.heading)
                                                               : params_.command_we;
    return {s1, 0.0};
  }

 private:
  TlcParams params_;
};

/// The TLC family's law as each controller's kernel holds it: TlcLaw (its parameters and
/// switching rules) in the double form, its per-stage part in the lane form.
template <class T>
using TlcLawOf = std::conditional_t<std::is_same_v<T, double>, TlcLaw, TlcLawKernel<T>>;

/// Plain TLC's per-stage arithmetic (paper eq. 34: U = Ū + Ũ), generic over the scalar: Tlc
/// is its double form; the lane form is packed from N Tlc (core/lanes.hpp).
template <class T>
class TlcKernel {
 public:
  using State = std::array<T, 2>;
  using Evaluation = BasicTlcEvaluation<T>;

  /// The lane form, filled by pack_lane (core/lanes.hpp).
  TlcKernel() = default;
  explicit TlcKernel(const TlcLawOf<T>& law) : law_(law) {}

  /// evaluate() with the closed loop's shared terms (see TlcLawKernel::evaluate).
  [[nodiscard, gnu::always_inline]] Evaluation evaluate(const BasicMeasurement<T>& m, const BasicSharedTerms<T>& shared,
                                                        const State& s) const noexcept {
    const BasicTlcTerms<T> t = law_.evaluate(m, shared, s[0], s[1]);
    return {BasicControlOutput<T>{t.nominal_control + t.stabilising_control, t.output_we, t.nominal_we, 0.0}, t};
  }
  [[nodiscard]] State derivative(const BasicMeasurement<T>& /*m*/, const State& s, const Evaluation& e,
                                 T /*applied_rudder*/) const noexcept {
    return {s[1], e.terms.sold_acceleration};
  }
  void constrain(State& /*s*/) const noexcept {}

 protected:
  TlcLawOf<T> law_;

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&TlcKernel::law_};
};

/// Plain TLC (paper eq. 34): U = Ū + Ũ. State: the SOLD (s1, s2). The continuous-time law;
/// Sampled<Tlc> (control/sampled.hpp) runs it in a real-time loop.
class Tlc : public TlcKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = TlcKernel<S>;
  using Params = TlcParams;
  static constexpr std::string_view name = "tlc";
  static constexpr std::string_view display_name = "TLC";
  /// ns per RK4 step this controller adds to a vessel's (output/cost.hpp): the largest
  /// measured difference over the registered vessels (docs/reliability.md section 17) times
  /// 1.25, rounded up to 50 ns, so that the estimate errs long.
  static constexpr double step_cost_ns = 500.0;
  /// Whether it estimates the disturbance (ControlOutput::disturbance_estimate is eta_hat).
  static constexpr bool estimates_disturbance = false;

  /// @throws ParameterError if `params` is invalid.
  explicit Tlc(const TlcParams& params) : Tlc(Validated<TlcParams>(params)) {}
  /// From parameters already checked (make_controller): no second check.
  explicit Tlc(const Validated<TlcParams>& params) : TlcKernel(TlcLaw(params)) {}

  /// The RK4 step bound of the TLC family's modes: the PD-eigenvalues, the SOLD's double pole
  /// and the path mode k U_n (model.md section 5.1); `params` must be valid.
  [[nodiscard]] static StepBound step_bound(const TlcParams& params) noexcept;

  // Continuous-time interface: the simulator integrates State with the plant (RK4 stages).
  [[nodiscard]] State initial_state(const Measurement& m) const noexcept { return law_.initial_sold(m); }
  using TlcKernel::evaluate;
  [[nodiscard]] Evaluation evaluate(const Measurement& m, const State& s) const noexcept {
    return evaluate(m, law_.shared_terms(m), s);
  }
  /// At a path switch the SOLD restarts on the vessel's output in the new frame, or carries
  /// over where the frame is continuous (TlcLaw::switched_sold, M31).
  void on_path_switch(State& s, const Measurement& before, const Measurement& after) const noexcept {
    s = law_.switched_sold(s, before, after);
  }

  [[nodiscard]] const TlcLaw& law() const noexcept { return law_; }
};

}  // namespace trackline
