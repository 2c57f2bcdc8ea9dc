#pragma once
/// @file
/// Nonlinear disturbance observer on the yaw channel (Chen et al. 2000 kind, paper section 5
/// item 2, model.md M16) and NDO-TLC: U = Ū + Ũ - eta_hat / b.

#include <array>
#include <cmath>

#include "trackline/control/tlc.hpp"

namespace trackline {

/// NDO parameters: p(r) = c (r + r^3/3), l(r) = dp/dr = c (1 + r^2) (paper section 5: c = 1).
struct NdoParams {
  /// c [1/s]: finite and > 0; the observer's bandwidth near r = 0 (paper section 5). Its pole
  /// -c bounds the RK4 step (model.md section 5.1).
  double gain = 1.0;
};

/// NdoParams' fields (core/fields.hpp): `controller.ndo.gain`.
[[nodiscard]] constexpr auto fields(std::type_identity<NdoParams>) noexcept {
  return std::tuple{number<&NdoParams::gain>({.unit = "1/s",
                                              .range = Range::positive(),
                                              .doc = "NDO gain c of p(r) = c (r + r³/3), M16",
                                              .source = "paper section 5"})};
}

/// NDO-TLC parameters. The natural frequency default is 3 rad/s (calibrated to Table 2, see
/// docs/reproduction.md); the paper prints 2 rad/s.
struct NdoTlcParams {
  TlcParams tlc;
  NdoParams ndo;
  /// Throws `ParameterError` naming `where`.field (`where`.ndo.gain) unless both are valid.
  void validate(const char* where = "controller") const;
};

/// NDO-TLC's per-stage arithmetic (model.md M16 on the TLC law), generic over the scalar:
/// NdoTlc is its double form; the lane form is packed from N NdoTlc (core/lanes.hpp).
template <class T>
class NdoTlcKernel {
 public:
  using State = std::array<T, 3>;
  using Evaluation = BasicTlcEvaluation<T>;

  /// The lane form, filled by pack_lane (core/lanes.hpp).
  NdoTlcKernel() = default;
  NdoTlcKernel(const TlcLawOf<T>& law, T gain) : law_(law), gain_(gain) {}

  /// evaluate() with the closed loop's shared terms (see TlcLawKernel::evaluate).
  [[nodiscard, gnu::always_inline]] Evaluation evaluate(const BasicMeasurement<T>& m, const BasicSharedTerms<T>& shared,
                                                        const State& s) const noexcept {
    const BasicTlcTerms<T> t = law_.evaluate(m, shared, s[0], s[1]);
    const T estimate = s[2] + observer_function(m.yaw_rate);
    const T rudder = t.nominal_control + t.stabilising_control - estimate * law_.inverse_rudder_effectiveness();
    return {BasicControlOutput<T>{rudder, t.output_we, t.nominal_we, estimate}, t};
  }
  /// z' = -l (z + p) - l (f2(r) + b delta), with the rudder actually applied (M16).
  [[nodiscard]] State derivative(const BasicMeasurement<T>& m, const State& s, const Evaluation& e,
                                 T applied_rudder) const noexcept {
    const T r = m.yaw_rate;
    const T l = gain_ * (1.0 + r * r);
    const T model_rate = law_.yaw_drift(r) + law_.rudder_effectiveness() * applied_rudder;
    return {s[1], e.terms.sold_acceleration, -l * (e.output.disturbance_estimate + model_rate)};
  }
  void constrain(State& /*s*/) const noexcept {}

 protected:
  /// p(r) = c (r + r^3/3) [rad/s^2 * s] (M16).
  [[nodiscard]] T observer_function(T r) const noexcept { return gain_ * (r + r * r * r / 3.0); }

  TlcLawOf<T> law_;
  T gain_ = 1.0;  ///< c [1/s]

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&NdoTlcKernel::law_, &NdoTlcKernel::gain_};
};

/// TLC plus the NDO. State: (s1, s2, z) with eta_hat = z + p(r) (model.md M16).
class NdoTlc : public NdoTlcKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = NdoTlcKernel<S>;
  using Params = NdoTlcParams;
  static constexpr std::string_view name = "ndo-tlc";
  static constexpr std::string_view display_name = "NDO-TLC";
  /// ns per RK4 step this controller adds to a vessel's (output/cost.hpp): the largest
  /// measured difference over the registered vessels (docs/reliability.md section 17) times
  /// 1.25, rounded up to 50 ns, so that the estimate errs long.
  static constexpr double step_cost_ns = 550.0;
  /// Whether it estimates the disturbance (ControlOutput::disturbance_estimate is eta_hat).
  static constexpr bool estimates_disturbance = true;

  /// @throws ParameterError if `params` is invalid.
  explicit NdoTlc(const NdoTlcParams& params) : NdoTlc(Validated<NdoTlcParams>(params)) {}
  /// From parameters already checked (make_controller): no second check.
  explicit NdoTlc(const Validated<NdoTlcParams>& params);

  /// The TLC family's step bound (Tlc::step_bound) tightened by the NDO pole c (model.md
  /// section 5.1); `params` must be valid.
  [[nodiscard]] static StepBound step_bound(const NdoTlcParams& params) noexcept;

  /// z(0) = -p(r(0)), so eta_hat(0) = 0.
  [[nodiscard]] State initial_state(const Measurement& m) const noexcept {
    const auto sold = law_.initial_sold(m);
    return {sold[0], sold[1], -observer_function(m.yaw_rate)};
  }
  using NdoTlcKernel::evaluate;
  [[nodiscard]] Evaluation evaluate(const Measurement& m, const State& s) const noexcept {
    return evaluate(m, law_.shared_terms(m), s);
  }
  /// At a path switch the SOLD restarts on the vessel's output (M31); the observer's z
  /// carries over: eta_hat depends on r alone, which does not jump.
  void on_path_switch(State& s, const Measurement& before, const Measurement& after) const noexcept {
    const auto sold = law_.switched_sold({s[0], s[1]}, before, after);
    s[0] = sold[0];
    s[1] = sold[1];
  }

  [[nodiscard]] const TlcLaw& law() const noexcept { return law_; }
};

}  // namespace trackline
