// The stochastic sea (plant/sea.hpp, model.md M40-M50): construction, validation, the
// closed-form transitions and the stationary covariances. Everything after construction is
// noexcept and allocation-free.
#include "trackline/plant/sea.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"

namespace trackline {

namespace {

[[nodiscard]] std::uint64_t seed_of(double seed) noexcept { return static_cast<std::uint64_t>(seed); }

}  // namespace

// ---- HeldNoise (M40) -------------------------------------------------------------------------

HeldNoise::HeldNoise(Random random, double standard_deviation) noexcept
    : random_(random), standard_deviation_(standard_deviation) {
  advance();
}

void HeldNoise::advance() noexcept {
  // Off draws nothing, so that the value is +0 (not 0 times a negative draw, -0) and the
  // stream stays where it is.
  if (standard_deviation_ > 0.0) value_ = standard_deviation_ * random_.normal();
}

// ---- GaussMarkov (M41-M42) -------------------------------------------------------------------

GaussMarkov::GaussMarkov(double standard_deviation, double time_constant, double step, std::uint64_t seed,
                         Start start)
    : standard_deviation_(standard_deviation), time_constant_(time_constant), step_(step), half_step_(0.5 * step) {
  require_nonnegative(standard_deviation, "GaussMarkov.standard_deviation");
  require_positive(time_constant, "GaussMarkov.time_constant");
  require_positive(step, "GaussMarkov.step");
  decay_ = math::exp(-step / time_constant);
  decay_half_ = math::exp(-half_step_ / time_constant);
  // τ (1 - e^{-s/τ}) by expm1: 1 - e^{-s/τ} loses digits when s << τ (a current's τ of
  // minutes against a step of milliseconds).
  gain_ = -time_constant * std::expm1(-step / time_constant);
  gain_half_ = -time_constant * std::expm1(-half_step_ / time_constant);
  // M42: x_{k+1} = a x_k + τ (1 - a) w_k is stationary with variance σ² iff
  // Var w = σ² (1 - a²) / (τ² (1 - a)²) = σ² (1 + a) / (τ² (1 - a)).
  const double one_minus_a = -std::expm1(-step / time_constant);
  const double noise_sd = standard_deviation * std::sqrt((1.0 + decay_) / one_minus_a) / time_constant;
  Random random(seed);
  if (start == Start::stationary && standard_deviation > 0.0) x_ = standard_deviation * random.normal();
  noise_ = HeldNoise(random, noise_sd);
}

// ---- LinearWaveResponse (M45-M47) --------------------------------------------------------------

LinearWaveResponse::Transition LinearWaveResponse::transition(double peak_frequency, double damping, double gain,
                                                              double offset) noexcept {
  const double w0 = peak_frequency;
  const double sigma = damping * w0;  // the decay rate λ ω₀ [1/s]
  // Φ(s) = [[c + σ S, S], [-ω₀² S, c - σ S]] with c and S (both including e^{-σ s}) from the
  // roots of s² + 2 λ ω₀ s + ω₀² (M46). Each form is free of overflow and cancellation.
  double c = 0.0;
  double S = 0.0;
  if (damping < 1.0) {
    const double wd = w0 * std::sqrt((1.0 - damping) * (1.0 + damping));  // damped frequency [rad/s]
    const double e = math::exp(-sigma * offset);
    const math::SineCosine wave = math::sincos(wd * offset);
    c = e * wave.cos;
    S = e * wave.sin / wd;
  } else if (damping == 1.0) {
    const double e = math::exp(-w0 * offset);
    c = e;
    S = e * offset;
  } else {
    // e^{-σs} cosh(ω_h s) and e^{-σs} sinh(ω_h s)/ω_h written with the slow root σ - ω_h =
    // ω₀/(λ + sqrt(λ² - 1)) (no difference of nearly equal numbers) and expm1(-2 ω_h s).
    const double root = std::sqrt((damping - 1.0) * (damping + 1.0));
    const double wh = w0 * root;
    const double slow = w0 / (damping + root);
    const double e = math::exp(-slow * offset);
    const double m = std::expm1(-2.0 * wh * offset);
    c = e * (2.0 + m) * 0.5;
    S = -e * m / (2.0 * wh);
  }
  Transition t{};
  t.f11 = c + sigma * S;
  t.f12 = S;
  t.f21 = -w0 * w0 * S;
  t.f22 = c - sigma * S;
  // Γ(s) = (I - Φ(s)) x* / u for the equilibrium x* = (K u / ω₀², 0) of a constant input u:
  // Γ = K [(1 - Φ11)/ω₀², Φ12]. 1 - Φ11 loses digits when ω₀ s is small, but only relative
  // to itself: its absolute error, ε K/ω₀², is ε times the state's own scale.
  t.g1 = gain * (1.0 - t.f11) / (w0 * w0);
  t.g2 = gain * S;
  return t;
}

double LinearWaveResponse::amplitude_response(double frequency, double peak_frequency, double damping,
                                              double gain) noexcept {
  const double w = frequency;
  const double w0 = peak_frequency;
  const double real = w0 * w0 - w * w;
  const double imaginary = 2.0 * damping * w0 * w;
  return std::abs(gain) * std::abs(w) / math::hypot(real, imaginary);
}

double LinearWaveResponse::continuous_output_variance(double peak_frequency, double damping, double gain) noexcept {
  // (1/2π) ∫ |h(jω)|² dω for h = b s/(s² + a1 s + a0) is b²/(2 a1); a1 = 2 λ ω₀ (M47).
  return gain * gain / (4.0 * damping * peak_frequency);
}

LinearWaveResponse::LinearWaveResponse(double peak_frequency, double damping, double gain, double step,
                                       std::uint64_t seed, Start start)
    : peak_frequency_(peak_frequency), damping_(damping), gain_(gain), step_(step), half_step_(0.5 * step) {
  require_positive(peak_frequency, "LinearWaveResponse.peak_frequency");
  require_positive(damping, "LinearWaveResponse.damping");
  require_finite(gain, "LinearWaveResponse.gain");
  require_positive(step, "LinearWaveResponse.step");
  half_ = transition(half_step_);
  full_ = transition(step_);
  // M47: Var w_k = 1/Δ, the held approximation of unit-intensity white noise (its integral
  // over an interval has the variance Δ of a Wiener increment).
  const double q = 1.0 / step;
  // The discrete Lyapunov equation P = Φ P Φᵀ + q Γ Γᵀ by doubling (Smith's method):
  // P = Σ_j Φ^j Q (Φ^j)ᵀ, summed 1, 2, 4, ... terms at a time; it converges once
  // |Φ^(2^j)| is negligible, i.e. after about log2(40 / (λ ω₀ Δ)) rounds.
  double p11 = q * full_.g1 * full_.g1;
  double p12 = q * full_.g1 * full_.g2;
  double p22 = q * full_.g2 * full_.g2;
  double a11 = full_.f11, a12 = full_.f12, a21 = full_.f21, a22 = full_.f22;
  for (int round = 0; round < 128; ++round) {
    // A P Aᵀ for the symmetric P.
    const double b11 = a11 * p11 + a12 * p12, b12 = a11 * p12 + a12 * p22;
    const double b21 = a21 * p11 + a22 * p12, b22 = a21 * p12 + a22 * p22;
    p11 += b11 * a11 + b12 * a12;
    p12 += b11 * a21 + b12 * a22;
    p22 += b21 * a21 + b22 * a22;
    const double c11 = a11 * a11 + a12 * a21, c12 = a11 * a12 + a12 * a22;
    const double c21 = a21 * a11 + a22 * a21, c22 = a21 * a12 + a22 * a22;
    a11 = c11, a12 = c12, a21 = c21, a22 = c22;
    const double size = std::max({std::abs(a11), std::abs(a12) * peak_frequency, std::abs(a21) / peak_frequency,
                                  std::abs(a22)});
    if (size < 1e-20) break;
  }
  covariance_ = {p11, p12, p22};
  Random random(seed);
  if (gain != 0.0 && start == Start::stationary) {
    // x_0 = L z with L Lᵀ = P (Cholesky), z two standard normal draws.
    const double l11 = std::sqrt(p11);
    const double l21 = l11 > 0.0 ? p12 / l11 : 0.0;
    const double l22 = std::sqrt(std::max(0.0, p22 - l21 * l21));
    const double z1 = random.normal();
    const double z2 = random.normal();
    x_ = {l11 * z1, l21 * z1 + l22 * z2};
  }
  noise_ = HeldNoise(random, gain != 0.0 ? std::sqrt(q) : 0.0);
}

// ---- the wave spectrum (M44) -------------------------------------------------------------

double modified_pm_spectrum(double significant_height, double peak_frequency, double frequency) noexcept {
  // (5/16) H_s² ω₀⁴ ω⁻⁵ exp(-(5/4)(ω₀/ω)⁴), with r⁴ = (ω₀/ω)⁴ so that no power overflows.
  const double r = peak_frequency / frequency;
  const double r4 = (r * r) * (r * r);
  return 0.3125 * significant_height * significant_height * r4 / frequency * math::exp(-1.25 * r4);
}

double pm_peak_frequency(double significant_height) noexcept {
  // S = A ω⁻⁵ exp(-B ω⁻⁴) peaks where -5/ω + 4B/ω⁵ = 0: ω₀ = (4B/5)^{1/4}, with
  // B = 0.74 (g/V)⁴ and V² = H_s g / 0.21 (MSS waveSpectrum.m type 2, hs2vw.m).
  const double a = 0.21 * wave_gravity / significant_height;  // (g/V)² [1/s²]
  const double B = 0.74 * a * a;                              // [1/s⁴]
  return std::sqrt(std::sqrt(0.8 * B));
}

double wave_intensity(double significant_height, double peak_frequency) noexcept {
  return std::sqrt(modified_pm_spectrum(significant_height, peak_frequency, peak_frequency));
}

// ---- the parameters ------------------------------------------------------------------------

// Every bound of the sea's parameters (the seeds', the current speed's, issue 12) is
// its table's range: the sections have no cross-field rule of their own, so no validate()
// (validate_params checks their tables).

double WaveParams::resolved_peak_frequency() const noexcept {
  if (!active()) return 0.0;
  return peak_frequency > 0.0 ? peak_frequency : pm_peak_frequency(significant_height);
}

double WaveParams::intensity() const noexcept {
  return active() ? wave_intensity(significant_height, resolved_peak_frequency()) : 0.0;
}

double WaveParams::response_gain() const noexcept {
  return 2.0 * damping * resolved_peak_frequency() * intensity();
}

// ---- SeaProcess ----------------------------------------------------------------------------

SeaProcess::SeaProcess(const Validated<CurrentParams>& checked_current, const Validated<WaveParams>& checked_waves,
                       const Validated<SensorNoiseParams>& checked_sensors, double step)
    : current_(*checked_current), wave_params_(*checked_waves), step_(step), half_step_(0.5 * step) {
  const CurrentParams& current = *checked_current;
  const WaveParams& waves = *checked_waves;
  const SensorNoiseParams& sensors = *checked_sensors;
  require_positive(step, "SeaProcess.step");
  current_on_ = current.acts();
  waves_on_ = waves.acts();
  sensors_on_ = sensors.acts();
  calm_ = !current_on_ && !waves_on_ && !sensors_on_;
  const math::SineCosine direction = math::sincos(current.direction);
  cos_direction_ = direction.cos;
  sin_direction_ = direction.sin;

  const std::uint64_t current_seed = seed_of(current.seed);
  if (current_on_) {
    speed_ = GaussMarkov(current.speed_sigma, current.time_constant, step,
                         sea_stream_seed(current_seed, SeaStream::current_speed), Start::stationary);
    direction_ = GaussMarkov(current.direction_sigma, current.time_constant, step,
                             sea_stream_seed(current_seed, SeaStream::current_direction), Start::stationary);
  }
  if (waves_on_)
    waves_ = LinearWaveResponse(waves.resolved_peak_frequency(), waves.damping, waves.response_gain(), step,
                                sea_stream_seed(seed_of(waves.seed), SeaStream::waves), Start::stationary);
  const std::uint64_t sensor_seed = seed_of(sensors.seed);
  position_north_ = HeldNoise(sea_stream_seed(sensor_seed, SeaStream::position_north), sensors.position);
  position_east_ = HeldNoise(sea_stream_seed(sensor_seed, SeaStream::position_east), sensors.position);
  heading_ = HeldNoise(sea_stream_seed(sensor_seed, SeaStream::heading), sensors.heading);
  yaw_rate_ = HeldNoise(sea_stream_seed(sensor_seed, SeaStream::yaw_rate), sensors.yaw_rate);
  refresh();
}

SeaProcess::Sample SeaProcess::sample_of(double speed_variation, double direction_variation, double y) const noexcept {
  Sample sample;
  if (current_on_) {
    // M43: (V̄ + v)(cos, sin)(β̄ + b), towards β clockwise from north in the x-north, y-east frame.
    const double speed = current_.speed + speed_variation;
    if (current_.direction_sigma > 0.0) {
      const double direction = current_.direction + direction_variation;
      const math::SineCosine towards = math::sincos(direction);
      sample.current_north = speed * towards.cos;
      sample.current_east = speed * towards.sin;
    } else {
      sample.current_north = speed * cos_direction_;
      sample.current_east = speed * sin_direction_;
    }
  }
  if (waves_on_) {
    // M48; a zero gain gives +0 rather than 0 times a negative y.
    if (wave_params_.yaw_gain != 0.0) sample.wave_yaw_acceleration = wave_params_.yaw_gain * y;
    if (wave_params_.heading_gain != 0.0) sample.wave_heading = wave_params_.heading_gain * y;
  }
  return sample;
}

SeaProcess::Sample SeaProcess::sample_at(double offset) const noexcept {
  return sample_of(speed_.value_at(offset), direction_.value_at(offset), waves_.value_at(offset));
}

void SeaProcess::refresh() noexcept {
  samples_.start = sample_of(speed_.start(), direction_.start(), waves_.start());
  samples_.middle = sample_of(speed_.middle(), direction_.middle(), waves_.middle());
  samples_.end = sample_of(speed_.end(), direction_.end(), waves_.end());
  noise_ = {position_north_.value(), position_east_.value(), heading_.value(), yaw_rate_.value()};
}

void SeaProcess::advance_channels() noexcept {
  // A channel that is off stays +0 and draws nothing: each has its own stream (M50), so
  // skipping its draws changes no other channel's, and the calm sea costs one branch a step.
  if (current_on_) {
    speed_.advance();
    direction_.advance();
  }
  if (waves_on_) waves_.advance();
  if (sensors_on_) {
    position_north_.advance();
    position_east_.advance();
    heading_.advance();
    yaw_rate_.advance();
  }
  refresh();
}

}  // namespace trackline
