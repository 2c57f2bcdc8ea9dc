#pragma once
/// @file
/// Fuzzy disturbance observer with adaptive law, projection and robust term, and FDO-TLC
/// (paper eq. 35-54, model.md M17-M19): U = Ū + Ũ - g0 eta_hat - g0 nu, g0 = 1/b.

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "trackline/control/fuzzy.hpp"
#include "trackline/control/lyapunov.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/invariant.hpp"
#include "trackline/core/rk4.hpp"

namespace trackline {

/// FDO parameters.
/// The smallest supported learning rate beta [-] (the lower bound of `controller.fdo.beta`):
/// the robust term Xi/beta (paper eq. 53) is a gain 1/beta; beta = 1e-300 gave a 1e300
/// rudder at once.
inline constexpr double min_fdo_beta = 1e-3;

struct FdoParams {
  /// Observer gain epsilon [1/s]: finite and > 0; 1.6 is calibrated to Table 2 (see
  /// docs/reproduction.md); the paper prints 4.
  double epsilon = 1.6;
  /// Learning rate beta [-] (paper section 5): finite and > 0, 1/beta finite. sqrt(beta)
  /// sets the adaptive loop's speed and so the RK4 step bound (model.md section 5.1).
  double beta = 1000.0;
  /// Projection radius M_theta on ||theta|| [rad/s^2]: finite and > 0, M_theta^2 finite and
  /// > 0; the paper gives no value. 10 never acts in the paper's cases (docs/reproduction.md).
  double theta_bound = 10.0;
  /// Weight Q = q I of the Lyapunov equation for P [-] (paper section 5: Q = I): finite and
  /// > 0, with P (M19) finite.
  double lyapunov_weight = 1.0;
  FuzzyParams fuzzy;  ///< memberships (paper eq. 63), FuzzyParams ranges

  /// Throws `ParameterError` naming `where`.field unless every field is in its range above
  /// (P's finiteness is checked where omega_n and zeta are known: FdoTlcParams, ControllerParams).
  void validate(const char* where = "controller.fdo") const;
};

/// FdoParams' fields (core/fields.hpp): `controller.fdo.epsilon`, ..., with FuzzyParams' keys.
[[nodiscard]] constexpr auto fields(std::type_identity<FdoParams>) noexcept {
  return std::tuple{
      number<&FdoParams::epsilon>({.unit = "1/s",
                                   .range = Range::positive(),
                                   .doc = "observer gain ε, paper eq. 40",
                                   .source = "calibrated to Table 2; the paper prints 4"}),
      number<&FdoParams::beta>(
          {.unit = "–",
           .range = Range::at_least(min_fdo_beta)
                        .because_below("the robust term Xi/beta is a gain 1/beta on the Lyapunov error, too high to "
                                       "resolve below that"),
           .doc = "learning rate β of the adaptive law, paper eq. 54",
           .source = "paper section 5",
           .extra_rule = " (the robust term Ξ/β is a gain 1/β)"}),
      number<&FdoParams::theta_bound>({.unit = "rad/s²",
                                       .range = Range::positive(),
                                       .doc = "projection radius M_θ on ‖θ‖",
                                       .source = "not in the paper; never acts in the paper's cases"}),
      number<&FdoParams::lyapunov_weight>({.unit = "–",
                                           .range = Range::positive(),
                                           .doc = "q of Q = q I for P, M19",
                                           .source = "paper section 5: Q = I"}),
      embed<&FdoParams::fuzzy>(),
  };
}

/// FDO-TLC parameters (TLC's shared parameters plus the FDO's).
struct FdoTlcParams {
  TlcParams tlc;
  FdoParams fdo;
  /// Throws `ParameterError` naming `where`.field (`where`.fdo.field) unless both are valid
  /// and P (M19) is finite.
  void validate(const char* where = "controller") const;
  /// The rule across the two sections, for a caller that validated each already
  /// (ControllerParams::validate): P (M19) is finite.
  void validate_across_sections(const char* where = "controller") const;
  /// P of the Lyapunov equation P A_cl + A_cl^T P = -q I (M19), solved numerically: the one
  /// P that the observer's robust term, the validation and the step bound use. `tlc` and
  /// `fdo` must be valid.
  [[nodiscard]] Matrix2 lyapunov_matrix() const;
};

/// The fuzzy basis as each FDO-TLC kernel holds it: FuzzyBasis in the double form, its
/// per-stage part in the lane form.
template <class T>
using FuzzyBasisOf = std::conditional_t<std::is_same_v<T, double>, FuzzyBasis, FuzzyKernel<T>>;

/// FDO-TLC's per-stage arithmetic (the observer, the adaptive law and the command, M17-M19
/// on the TLC law), generic over the scalar: FdoTlc is its double form; the lane form is
/// packed from N FdoTlc (core/lanes.hpp), each lane the double computation of its case.
template <class T>
class FdoTlcKernel {
 public:
  static constexpr std::size_t rules = FuzzyKernel<T>::rules;
  static constexpr std::size_t theta_offset = 4;
  static constexpr std::size_t state_size = theta_offset + rules;
  /// Relative band on ||theta||^2 inside which theta counts as on the projection boundary.
  static constexpr double boundary_tolerance = 1e-12;
  using State = std::array<T, state_size>;
  struct Evaluation {
    BasicControlOutput<T> output;
    BasicTlcTerms<T> terms;
    typename FuzzyKernel<T>::Factors basis;  ///< vartheta(w_e, r) as its two factors (M17); basis(rule)
    T lyapunov_error;                        ///< Xi = Theta^T P e [rad/s] (M19)
  };

  /// The lane form, filled by pack_lane (core/lanes.hpp).
  FdoTlcKernel() = default;
  FdoTlcKernel(const TlcLawOf<T>& law, const FuzzyBasisOf<T>& basis) : law_(law), basis_(basis) {}

  /// eta_hat = theta^T vartheta, nu = Xi / beta (M18-M19, paper eq. 48, 53), with the closed
  /// loop's shared terms (see TlcLawKernel::evaluate).
  [[nodiscard, gnu::always_inline]] Evaluation evaluate(const BasicMeasurement<T>& m, const BasicSharedTerms<T>& shared,
                                                        const State& s) const noexcept {
    using Basis = FuzzyKernel<T>;
    const BasicTlcTerms<T> t = law_.evaluate(m, shared, s[0], s[1]);
    const typename Basis::Grades first = basis_.grades(t.output_we);
    const typename Basis::Grades second = basis_.grades(m.yaw_rate);
    // eta_hat = theta^T vartheta, from the scaled grades and then normalised (one product).
    const T estimate =
        weighted_sum(s.data() + theta_offset, first.scaled, second.scaled) * (first.inverse_sum * second.inverse_sum);
    const T lyapunov_error = p21_ * t.error_we + p22_ * t.error_rate;
    const T robust = lyapunov_error * inv_beta_;
    const T rudder =
        t.nominal_control + t.stabilising_control - (estimate + robust) * law_.inverse_rudder_effectiveness();
    // Built whole, in place (a default-built Evaluation is zeroed first: ControlOutput's
    // members have initialisers).
    return Evaluation{BasicControlOutput<T>{rudder, t.output_we, t.nominal_we, estimate}, t,
                      typename Basis::Factors{first.normalised(), second.normalised()}, lyapunov_error};
  }

  /// Observer (paper eq. 40): xi' = eps (X - xi) + f(X) + g1 delta + Theta eta_hat;
  /// adaptive law (paper eq. 54): theta' = beta (chi_2 + Xi) vartheta, with the outward
  /// radial component removed on ||theta|| >= M_theta (M18).
  [[nodiscard]] State derivative(const BasicMeasurement<T>& m, const State& s, const Evaluation& e,
                                 T applied_rudder) const noexcept {
    constexpr std::size_t sets = FuzzyKernel<T>::sets_per_input;
    State d;
    d[0] = s[1];
    d[1] = e.terms.sold_acceleration;
    const T r = m.yaw_rate;
    const T chi2 = r - s[3];
    d[2] = epsilon_ * (e.terms.output_we - s[2]) + r + e.terms.drift_we;
    d[3] = epsilon_ * chi2 + law_.yaw_drift(r) + law_.rudder_effectiveness() * applied_rudder +
           e.output.disturbance_estimate;
    const T gain = beta_ * (chi2 + e.lyapunov_error);
    for (std::size_t i = 0; i < sets; ++i) {
      const T row = gain * e.basis.first[i];
      for (std::size_t j = 0; j < sets; ++j) d[theta_offset + i * sets + j] = row * e.basis.second[j];
    }
    // The radial rate theta^T theta' = gain theta^T vartheta = gain eta_hat costs nothing; the
    // norm is needed only when it points outward (lane by lane).
    const T outward = gain * e.output.disturbance_estimate;
    const auto outward_lanes = outward > 0.0;
    if (any(outward_lanes)) {
      const T norm2 = dot<rules>(s.data() + theta_offset, s.data() + theta_offset);
      // "On the boundary" allows for round-off: constrain() can leave ||theta||^2 an ulp below M^2.
      const auto on_boundary = outward_lanes && norm2 >= theta_bound_squared_ * (1.0 - boundary_tolerance);
      if (any(on_boundary)) {
        const T c = outward / norm2;
        for (std::size_t i = 0; i < rules; ++i)
          d[theta_offset + i] = select(on_boundary, d[theta_offset + i] - c * s[theta_offset + i], d[theta_offset + i]);
      }
    }
    return d;
  }

  /// Pulls theta back onto the ball ||theta|| <= M_theta after a finite step has overshot it.
  void constrain(State& s) const noexcept {
    const T norm2 = dot<rules>(s.data() + theta_offset, s.data() + theta_offset);
    const auto outside = norm2 > theta_bound_squared_;
    if (any(outside)) {
      using std::sqrt;  // and trackline's for lanes, by argument-dependent lookup
      const T scale = theta_bound_ / sqrt(norm2);
      for (std::size_t i = 0; i < rules; ++i)
        s[theta_offset + i] = select(outside, s[theta_offset + i] * scale, s[theta_offset + i]);
    }
  }

 protected:
  using Grades7 = std::array<T, FuzzyKernel<T>::sets_per_input>;
  /// sum_ij a_i theta_ij b_j = sum_j b_j (sum_i a_i theta_ij) for the 7x7 theta (row i,
  /// column j): the inner sums run across j in vectors, and both sums are pairwise trees,
  /// which keeps the estimate, on every stage's critical path, a short chain.
  [[nodiscard, gnu::always_inline]] static T weighted_sum(const T* theta, const Grades7& a, const Grades7& b) noexcept {
    constexpr std::size_t n = FuzzyKernel<T>::sets_per_input;
    T column[n];
    for (std::size_t j = 0; j < n; ++j) {
      const T* t = theta + j;
      column[j] = ((a[0] * t[0] + a[1] * t[n]) + (a[2] * t[2 * n] + a[3] * t[3 * n])) +
                  ((a[4] * t[4 * n] + a[5] * t[5 * n]) + a[6] * t[6 * n]);
    }
    return ((column[0] * b[0] + column[1] * b[1]) + (column[2] * b[2] + column[3] * b[3])) +
           ((column[4] * b[4] + column[5] * b[5]) + column[6] * b[6]);
  }

  TlcLawOf<T> law_;
  FuzzyBasisOf<T> basis_;
  T epsilon_ = 1.0, beta_ = 1.0, inv_beta_ = 1.0, theta_bound_ = 1.0, theta_bound_squared_ = 1.0, p21_ = 0.0,
    p22_ = 0.0;

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&FdoTlcKernel::law_,
                                         &FdoTlcKernel::basis_,
                                         &FdoTlcKernel::epsilon_,
                                         &FdoTlcKernel::beta_,
                                         &FdoTlcKernel::inv_beta_,
                                         &FdoTlcKernel::theta_bound_,
                                         &FdoTlcKernel::theta_bound_squared_,
                                         &FdoTlcKernel::p21_,
                                         &FdoTlcKernel::p22_};
};

/// TLC plus the fuzzy disturbance observer. State: SOLD (s1, s2), observer xi (2), theta (49).
class FdoTlc : public FdoTlcKernel<double> {
 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = FdoTlcKernel<S>;
  using Params = FdoTlcParams;
  static constexpr std::string_view name = "fdo-tlc";
  static constexpr std::string_view display_name = "FDO-TLC";
  /// ns per RK4 step this controller adds to a vessel's (output/cost.hpp): the largest
  /// measured difference over the registered vessels (docs/reliability.md section 17) times
  /// 1.25, rounded up to 50 ns, so that the estimate errs long.
  static constexpr double step_cost_ns = 1200.0;
  /// Its stage (the 49 weights' rates, the fuzzy basis) is about 14 KB of code: the runner
  /// calls it rather than inlining four copies (inlines_rk4_stages, control/controller.hpp).
  static constexpr bool inline_rk4_stages = false;
  /// Whether it estimates the disturbance (ControlOutput::disturbance_estimate is eta_hat).
  static constexpr bool estimates_disturbance = true;

  /// @throws ParameterError if `params` is invalid.
  explicit FdoTlc(const FdoTlcParams& params) : FdoTlc(Validated<FdoTlcParams>(params)) {}
  /// From parameters already checked (make_controller): no second check.
  explicit FdoTlc(const Validated<FdoTlcParams>& params);

  /// The TLC family's step bound (Tlc::step_bound) tightened by the observer pole epsilon and
  /// the adaptive loop s^2 + eps s + beta (1 + P22) at |vartheta| = 1 (model.md section 5.1);
  /// `params` must be valid.
  [[nodiscard]] static StepBound step_bound(const FdoTlcParams& params) noexcept;

  /// xi(0) = X(0) = (w_e(0), r(0)), theta(0) = 0 (docs/reproduction.md).
  [[nodiscard]] State initial_state(const Measurement& m) const noexcept {
    State s{};
    const auto sold = law_.initial_sold(m);
    s[0] = sold[0];
    s[1] = sold[1];
    s[2] = sold[0];
    s[3] = m.yaw_rate;
    return s;
  }

  using FdoTlcKernel::evaluate;
  [[nodiscard]] Evaluation evaluate(const Measurement& m, const State& s) const noexcept {
    return evaluate(m, law_.shared_terms(m), s);
  }

  /// At a path switch (M31) the SOLD restarts on the vessel's output, and the observer's xi1
  /// moves by the jump of w_e, so that chi1 = w_e - xi1 is continuous; xi2 and theta carry
  /// over (the estimate theta^T vartheta(w_e, r) then changes through the basis alone).
  void on_path_switch(State& s, const Measurement& before, const Measurement& after) const noexcept {
    const auto sold = law_.switched_sold({s[0], s[1]}, before, after);
    const OutputRedefinition& o = law_.redefinition();
    s[2] += o.output(after.cross_track, after.heading) - o.output(before.cross_track, before.heading);
    s[0] = sold[0];
    s[1] = sold[1];
  }

  /// FDO-TLC's own invariant (docs/reliability.md): the adaptive weights stay in their ball
  /// ||theta|| <= M_theta (M18). The finiteness of every state is checked by the harness.
  [[nodiscard]] std::optional<InvariantViolation> state_violation(const State& s) const noexcept {
    const double norm2 = dot<rules>(s.data() + theta_offset, s.data() + theta_offset);
    if (norm2 > theta_bound_squared_ * (1.0 + invariant_slack))
      return InvariantViolation{"||theta|| <= controller.fdo.theta_bound", std::sqrt(norm2), theta_bound_};
    return std::nullopt;
  }

  /// |eta_hat| <= M_theta (Cauchy-Schwarz with ||vartheta|| <= 1, M17-M18).
  [[nodiscard]] std::optional<InvariantViolation> output_violation(const ControlOutput& out) const noexcept {
    if (std::abs(out.disturbance_estimate) > theta_bound_ * (1.0 + invariant_slack))
      return InvariantViolation{"|eta_hat| <= controller.fdo.theta_bound", out.disturbance_estimate, theta_bound_};
    return std::nullopt;
  }

  [[nodiscard]] const TlcLaw& law() const noexcept { return law_; }
  /// P of the Lyapunov equation (M19), constant because A_cl is constant in z coordinates.
  [[nodiscard]] const Matrix2& lyapunov_matrix() const noexcept { return lyapunov_; }
  /// M_theta: the radius of theta's ball (M18).
  [[nodiscard]] double theta_bound() const noexcept { return theta_bound_; }

 private:
  Matrix2 lyapunov_;
};

}  // namespace trackline
