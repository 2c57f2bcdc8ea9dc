#pragma once
/// @file
/// The lumped yaw-channel uncertainty eta(t) = c + sum_i A_i sin(omega_i t + phi_i)
/// (model.md M4; the paper's cases 1-3, eq. 65-66, are instances).

#include <cmath>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "trackline/core/fields.hpp"
#include "trackline/core/lanes.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

/// One sinusoidal component of eta.
struct SineComponent {
  double amplitude = 0.0;  ///< A [rad/s^2], finite (any sign)
  double frequency = 0.0;  ///< omega [rad/s], finite and >= 0 (a negative omega is -A, -phi)
  double phase = 0.0;      ///< phi [rad], finite
};

/// SineComponent's fields (core/fields.hpp): the keys of an item of `disturbance.sine`.
[[nodiscard]] constexpr auto fields(std::type_identity<SineComponent>) noexcept {
  return std::tuple{
      number<&SineComponent::amplitude>({.unit = "rad/s²", .range = Range::finite(), .doc = "amplitude A"}),
      number<&SineComponent::frequency>({.unit = "rad/s",
                                         .range = Range::nonnegative(),
                                         .doc = "angular frequency ω",
                                         .extra_rule = "; ω · `simulation.step` < π (resolved: it aliases otherwise)"}),
      number<&SineComponent::phase>({.unit = "rad", .range = signed_angle_range, .doc = "phase φ"}),
  };
}

/// Parameters of eta(t). Setup may allocate (the list); evaluation never does.
struct DisturbanceParams {
  double constant = 0.0;            ///< c [rad/s^2], finite (any sign)
  std::vector<SineComponent> sine;  ///< any number of components, each in SineComponent's ranges

  /// True when eta(t) is not identically zero: a constant part or a sine with an amplitude.
  [[nodiscard]] bool acts() const noexcept {
    if (constant != 0.0) return true;
    for (const SineComponent& s : sine)
      if (s.amplitude != 0.0) return true;
    return false;
  }

  /// Throws `ParameterError` naming `where`.constant or `where`.sine[i].field unless every
  /// value is finite and every frequency >= 0.
  void validate(const char* where = "disturbance") const;
};

/// DisturbanceParams' fields (core/fields.hpp): the scenario's `disturbance` section.
[[nodiscard]] constexpr auto fields(std::type_identity<DisturbanceParams>) noexcept {
  return std::tuple{
      number<&DisturbanceParams::constant>(
          {.unit = "rad/s²", .doc = "constant part c", .source = "paper case 1: no disturbance"}),
      list<&DisturbanceParams::sine>({.doc = "the sine components; `[]` for none", .source = "paper case 1"}),
  };
}

/// One sine component's part of eta at t, t + h/2 and t + h (Disturbance::over_step): its
/// phase at t, `frequency` t + `phase`, with one sin/cos, rotated to t + h/2 and t + h by the
/// precomputed cos and sin of omega h/2 and omega h. Generic over the scalar (core/lanes.hpp):
/// the batch engine's lanes add the same terms.
template <class T>
struct SineStepTerms {
  T start, middle, end;  ///< amplitude sin(phase) at t, t + h/2 and t + h [rad/s^2]
};
template <class T>
[[nodiscard, gnu::always_inline]] inline SineStepTerms<T> sine_step_terms(T amplitude, T frequency, T phase, T cos_half,
                                                                          T sin_half, T cos_full, T sin_full,
                                                                          T time) noexcept {
  const auto [s, c] = math::sincos(frequency * time + phase);
  return {amplitude * s, amplitude * (s * cos_half + c * sin_half), amplitude * (s * cos_full + c * sin_full)};
}

/// eta(t), validated once.
class Disturbance {
 public:
  /// @throws ParameterError on a non-finite value or a negative frequency.
  /// `step` [s] > 0 prepares `over_step` for RK4 steps of that length; 0 prepares it for none
  /// (eta(t) alone: such a disturbance is no run's environment, see Environment).
  explicit Disturbance(DisturbanceParams params, double step = 0.0)
      : Disturbance(Validated<DisturbanceParams>(std::move(params)), step) {}
  /// The same from parameters already checked (a validated scenario's `disturbance`): no check.
  explicit Disturbance(const Validated<DisturbanceParams>& params, double step = 0.0);

  /// eta at the three distinct times of an RK4 step [rad/s^2].
  struct StepValues {
    double start;   ///< eta(t)
    double middle;  ///< eta(t + h/2), for stages 2 and 3
    double end;     ///< eta(t + h)
  };

  /// eta at t, t + h/2 and t + h for the step h given at construction, with one sin/cos
  /// per component: the phases at t + h/2 and t + h are those at t rotated by the
  /// precomputed angles omega h/2 and omega h (angle addition; agrees with direct
  /// evaluation to a few ulp, and each step starts again from the exact phase at t).
  [[nodiscard]] StepValues over_step(double time) const noexcept {
    StepValues v{params_.constant, params_.constant, params_.constant};
    for (std::size_t i = 0; i < params_.sine.size(); ++i) {
      const SineComponent& sine = params_.sine[i];
      const Rotation& rot = rotations_[i];
      const SineStepTerms<double> terms = sine_step_terms(sine.amplitude, sine.frequency, sine.phase, rot.cos_half,
                                                          rot.sin_half, rot.cos_full, rot.sin_full, time);
      v.start += terms.start;
      v.middle += terms.middle;
      v.end += terms.end;
    }
    return v;
  }

  /// eta(t) [rad/s^2] at time t [s] (model.md M4).
  [[nodiscard]] double operator()(double time) const noexcept {
    double eta = params_.constant;
    for (const SineComponent& sine : params_.sine)
      eta += sine.amplitude * math::sincos(sine.frequency * time + sine.phase).sin;  // as over_step's
    return eta;
  }

  [[nodiscard]] const DisturbanceParams& params() const noexcept { return params_; }
  /// cos and sin of omega h/2 and omega h of each sine (over_step's rotations).
  struct Rotation {
    double cos_half, sin_half, cos_full, sin_full;  ///< of omega h/2 and omega h
  };
  [[nodiscard]] const std::vector<Rotation>& rotations() const noexcept { return rotations_; }
  /// The step h [s] over_step is prepared for (0: none).
  [[nodiscard]] double step() const noexcept { return step_; }

 private:
  DisturbanceParams params_;
  double step_;
  std::vector<Rotation> rotations_;  ///< one per sine, made at construction
};

}  // namespace trackline
