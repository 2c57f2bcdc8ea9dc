#pragma once
/// @file
/// The lumped yaw-channel uncertainty eta(t) = c + sum_i A_i sin(omega_i t + phi_i)
/// (model.md M4; the paper's cases 1-3, eq. 65-66, are instances).

#include <cmath>
#include <vector>

namespace trackline {

/// One sinusoidal component of eta.
struct SineComponent {
  double amplitude = 0.0;  ///< A [rad/s^2]
  double frequency = 0.0;  ///< omega [rad/s]
  double phase = 0.0;      ///< phi [rad]
};

/// Parameters of eta(t). Setup may allocate (the list); evaluation never does.
struct DisturbanceParams {
  double constant = 0.0;             ///< c [rad/s^2]
  std::vector<SineComponent> sines;  ///< any number of components

  /// Throws `ParameterError` unless every value is finite and every frequency >= 0.
  void validate(const char* where = "disturbance") const;
};

/// eta(t), validated once.
class Disturbance {
 public:
  /// @throws ParameterError on a non-finite value or a negative frequency.
  explicit Disturbance(DisturbanceParams params);

  /// eta(t) [rad/s^2] at time t [s] (model.md M4).
  [[nodiscard]] double operator()(double time) const noexcept {
    double eta = params_.constant;
    for (const SineComponent& sine : params_.sines) eta += sine.amplitude * std::sin(sine.frequency * time + sine.phase);
    return eta;
  }

  [[nodiscard]] const DisturbanceParams& params() const noexcept { return params_; }

 private:
  DisturbanceParams params_;
};

}  // namespace trackline
