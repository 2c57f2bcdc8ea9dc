#pragma once
/// @file
/// The stochastic sea (model.md section 8, M40-M50): a slowly varying ocean current, the
/// first-order wave response of Fossen's linear wave model and the noise of the sensors, as
/// pure, seeded components with a noexcept, allocation-free evaluation.
///
/// **The held-noise rule (M40).** Every random input is a sequence of samples w_k, one per
/// interval [k Δ, (k+1) Δ) of a length Δ fixed at construction (the simulation step), held
/// constant over its interval. A value at time t = k Δ + s, 0 <= s <= Δ, is then a
/// deterministic function of s and of the interval's state and sample: it does not depend on
/// how many RK4 stages evaluate it, nor on the order of the queries, and the value at s = Δ
/// of interval k is, bit for bit, the value at s = 0 of interval k + 1. Each process is
/// linear with a held input, so it is integrated exactly over an interval (M41, M46) and the
/// step size only changes which random input is drawn, not the accuracy of the integration.
///
/// Each generator owns its own xoshiro256** stream (core/random.hpp); the streams of one
/// SeaProcess are derived from the sections' seeds with case_seed and a fixed stream number
/// per channel (M50), so switching one channel on or off changes no other channel's draws,
/// and a channel whose standard deviation is 0 draws nothing and gives exactly +0.

#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/random.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

// ---- the generators ------------------------------------------------------------------------

/// One held sample per interval (M40): w_k = standard_deviation n_k, n_k standard normal
/// draws of one stream. A standard deviation of 0 draws nothing and holds exactly +0.
class HeldNoise {
 public:
  /// Off: +0 in every interval.
  HeldNoise() noexcept : HeldNoise(Random(0), 0.0) {}
  /// The stream `random` (continued from where it is), standard deviation `standard_deviation`
  /// (finite, >= 0: the owners validate it). Draws w_0.
  HeldNoise(Random random, double standard_deviation) noexcept;
  /// The same from a fresh stream seeded with `seed`.
  HeldNoise(std::uint64_t seed, double standard_deviation) noexcept
      : HeldNoise(Random(seed), standard_deviation) {}

  /// w_k, the sample held over the current interval.
  [[nodiscard]] double value() const noexcept { return value_; }
  /// Moves to the next interval: draws w_{k+1}.
  void advance() noexcept;
  [[nodiscard]] double standard_deviation() const noexcept { return standard_deviation_; }

 private:
  Random random_;
  double standard_deviation_;
  double value_ = 0.0;
};

/// Where a generator's state starts: at 0, or drawn from the stationary distribution of the
/// sampled process (so that the run starts in a sea that is already developed).
enum class Start : std::uint8_t { zero, stationary };

/// First-order Gauss–Markov process x' = -x/τ + w, w held over each interval (M41-M42):
/// x(t_k + s) = e^{-s/τ} x_k + τ (1 - e^{-s/τ}) w_k, exact for 0 <= s <= Δ. The held
/// noise's variance makes the sampled x_k stationary with standard deviation exactly σ:
/// Var w = σ² (1 - a²)/(τ² (1 - a)²), a = e^{-Δ/τ} (M42).
class GaussMarkov {
 public:
  /// Off: x = +0 always.
  GaussMarkov() noexcept = default;
  /// σ = `standard_deviation` [unit of x], τ = `time_constant` [s], Δ = `step` [s], the
  /// noise stream seeded with `seed`; x_0 = 0 or, with Start::stationary, x_0 ~ N(0, σ²)
  /// (the first draw of the stream, before w_0). σ = 0 draws nothing: x = +0 throughout.
  /// @throws ParameterError unless σ is finite and >= 0 and τ and Δ are finite and > 0.
  GaussMarkov(double standard_deviation, double time_constant, double step, std::uint64_t seed,
              Start start = Start::zero);

  /// x(t_k + s) [unit of x] for s in [0, Δ] (M41). s = Δ/2 and s = Δ use the precomputed
  /// exponentials (the same bits as middle() and end()); other s cost one exp and one expm1.
  [[nodiscard]] double value_at(double offset) const noexcept {
    if (offset == 0.0) return x_;
    if (offset == half_step_) return middle();
    if (offset == step_) return end();
    return math::exp(-offset / time_constant_) * x_ -
           time_constant_ * std::expm1(-offset / time_constant_) * noise_.value();
  }
  /// x_k, at the interval's start.
  [[nodiscard]] double start() const noexcept { return x_; }
  /// x(t_k + Δ/2).
  [[nodiscard]] double middle() const noexcept { return decay_half_ * x_ + gain_half_ * noise_.value(); }
  /// x(t_k + Δ) = x_{k+1}.
  [[nodiscard]] double end() const noexcept { return decay_ * x_ + gain_ * noise_.value(); }
  /// w_k [unit of x per s], the held input of the current interval.
  [[nodiscard]] double noise() const noexcept { return noise_.value(); }
  /// Moves to the next interval: x_{k+1} = end(), then draws w_{k+1}.
  void advance() noexcept {
    x_ = end();
    noise_.advance();
  }

  [[nodiscard]] double standard_deviation() const noexcept { return standard_deviation_; }
  [[nodiscard]] double time_constant() const noexcept { return time_constant_; }
  [[nodiscard]] double step() const noexcept { return step_; }
  /// a = e^{-Δ/τ}, the one-step decay.
  [[nodiscard]] double decay() const noexcept { return decay_; }
  /// The standard deviation of w_k [unit of x per s] (M42).
  [[nodiscard]] double noise_standard_deviation() const noexcept { return noise_.standard_deviation(); }

 private:
  double standard_deviation_ = 0.0;
  double time_constant_ = 1.0;
  double step_ = 0.0;
  double half_step_ = 0.0;
  double decay_ = 1.0;       ///< e^{-Δ/τ}
  double decay_half_ = 1.0;  ///< e^{-Δ/(2τ)}
  double gain_ = 0.0;        ///< τ (1 - e^{-Δ/τ}) [s]
  double gain_half_ = 0.0;   ///< τ (1 - e^{-Δ/(2τ)}) [s]
  double x_ = 0.0;
  HeldNoise noise_;
};

/// Fossen's linear wave-response model (Fossen 2021 §10.2.4; M45-M47):
/// y = h(s) w, h(s) = K_w s / (s² + 2 λ ω₀ s + ω₀²), in state space
/// x1' = x2, x2' = -ω₀² x1 - 2 λ ω₀ x2 + K_w w, y = x2, with w held over each interval and
/// integrated exactly (M46): x(t_k + s) = Φ(s) x_k + Γ(s) w_k. The held noise has variance
/// 1/Δ, the held approximation of unit-intensity white noise (M47), so that y's variance
/// tends to K_w²/(4 λ ω₀) as Δ → 0. Any damping λ > 0 is integrated exactly (under-damped,
/// critical and over-damped closed forms); the model is Fossen's for λ < 1 (about 0.1).
class LinearWaveResponse {
 public:
  /// Off: y = +0 always.
  LinearWaveResponse() noexcept = default;
  /// ω₀ = `peak_frequency` [rad/s], λ = `damping`, K_w = `gain` [unit of y s^1/2], Δ =
  /// `step` [s], the stream seeded with `seed`; x_0 = 0 or, with Start::stationary, drawn
  /// from the stationary covariance of the sampled process (two draws before w_0). K_w = 0
  /// draws nothing: y = +0 throughout.
  /// @throws ParameterError unless ω₀, λ and Δ are finite and > 0 and K_w is finite.
  LinearWaveResponse(double peak_frequency, double damping, double gain, double step, std::uint64_t seed,
                     Start start = Start::stationary);

  /// The state (x1 [unit of y s], x2 = y [unit of y]).
  struct State {
    double x1 = 0.0;
    double x2 = 0.0;
  };
  /// Φ(s) and Γ(s) of M46: x(t + s) = Φ(s) x(t) + Γ(s) w for w constant over [t, t + s].
  struct Transition {
    double f11, f12, f21, f22;  ///< Φ(s), row by row
    double g1, g2;              ///< Γ(s) = ∫_0^s e^{A u} du B
  };
  /// The symmetric covariance [[p11, p12], [p12, p22]] of the state.
  struct Covariance {
    double p11, p12, p22;
  };

  /// Φ(s), Γ(s) of the system (ω₀, λ, K_w) for s >= 0 [s], in closed form (M46).
  [[nodiscard]] static Transition transition(double peak_frequency, double damping, double gain,
                                             double offset) noexcept;
  /// |h(jω)| at ω [rad/s]: K_w ω / sqrt((ω₀² - ω²)² + (2 λ ω₀ ω)²); its maximum is
  /// K_w / (2 λ ω₀) at ω = ω₀ for every λ > 0 (M45).
  [[nodiscard]] static double amplitude_response(double frequency, double peak_frequency, double damping,
                                                 double gain) noexcept;
  /// The stationary variance of y for continuous unit-intensity white noise w,
  /// K_w² / (4 λ ω₀) (M47).
  [[nodiscard]] static double continuous_output_variance(double peak_frequency, double damping, double gain) noexcept;

  /// The state at t_k + s, s in [0, Δ]. s = Δ/2 and Δ use the precomputed transitions.
  [[nodiscard]] State state_at(double offset) const noexcept {
    if (offset == 0.0 || gain_ == 0.0) return x_;  // off: +0, not +0 times a negative entry of Φ
    if (offset == half_step_) return apply(half_);
    if (offset == step_) return apply(full_);
    return apply(transition(offset));
  }
  /// y(t_k + s) [unit of y] for s in [0, Δ].
  [[nodiscard]] double value_at(double offset) const noexcept { return state_at(offset).x2; }
  /// y at the interval's start, its middle and its end.
  [[nodiscard]] double start() const noexcept { return x_.x2; }
  [[nodiscard]] double middle() const noexcept { return state_at(half_step_).x2; }
  [[nodiscard]] double end() const noexcept { return state_at(step_).x2; }
  /// x_k.
  [[nodiscard]] const State& state() const noexcept { return x_; }
  /// w_k [s^-1/2] (unit-intensity white noise, held), the input of the current interval.
  [[nodiscard]] double noise() const noexcept { return noise_.value(); }
  /// Moves to the next interval: x_{k+1} = Φ(Δ) x_k + Γ(Δ) w_k, then draws w_{k+1}.
  void advance() noexcept {
    x_ = state_at(step_);
    noise_.advance();
  }

  /// The exact stationary covariance of the sampled state x_k: the solution of the discrete
  /// Lyapunov equation P = Φ(Δ) P Φ(Δ)ᵀ + Γ(Δ) Γ(Δ)ᵀ / Δ (M47), computed at construction.
  [[nodiscard]] const Covariance& stationary_covariance() const noexcept { return covariance_; }
  [[nodiscard]] double peak_frequency() const noexcept { return peak_frequency_; }
  [[nodiscard]] double damping() const noexcept { return damping_; }
  [[nodiscard]] double gain() const noexcept { return gain_; }
  [[nodiscard]] double step() const noexcept { return step_; }
  /// Φ(Δ/2), Γ(Δ/2) and Φ(Δ), Γ(Δ), as precomputed.
  [[nodiscard]] const Transition& half_step_transition() const noexcept { return half_; }
  [[nodiscard]] const Transition& step_transition() const noexcept { return full_; }

 private:
  [[nodiscard]] Transition transition(double offset) const noexcept {
    return transition(peak_frequency_, damping_, gain_, offset);
  }
  [[nodiscard]] State apply(const Transition& t) const noexcept {
    const double w = noise_.value();
    return {t.f11 * x_.x1 + t.f12 * x_.x2 + t.g1 * w, t.f21 * x_.x1 + t.f22 * x_.x2 + t.g2 * w};
  }

  double peak_frequency_ = 1.0;
  double damping_ = 0.1;
  double gain_ = 0.0;
  double step_ = 0.0;
  double half_step_ = 0.0;
  Transition half_{1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  Transition full_{1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  Covariance covariance_{0.0, 0.0, 0.0};
  State x_;
  HeldNoise noise_;
};

// ---- the wave spectrum (M44) -------------------------------------------------------------

/// g [m/s²] as the MSS toolbox's waveSpectrum.m and hs2vw.m take it.
inline constexpr double wave_gravity = 9.81;

/// The modified Pierson–Moskowitz (ITTC) spectrum [m² s] at ω [rad/s] > 0 of a sea of
/// significant height H_s [m] and peak frequency ω₀ [rad/s] > 0 (M44):
/// S(ω) = (5/16) H_s² ω₀⁴ ω⁻⁵ exp(-(5/4)(ω₀/ω)⁴). Its area is H_s²/16 and its maximum
/// S(ω₀) = (5/16) e^{-5/4} H_s²/ω₀ (MSS waveSpectrum.m, types 3 and 7 with γ = 1).
[[nodiscard]] double modified_pm_spectrum(double significant_height, double peak_frequency, double frequency) noexcept;

/// The peak frequency [rad/s] of the fully developed (Pierson–Moskowitz) sea of significant
/// height H_s [m] > 0 (M44): ω₀ = (4B/5)^{1/4}, B = 0.74 (0.21 g / H_s)², i.e.
/// ω₀ = 0.8772 sqrt(0.21 g / H_s) = 1.2590 / sqrt(H_s) (the PM spectrum of MSS
/// waveSpectrum.m type 2 with the wind speed of hs2vw.m, H_s = 0.21 V²/g).
[[nodiscard]] double pm_peak_frequency(double significant_height) noexcept;

/// Fossen's wave intensity σ_w = sqrt(max S(ω)) = sqrt(S(ω₀)) [m s^1/2] of the modified PM
/// spectrum (M44).
[[nodiscard]] double wave_intensity(double significant_height, double peak_frequency) noexcept;

// ---- the parameters -------------------------------------------------------------------------

/// The range of the current speed V̄ and its variation σ_V [m/s], their table's: the upper
/// bound is twice the fastest tidal currents (about 5 m/s, Saltstraumen), beyond which a
/// USV's path following is no question; larger values only push the run to non-finite.
inline constexpr Range current_speed_range =
    Range::nonnegative().at_most(10.0).because_above("twice the fastest tidal currents, about 5 m/s");
/// The range of the significant wave height H_s [m], its table's: the upper bound is above
/// the largest measured (19 m, North Atlantic 2013, WMO).
inline constexpr Range significant_height_range =
    Range::nonnegative().at_most(30.0).because_above("above the largest significant wave height measured, 19 m");
/// The range of every seed of the sea, its tables': an integer up to 2^53, since every such
/// integer is a double exactly, so that a seed read from a table (a double) converts to
/// std::uint64_t without loss.
inline constexpr Range seed_range = Range::whole_between(0.0, 9007199254740992.0, "2^53");

/// The row of a seed of the sea: key "seed", no unit, seed_range, a library default; `doc`
/// says which stream it seeds.
[[nodiscard]] constexpr NumberInfo seed_info(std::string_view doc) noexcept {
  return {.key = "seed", .unit = "–", .range = seed_range, .doc = doc, .source = "library"};
}

/// An ocean current in the earth frame (x north, y east): speed V̄ flowing TOWARDS the
/// direction β̄, measured clockwise from north (β̄ = 0: towards north, π/2: towards east),
/// each with a Gauss–Markov variation (M43). The default is no current.
struct CurrentParams {
  double speed = 0.0;            ///< V̄ [m/s], >= 0
  double direction = 0.0;        ///< β̄ [rad], towards, clockwise from north, finite
  double speed_sigma = 0.0;      ///< stationary standard deviation of V's variation [m/s], >= 0
  double direction_sigma = 0.0;  ///< stationary standard deviation of β's variation [rad], >= 0
  double time_constant = 300.0;  ///< τ of both variations [s], > 0
  double seed = 0.0;             ///< seed of the variations' streams (seed_range)
  /// True when the current acts: a mean speed or a varying one (the direction alone moves
  /// nothing). SeaProcess runs the current's channel exactly then.
  [[nodiscard]] bool acts() const noexcept { return speed > 0.0 || speed_sigma > 0.0; }
};

/// CurrentParams' fields (core/fields.hpp): the scenario's `current` section (to be wired).
[[nodiscard]] constexpr auto fields(std::type_identity<CurrentParams>) noexcept {
  return std::tuple{
      number<&CurrentParams::speed>({.unit = "m/s",
                                     .range = current_speed_range,
                                     .doc = "mean current speed V̄ over ground, earth frame",
                                     .source = "library: no current",
                                     .extra_rule = " (twice the fastest tidal currents)"}),
      number<&CurrentParams::direction>({.unit = "rad",
                                         .range = signed_angle_range,
                                         .doc = "direction β̄ the current flows towards, clockwise from north",
                                         .source = "library: towards north"}),
      number<&CurrentParams::speed_sigma>({.unit = "m/s",
                                           .range = current_speed_range,
                                           .doc = "standard deviation of the speed's Gauss–Markov variation",
                                           .source = "library: constant speed",
                                           .extra_rule = " (as `speed`)"}),
      number<&CurrentParams::direction_sigma>({.unit = "rad",
                                               .range = angle_spread_range,
                                               .doc = "standard deviation of the direction's Gauss–Markov variation",
                                               .source = "library: constant direction"}),
      number<&CurrentParams::time_constant>({.unit = "s",
                                             .range = Range::positive(),
                                             .doc = "time constant τ of both Gauss–Markov variations",
                                             .source = "library: minutes, slower than every loop mode; model.md M43",
                                             .extra_rule = "; with a variation, `simulation.step`/τ < π (resolved)"}),
      number<&CurrentParams::seed>(seed_info("seed of the variations' random streams")),
  };
}

/// The first-order wave response (M44-M48): Fossen's linear wave model driven by held white
/// noise, acting on the yaw acceleration and, optionally, on the measured heading. The
/// default H_s = 0 is a calm sea.
struct WaveParams {
  double significant_height = 0.0;  ///< H_s [m], >= 0; 0 = no waves
  double peak_frequency = 0.0;      ///< ω₀ [rad/s] (of encounter), >= 0; 0 = the PM peak of H_s (M44)
  double damping = 0.1;             ///< λ, > 0 (Fossen 2021 §10.2.4: about 0.1)
  double yaw_gain = 1.0;            ///< k_r [rad/s² per m of y], finite (M48)
  double heading_gain = 0.0;        ///< k_ψ [rad per m of y] added to the measured heading, finite; 0 = off
  double seed = 0.0;                ///< seed of the wave stream (seed_range)
  /// True when the sea has waves (H_s > 0).
  [[nodiscard]] bool active() const noexcept { return significant_height > 0.0; }
  /// True when the waves act on the run: H_s > 0 and a gain to the yaw or the heading.
  /// SeaProcess runs the wave channel exactly then.
  [[nodiscard]] bool acts() const noexcept { return active() && (yaw_gain != 0.0 || heading_gain != 0.0); }
  /// ω₀ [rad/s]: `peak_frequency`, or pm_peak_frequency(H_s) when it is 0 (0 for a calm sea).
  [[nodiscard]] double resolved_peak_frequency() const noexcept;
  /// σ_w = sqrt(S(ω₀)) [m s^1/2] of the modified PM spectrum (M44); 0 for a calm sea.
  [[nodiscard]] double intensity() const noexcept;
  /// K_w = 2 λ ω₀ σ_w [m s^-1/2] (M45); 0 for a calm sea.
  [[nodiscard]] double response_gain() const noexcept;
};

/// WaveParams' fields (core/fields.hpp): the scenario's `waves` section (to be wired).
[[nodiscard]] constexpr auto fields(std::type_identity<WaveParams>) noexcept {
  return std::tuple{
      number<&WaveParams::significant_height>({.unit = "m",
                                               .range = significant_height_range,
                                               .doc = "significant wave height H_s; 0 = no waves",
                                               .source = "library: calm sea",
                                               .extra_rule = " (above the largest measured, 19 m)"}),
      number<&WaveParams::peak_frequency>(
          {.unit = "rad/s",
           .range = Range::nonnegative(),
           .doc = "peak (modal) frequency of encounter ω₀; 0 = the PM peak 1.259/√H_s",
           .source = "PM spectrum at H_s = 0.21 V²/g, MSS waveSpectrum.m and hs2vw.m; model.md M44",
           .extra_rule = "; with waves, ω₀ · `simulation.step` < π (resolved)"}),
      number<&WaveParams::damping>({.unit = "–",
                                    .range = Range::positive(),
                                    .doc = "relative damping λ of the wave-response model",
                                    .source = "Fossen 2021 §10.2.4"}),
      number<&WaveParams::yaw_gain>({.unit = "rad/s² per m",
                                     .doc = "yaw acceleration per unit of the wave response y",
                                     .source = "library: an RMS of 0.095 rad/s² per m of H_s; model.md M48"}),
      number<&WaveParams::heading_gain>({.unit = "rad per m",
                                         .doc = "wave-frequency heading added to the measured heading per unit of y",
                                         .source = "library: off"}),
      number<&WaveParams::seed>(seed_info("seed of the wave's random stream")),
  };
}

/// White measurement noise, one draw per interval per channel (M49). Off by default.
struct SensorNoiseParams {
  double position = 0.0;  ///< standard deviation of the north and east position noise [m], >= 0
  double heading = 0.0;   ///< standard deviation of the heading noise [rad], >= 0
  double yaw_rate = 0.0;  ///< standard deviation of the yaw-rate noise [rad/s], >= 0
  double seed = 0.0;      ///< seed of the sensors' streams (seed_range)
  /// True when a channel is noisy. SeaProcess runs the noise exactly then.
  [[nodiscard]] bool acts() const noexcept { return position > 0.0 || heading > 0.0 || yaw_rate > 0.0; }
};

/// SensorNoiseParams' fields (core/fields.hpp): the scenario's `sensor_noise` section (to be wired).
[[nodiscard]] constexpr auto fields(std::type_identity<SensorNoiseParams>) noexcept {
  return std::tuple{
      number<&SensorNoiseParams::position>({.unit = "m",
                                            .range = Range::nonnegative(),
                                            .doc = "standard deviation of the north and east position noise",
                                            .source = "library: exact measurement"}),
      number<&SensorNoiseParams::heading>({.unit = "rad",
                                           .range = angle_spread_range,
                                           .doc = "standard deviation of the heading noise",
                                           .source = "library: exact measurement"}),
      number<&SensorNoiseParams::yaw_rate>({.unit = "rad/s",
                                            .range = Range::nonnegative(),
                                            .doc = "standard deviation of the yaw-rate noise",
                                            .source = "library: exact measurement"}),
      number<&SensorNoiseParams::seed>(seed_info("seed of the sensors' random streams")),
  };
}

// ---- one run's sea ---------------------------------------------------------------------------

/// The stream number of each channel (M50): channel c of a section with seed S draws from
/// Random(case_seed(S, c)). Distinct across sections, so that equal seeds in two sections
/// still give independent streams.
enum class SeaStream : std::uint64_t {
  current_speed = 1,
  current_direction = 2,
  waves = 3,
  position_north = 4,
  position_east = 5,
  heading = 6,
  yaw_rate = 7,
};

/// The seed of `channel`'s stream in a section seeded with `seed` (M50).
[[nodiscard]] constexpr std::uint64_t sea_stream_seed(std::uint64_t seed, SeaStream channel) noexcept {
  return case_seed(seed, static_cast<std::uint64_t>(channel));
}

/// The sea of one run: the current's two Gauss–Markov variations, the wave response and the
/// four sensor-noise channels, all held over the intervals of the step Δ (M40-M50).
/// Construction validates and may compute; after it nothing allocates, and every call is
/// noexcept. Copyable: a copy continues the same draws independently.
class SeaProcess {
 public:
  /// What the sea does at one instant.
  struct Sample {
    double current_north = 0.0;          ///< current velocity, north (x) [m/s], earth frame
    double current_east = 0.0;           ///< current velocity, east (y) [m/s], earth frame
    double wave_yaw_acceleration = 0.0;  ///< k_r y [rad/s²], to be added to the yaw channel (M48)
    double wave_heading = 0.0;           ///< k_ψ y [rad], to be added to the measured heading (M48)
  };
  /// The samples at the three distinct times of an RK4 step over the current interval.
  struct StepSamples {
    Sample start;   ///< s = 0
    Sample middle;  ///< s = Δ/2 (stages 2 and 3)
    Sample end;     ///< s = Δ (stage 4; the next interval's start, bit for bit)
  };
  /// The current interval's measurement noise (the measurement at its start, t_k) (M49).
  struct SensorNoise {
    double position_north = 0.0;  ///< [m]
    double position_east = 0.0;   ///< [m]
    double heading = 0.0;         ///< [rad]
    double yaw_rate = 0.0;        ///< [rad/s]
  };

  /// A calm sea with exact sensors (every sample +0) for steps of `step` [s].
  explicit SeaProcess(double step) : SeaProcess(CurrentParams{}, WaveParams{}, SensorNoiseParams{}, step) {}
  /// The sea of `current`, `waves` and `sensors` for steps of Δ = `step` [s]. The current's
  /// variations and the wave response start from their stationary distributions.
  /// @throws ParameterError if a section breaks its validate() or Δ is not finite and > 0.
  SeaProcess(const CurrentParams& current, const WaveParams& waves, const SensorNoiseParams& sensors, double step)
      // Braces: the sections are checked in this order (current, waves, sensors), then Δ.
      : SeaProcess{Validated<CurrentParams>(current, "current"), Validated<WaveParams>(waves, "waves"),
                   Validated<SensorNoiseParams>(sensors, "sensor_noise"), step} {}
  /// The same from sections already checked (a validated scenario's): only Δ is checked.
  /// @throws ParameterError unless Δ is finite and > 0.
  SeaProcess(const Validated<CurrentParams>& current, const Validated<WaveParams>& waves,
             const Validated<SensorNoiseParams>& sensors, double step);

  /// The samples at s = 0, Δ/2 and Δ of the current interval (computed by advance()).
  [[nodiscard]] const StepSamples& over_step() const noexcept { return samples_; }
  [[nodiscard]] const Sample& start() const noexcept { return samples_.start; }
  [[nodiscard]] const Sample& middle() const noexcept { return samples_.middle; }
  [[nodiscard]] const Sample& end() const noexcept { return samples_.end; }
  /// The sample at t_k + s for any s in [0, Δ] (sub-steps, event location); s = 0, Δ/2 and
  /// Δ give start(), middle() and end() bit for bit.
  [[nodiscard]] Sample at(double offset) const noexcept {
    if (offset == 0.0) return samples_.start;
    if (offset == half_step_) return samples_.middle;
    if (offset == step_) return samples_.end;
    return sample_at(offset);
  }
  /// The sensor noise of the current interval.
  [[nodiscard]] const SensorNoise& sensor_noise() const noexcept { return noise_; }
  /// Moves to the next interval: every generator that is on advances and draws its next
  /// sample (a calm sea only counts the interval).
  void advance() noexcept {
    ++interval_;
    if (!calm_) advance_channels();
  }

  /// k, the index of the current interval (0 after construction).
  [[nodiscard]] std::uint64_t interval() const noexcept { return interval_; }
  [[nodiscard]] double step() const noexcept { return step_; }
  /// True when every sample and every noise is +0 at all times (the default sea).
  [[nodiscard]] bool calm() const noexcept { return calm_; }
  /// True when every sample and noise is the same at all times: no waves, no sensor noise and
  /// a current without variations (or none). The batch engine takes such a sea's first
  /// samples as its constants (sim/batch.hpp).
  [[nodiscard]] bool steady() const noexcept {
    return !waves_on_ && !sensors_on_ &&
           !(current_on_ && (current_.speed_sigma > 0.0 || current_.direction_sigma > 0.0));
  }
  /// True when the measurement differs from the truth: sensor noise, or a wave-frequency
  /// heading (`waves.heading_gain` ≠ 0 with waves on).
  [[nodiscard]] bool measurement_perturbed() const noexcept {
    return sensors_on_ || (waves_on_ && wave_params_.heading_gain != 0.0);
  }

  /// The generators, for tests and tools.
  [[nodiscard]] const GaussMarkov& current_speed_variation() const noexcept { return speed_; }
  [[nodiscard]] const GaussMarkov& current_direction_variation() const noexcept { return direction_; }
  [[nodiscard]] const LinearWaveResponse& wave_response() const noexcept { return waves_; }
  [[nodiscard]] const CurrentParams& current_params() const noexcept { return current_; }
  [[nodiscard]] const WaveParams& wave_params() const noexcept { return wave_params_; }

 private:
  [[nodiscard]] Sample sample_at(double offset) const noexcept;
  /// The sample from the generators' values (speed variation, direction variation, y).
  [[nodiscard]] Sample sample_of(double speed_variation, double direction_variation, double y) const noexcept;
  void refresh() noexcept;
  void advance_channels() noexcept;

  CurrentParams current_;
  WaveParams wave_params_;
  double step_;
  double half_step_;
  bool current_on_;
  bool waves_on_;
  bool sensors_on_;
  bool calm_;  ///< no channel on: every sample and noise +0 at all times
  double cos_direction_;  ///< cos β̄, used while the direction does not vary
  double sin_direction_;
  GaussMarkov speed_;
  GaussMarkov direction_;
  LinearWaveResponse waves_;
  HeldNoise position_north_, position_east_, heading_, yaw_rate_;
  StepSamples samples_;
  SensorNoise noise_;
  std::uint64_t interval_ = 0;
};

}  // namespace trackline
