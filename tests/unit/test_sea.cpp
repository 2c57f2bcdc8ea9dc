// The stochastic sea (plant/sea.hpp, model.md M40-M50): the Gauss–Markov process against its
// closed form and its stationary moments, the wave response's exact discretisation against a
// fine RK4 of the same ODE with the same held input, its stationary variance against the
// discrete Lyapunov equation and the continuous closed form, its spectrum's peak, and
// SeaProcess's zeros, stage values, query independence and stream independence.
//
// The reference numbers of the spectrum (pm_peak_frequency(1) = 1.2589966593355064, the
// intensity and RMS per metre of H_s) come from this Python (standard library only):
//
//   import math; g = 9.81
//   B = 0.74 * (0.21 * g) ** 2              # H_s = 1 m
//   w0 = (0.8 * B) ** 0.25                   # 1.2589966593355064
//   S0 = 5 / 16 / w0 * math.exp(-1.25)      # 0.07111436583641488 = sigma_w^2
//   rms = math.sqrt(0.1 * w0 * S0)           # 0.09462174645334412 (lambda = 0.1)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/fields_markdown.hpp"
#include "trackline/plant/sea.hpp"

namespace test_sea {

using trackline::CurrentParams;
using trackline::GaussMarkov;
using trackline::HeldNoise;
using trackline::LinearWaveResponse;
using trackline::ParameterError;
using trackline::SeaProcess;
using trackline::SensorNoiseParams;
using trackline::Start;
using trackline::WaveParams;

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

/// x(s) of x1' = x2, x2' = -w0² x1 - 2 λ w0 x2 + K w with w constant, by RK4 with n steps.
LinearWaveResponse::State rk4_wave(LinearWaveResponse::State x, double w0, double damping, double gain, double w,
                                   double s, int n) {
  const auto f = [&](const LinearWaveResponse::State& v) {
    return LinearWaveResponse::State{v.x2, -w0 * w0 * v.x1 - 2.0 * damping * w0 * v.x2 + gain * w};
  };
  const auto plus = [](const LinearWaveResponse::State& v, double h, const LinearWaveResponse::State& d) {
    return LinearWaveResponse::State{v.x1 + h * d.x1, v.x2 + h * d.x2};
  };
  const double h = s / n;
  for (int i = 0; i < n; ++i) {
    const auto k1 = f(x);
    const auto k2 = f(plus(x, h / 2, k1));
    const auto k3 = f(plus(x, h / 2, k2));
    const auto k4 = f(plus(x, h, k3));
    x.x1 += h / 6 * (k1.x1 + 2 * k2.x1 + 2 * k3.x1 + k4.x1);
    x.x2 += h / 6 * (k1.x2 + 2 * k2.x2 + 2 * k3.x2 + k4.x2);
  }
  return x;
}

// ---- the held noise (M40) --------------------------------------------------------------------

TEST(HeldNoise, ZeroDeviationHoldsPlusZeroAndDrawsNothing) {
  HeldNoise off(trackline::Random(5), 0.0);
  for (int k = 0; k < 100; ++k, off.advance()) ASSERT_EQ(bits(off.value()), 0u);
  HeldNoise on(trackline::Random(5), 2.0);
  trackline::Random same(5);
  for (int k = 0; k < 100; ++k, on.advance()) ASSERT_EQ(bits(on.value()), bits(2.0 * same.normal()));
}

// ---- GaussMarkov (M41-M42) -------------------------------------------------------------------

TEST(GaussMarkov, OneStepIsTheExactRecursionOfTheHeldInput) {
  const double sigma = 0.3, tau = 20.0, step = 0.1;
  GaussMarkov x(sigma, tau, step, 1, Start::stationary);
  const double a = std::exp(-step / tau);
  EXPECT_DOUBLE_EQ(x.decay(), a);
  for (int k = 0; k < 1000; ++k) {
    const double xk = x.start(), w = x.noise();
    const double scale = sigma;
    for (double s : {0.0, 0.013, step / 2, 0.077, step}) {
      const double closed = std::exp(-s / tau) * xk + tau * (1.0 - std::exp(-s / tau)) * w;
      ASSERT_NEAR(x.value_at(s), closed, 1e-14 * scale) << "k = " << k << ", s = " << s;
    }
    if (k % 100 == 0) {
      // The closed form is the exact solution of x' = -x/τ + w over the interval: a fine RK4.
      double v = xk;
      const int n = 1000;
      const double h = step / n;
      for (int i = 0; i < n; ++i) {
        const auto f = [&](double y) { return -y / tau + w; };
        const double k1 = f(v), k2 = f(v + h / 2 * k1), k3 = f(v + h / 2 * k2), k4 = f(v + h * k3);
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      ASSERT_NEAR(x.end(), v, 1e-13 * scale);
    }
    x.advance();
    ASSERT_NEAR(x.start(), a * xk + tau * (1.0 - a) * w, 1e-14 * scale);
  }
}

TEST(GaussMarkov, ValueIsContinuousAcrossIntervals) {
  const double step = 0.05;
  GaussMarkov x(1.5, 3.0, step, 7, Start::stationary);
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(bits(x.value_at(step)), bits(x.end()));
    ASSERT_EQ(bits(x.value_at(step / 2)), bits(x.middle()));
    ASSERT_NEAR(x.value_at(step * (1.0 - 1e-9)), x.end(), 1e-8);  // the on-the-fly form meets the end
    const double end = x.end();
    x.advance();
    ASSERT_EQ(bits(x.start()), bits(end));
    ASSERT_EQ(bits(x.value_at(0.0)), bits(end));
  }
}

// Sample mean and variance of the sampled AR(1) process x_{k+1} = a x_k + u_k over n steps,
// against 0 and σ², within 5 standard errors. For a Gaussian AR(1) with correlation a^|j|:
// Var(mean) = σ²/n (1 + a)/(1 - a), Var(sample variance) = 2σ⁴/n (1 + a²)/(1 - a²) (Bartlett).
TEST(GaussMarkov, StationaryMeanAndVarianceAreZeroAndSigmaSquared) {
  const double sigma = 2.0, tau = 1.0, step = 0.1;
  GaussMarkov x(sigma, tau, step, 20180601, Start::stationary);
  const double a = x.decay();
  EXPECT_NEAR(x.noise_standard_deviation() * tau * (1.0 - a), sigma * std::sqrt(1.0 - a * a), 1e-15);  // M42
  constexpr int n = 1'000'000;
  double sum = 0.0, squares = 0.0;
  for (int k = 0; k < n; ++k, x.advance()) {
    sum += x.start();
    squares += x.start() * x.start();
  }
  const double mean = sum / n;
  const double variance = squares / n - mean * mean;
  const double se_mean = sigma * std::sqrt((1.0 + a) / (1.0 - a) / n);
  const double se_variance = sigma * sigma * std::sqrt(2.0 / n * (1.0 + a * a) / (1.0 - a * a));
  EXPECT_NEAR(mean, 0.0, 5.0 * se_mean);
  EXPECT_NEAR(variance, sigma * sigma, 5.0 * se_variance);
}

TEST(GaussMarkov, StationaryStartHasVarianceSigmaSquared) {
  constexpr int seeds = 20000;
  double squares = 0.0;
  for (int i = 0; i < seeds; ++i) {
    const GaussMarkov x(0.5, 10.0, 0.01, trackline::case_seed(3, static_cast<std::uint64_t>(i)), Start::stationary);
    squares += x.start() * x.start();
  }
  // Independent draws: the sample variance's standard error is σ² sqrt(2/n).
  EXPECT_NEAR(squares / seeds, 0.25, 5.0 * 0.25 * std::sqrt(2.0 / seeds));
  EXPECT_EQ(bits(GaussMarkov(0.5, 10.0, 0.01, 3, Start::zero).start()), 0u);
}

TEST(GaussMarkov, SameSeedSameBitsAndAnotherSeedOtherBits) {
  GaussMarkov a(1.0, 5.0, 0.1, 42), b(1.0, 5.0, 0.1, 42), c(1.0, 5.0, 0.1, 43);
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(bits(a.middle()), bits(b.middle()));
    ASSERT_EQ(bits(a.end()), bits(b.end()));
    differ += a.end() != c.end();
    a.advance();
    b.advance();
    c.advance();
  }
  EXPECT_EQ(differ, 1000);
}

TEST(GaussMarkov, ZeroSigmaIsExactlyZeroAndValidationNamesTheArgument) {
  GaussMarkov x(0.0, 5.0, 0.1, 42, Start::stationary);
  for (int k = 0; k < 100; ++k, x.advance())
    for (double s : {0.0, 0.03, 0.05, 0.1}) ASSERT_EQ(bits(x.value_at(s)), 0u);
  const double nan = std::nan("");
  for (const auto& [sigma, tau, step, where] :
       {std::tuple{-1.0, 1.0, 0.1, "GaussMarkov.standard_deviation"}, std::tuple{nan, 1.0, 0.1, "GaussMarkov.standard_deviation"},
        std::tuple{1.0, 0.0, 0.1, "GaussMarkov.time_constant"}, std::tuple{1.0, 1.0, -0.1, "GaussMarkov.step"}}) {
    try {
      GaussMarkov(sigma, tau, step, 1);
      ADD_FAILURE() << where;
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.where(), where);
    }
  }
}

// ---- LinearWaveResponse (M45-M47) -------------------------------------------------------------

// The closed-form Φ(s), Γ(s) is the exact flow of the ODE with the input held: against RK4
// with 2000 sub-steps (its own error ~ (ω₀ h)^4 below 1e-15), under-, critically and
// over-damped.
TEST(LinearWaveResponse, ExactDiscretisationMatchesFineRk4WithTheSameHeldInput) {
  const double w0 = 1.3, gain = 0.7, w = 1.7;
  const LinearWaveResponse::State x0{0.8, -0.5};
  for (double damping : {0.02, 0.1, 0.5, 0.999, 1.0, 1.001, 2.5, 40.0}) {
    for (double s : {0.005, 0.05, 0.1, 0.37, 2.0}) {
      const auto t = LinearWaveResponse::transition(w0, damping, gain, s);
      const LinearWaveResponse::State exact{t.f11 * x0.x1 + t.f12 * x0.x2 + t.g1 * w,
                                            t.f21 * x0.x1 + t.f22 * x0.x2 + t.g2 * w};
      // Over-damped with λ = 40, the fast root -2 λ ω₀ = -104 1/s needs more sub-steps.
      const auto fine = rk4_wave(x0, w0, damping, gain, w, s, damping > 10.0 ? 40000 : 2000);
      EXPECT_NEAR(exact.x1, fine.x1, 1e-12) << "lambda = " << damping << ", s = " << s;
      EXPECT_NEAR(exact.x2, fine.x2, 1e-12) << "lambda = " << damping << ", s = " << s;
    }
  }
  // The object's stage values are the same flow from its own state and held sample.
  LinearWaveResponse response(w0, 0.1, gain, 0.1, 99);
  for (int k = 0; k < 50; ++k, response.advance()) {
    for (double s : {0.0, 0.021, 0.05, 0.1}) {
      const auto fine = rk4_wave(response.state(), w0, 0.1, gain, response.noise(), s, 2000);
      const auto state = response.state_at(s);
      ASSERT_NEAR(state.x1, fine.x1, 1e-12);
      ASSERT_NEAR(state.x2, fine.x2, 1e-12);
    }
  }
}

TEST(LinearWaveResponse, StagesAreContinuousAndUseThePrecomputedTransitions) {
  const double step = 0.02;
  LinearWaveResponse response(0.9, 0.1, 1.2, step, 5);
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(bits(response.value_at(step / 2)), bits(response.middle()));
    ASSERT_EQ(bits(response.value_at(step)), bits(response.end()));
    ASSERT_NEAR(response.value_at(step * (1.0 - 1e-9)), response.end(), 1e-8);
    const double end = response.end();
    response.advance();
    ASSERT_EQ(bits(response.start()), bits(end));
  }
  const auto half = LinearWaveResponse::transition(0.9, 0.1, 1.2, step / 2);
  EXPECT_EQ(bits(response.half_step_transition().f21), bits(half.f21));
  EXPECT_EQ(bits(response.step_transition().g2), bits(LinearWaveResponse::transition(0.9, 0.1, 1.2, step).g2));
}

/// The stationary covariance of x_{k+1} = Φ x_k + Γ w_k, Var w = 1/Δ, by the Kronecker form
/// (I - Φ ⊗ Φ) vec P = vec(Γ Γᵀ / Δ), solved by Eigen: independent of the class's doubling.
Eigen::Matrix2d lyapunov_by_kronecker(const LinearWaveResponse::Transition& t, double step) {
  Eigen::Matrix2d phi;
  phi << t.f11, t.f12, t.f21, t.f22;
  const Eigen::Vector2d g(t.g1, t.g2);
  const Eigen::Matrix2d q = g * g.transpose() / step;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) m(2 * i + k, 2 * j + l) -= phi(i, j) * phi(k, l);
  const Eigen::Vector4d vq(q(0, 0), q(0, 1), q(1, 0), q(1, 1));
  const Eigen::Vector4d vp = m.fullPivLu().solve(vq);
  Eigen::Matrix2d p;
  p << vp(0), vp(1), vp(2), vp(3);
  return p;
}

TEST(LinearWaveResponse, StationaryCovarianceSolvesTheDiscreteLyapunovEquation) {
  for (double damping : {0.1, 0.7, 1.0, 3.0}) {
    for (double step : {0.01, 0.1, 0.5}) {
      const LinearWaveResponse response(1.1, damping, 0.8, step, 1);
      const auto& p = response.stationary_covariance();
      const Eigen::Matrix2d reference = lyapunov_by_kronecker(response.step_transition(), step);
      const double scale = reference.cwiseAbs().maxCoeff();
      EXPECT_NEAR(p.p11, reference(0, 0), 1e-9 * scale) << damping << ' ' << step;
      EXPECT_NEAR(p.p12, reference(0, 1), 1e-9 * scale) << damping << ' ' << step;
      EXPECT_NEAR(p.p22, reference(1, 1), 1e-9 * scale) << damping << ' ' << step;
    }
  }
}

// The held-input process's exact stationary variance tends to the continuous closed form
// K_w²/(4 λ ω₀) of unit white noise, with an error of second order in Δ (M47).
TEST(LinearWaveResponse, StationaryVarianceTendsToTheContinuousClosedForm) {
  const double w0 = 1.0, damping = 0.1, gain = 1.0;
  const double continuous = LinearWaveResponse::continuous_output_variance(w0, damping, gain);
  EXPECT_DOUBLE_EQ(continuous, 2.5);
  double previous = 0.0;
  for (double step : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    const double error =
        std::abs(LinearWaveResponse(w0, damping, gain, step, 1).stationary_covariance().p22 - continuous) / continuous;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / error, 4.0, 0.1) << "step " << step;  // O(Δ²)
    }
    previous = error;
  }
  EXPECT_LT(std::abs(LinearWaveResponse(w0, damping, gain, 0.001, 1).stationary_covariance().p22 - continuous),
            1e-6 * continuous);
}

// The sample variance of y over a long seeded run against the exact discrete P22, within 5
// standard errors from the exact autocovariance C_j = (Φ^j P)_22 (Bartlett: Var(s²) ≈
// (2/n) Σ_j C_j² over all integer j).
TEST(LinearWaveResponse, SampleVarianceMatchesTheStationaryCovariance) {
  const double w0 = 1.0, damping = 0.1, gain = 1.0, step = 0.1;
  LinearWaveResponse response(w0, damping, gain, step, 20180601);
  const auto& p = response.stationary_covariance();
  const auto& t = response.step_transition();
  // C_j = (Φ^j P)_22 is the second entry of v_j = Φ^j (p12, p22)ᵀ, P's second column;
  // C_{-j} = C_j. 20000 steps: |Φ^j| has decayed by e^{-λ ω₀ j Δ} = e^{-200}.
  double sum_c2 = p.p22 * p.p22;
  double v1 = p.p12, v2 = p.p22;
  for (int j = 1; j < 20000; ++j) {
    const double n1 = t.f11 * v1 + t.f12 * v2, n2 = t.f21 * v1 + t.f22 * v2;
    v1 = n1, v2 = n2;
    sum_c2 += 2.0 * v2 * v2;
  }
  constexpr int n = 2'000'000;
  double sum = 0.0, squares = 0.0;
  for (int k = 0; k < n; ++k, response.advance()) {
    sum += response.start();
    squares += response.start() * response.start();
  }
  const double mean = sum / n;
  const double variance = squares / n - mean * mean;
  const double se = std::sqrt(2.0 * sum_c2 / n);
  EXPECT_NEAR(variance, p.p22, 5.0 * se);
  EXPECT_LT(se, 0.01 * p.p22);  // the check is tight: 5 standard errors are under 5 %
}

// The averaged periodogram of a long seeded run (Hann window, 50 % overlap, a plain DFT)
// peaks at ω₀ within the frequency resolution 2π/(N Δ).
TEST(LinearWaveResponse, PowerSpectrumPeaksAtThePeakFrequency) {
  const double step = 0.1;
  constexpr int N = 512;        // samples per segment: resolution 2π/51.2 s = 0.123 rad/s
  constexpr int segments = 400;
  std::vector<double> window(N), cosine(N), sine(N);
  for (int i = 0; i < N; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / N);
    cosine[i] = std::cos(2.0 * std::numbers::pi * i / N);
    sine[i] = std::sin(2.0 * std::numbers::pi * i / N);
  }
  for (double w0 : {0.6, 1.0, 1.8}) {
    LinearWaveResponse response(w0, 0.1, 1.0, step, 11);
    std::vector<double> y((segments + 1) * N / 2);
    for (double& v : y) {
      v = response.start();
      response.advance();
    }
    std::vector<double> power(N / 2 + 1, 0.0);
    std::vector<double> segment(N);
    for (int m = 0; m < segments; ++m) {
      for (int i = 0; i < N; ++i) segment[i] = window[i] * y[m * N / 2 + i];
      for (int k = 1; k <= N / 2; ++k) {
        double re = 0.0, im = 0.0;
        for (int i = 0; i < N; ++i) {
          const int phase = (k * i) % N;
          re += segment[i] * cosine[phase];
          im -= segment[i] * sine[phase];
        }
        power[k] += re * re + im * im;
      }
    }
    const auto peak = std::max_element(power.begin() + 1, power.end()) - power.begin();
    const double resolution = 2.0 * std::numbers::pi / (N * step);
    EXPECT_LE(std::abs(static_cast<double>(peak) * resolution - w0), resolution) << "w0 = " << w0;
  }
}

TEST(LinearWaveResponse, AmplitudeResponsePeaksAtOmega0WithKOverTwoLambdaOmega0) {
  const double w0 = 1.26, gain = 0.9;
  for (double damping : {0.05, 0.1, 0.5, 1.5}) {
    const double peak = LinearWaveResponse::amplitude_response(w0, w0, damping, gain);
    EXPECT_NEAR(peak, gain / (2.0 * damping * w0), 1e-15 * peak);
    double best = 0.0, best_w = 0.0;
    for (int i = 1; i <= 50000; ++i) {
      const double w = 1e-4 * i;
      const double h = LinearWaveResponse::amplitude_response(w, w0, damping, gain);
      if (h > best) best = h, best_w = w;
    }
    EXPECT_NEAR(best_w, w0, 1e-4);
    EXPECT_LE(best, peak);
  }
  // Fossen's matching: with K_w = 2 λ ω₀ σ_w and σ_w² = S(ω₀), |h(jω₀)|² is the spectrum's peak.
  const WaveParams sea{.significant_height = 2.0};
  const double k = sea.response_gain(), w = sea.resolved_peak_frequency();
  const double h = LinearWaveResponse::amplitude_response(w, w, sea.damping, k);
  EXPECT_NEAR(h * h, trackline::modified_pm_spectrum(2.0, w, w), 1e-15);
}

TEST(LinearWaveResponse, SameSeedSameBitsZeroGainPlusZeroAndValidation) {
  LinearWaveResponse a(1.0, 0.1, 1.0, 0.1, 8), b(1.0, 0.1, 1.0, 0.1, 8), c(1.0, 0.1, 1.0, 0.1, 9);
  int differ = 0;
  for (int k = 0; k < 1000; ++k, a.advance(), b.advance(), c.advance()) {
    ASSERT_EQ(bits(a.middle()), bits(b.middle()));
    differ += a.end() != c.end();
  }
  EXPECT_EQ(differ, 1000);
  LinearWaveResponse off(1.0, 0.1, 0.0, 0.1, 8);
  for (int k = 0; k < 100; ++k, off.advance())
    for (double s : {0.0, 0.02, 0.05, 0.1}) ASSERT_EQ(bits(off.value_at(s)), 0u);
  EXPECT_THROW(LinearWaveResponse(0.0, 0.1, 1.0, 0.1, 1), ParameterError);
  EXPECT_THROW(LinearWaveResponse(1.0, 0.0, 1.0, 0.1, 1), ParameterError);
  EXPECT_THROW(LinearWaveResponse(1.0, 0.1, std::nan(""), 0.1, 1), ParameterError);
  EXPECT_THROW(LinearWaveResponse(1.0, 0.1, 1.0, 0.0, 1), ParameterError);
}

// ---- the spectrum (M44) ------------------------------------------------------------------------

TEST(WaveSpectrum, ModifiedPiersonMoskowitzPeaksAtOmega0WithAreaHsSquaredOver16) {
  const double hs = 3.0, w0 = 0.7;
  double best = 0.0, best_w = 0.0, area = 0.0;
  const double dw = 1e-4;
  for (int i = 1; i <= 400000; ++i) {  // to 40 rad/s; the tail beyond adds (5/64) H_s² (ω₀/40)⁴
    const double w = dw * i;
    const double s = trackline::modified_pm_spectrum(hs, w0, w);
    area += s * dw;
    if (s > best) best = s, best_w = w;
  }
  EXPECT_NEAR(best_w, w0, dw);
  EXPECT_NEAR(area, hs * hs / 16.0, 1e-6);
  EXPECT_NEAR(trackline::wave_intensity(hs, w0), std::sqrt(0.3125 * std::exp(-1.25) * hs * hs / w0), 1e-15);
}

TEST(WaveSpectrum, PiersonMoskowitzPeakFrequencyOfTheSignificantHeight) {
  EXPECT_NEAR(trackline::pm_peak_frequency(1.0), 1.2589966593355064, 1e-15);
  for (double hs : {0.5, 1.0, 4.0, 12.0}) {
    EXPECT_NEAR(trackline::pm_peak_frequency(hs) * std::sqrt(hs), 1.2589966593355064, 1e-14);
    // The same as 0.877 g/V with the wind speed of hs2vw.m, V = sqrt(H_s g / 0.21).
    const double v = std::sqrt(hs * trackline::wave_gravity / 0.21);
    EXPECT_NEAR(trackline::pm_peak_frequency(hs), std::pow(0.8 * 0.74, 0.25) * trackline::wave_gravity / v, 1e-14);
  }
  const WaveParams sea{.significant_height = 1.0};
  EXPECT_EQ(sea.resolved_peak_frequency(), trackline::pm_peak_frequency(1.0));
  EXPECT_NEAR(sea.intensity() * sea.intensity(), 0.07111436583641488, 1e-16);
  EXPECT_EQ((WaveParams{.significant_height = 1.0, .peak_frequency = 0.5}).resolved_peak_frequency(), 0.5);
  EXPECT_EQ(WaveParams{}.response_gain(), 0.0);
}

// M48's default: k_r = 1 rad/s² per m gives an RMS wave yaw acceleration of 0.0946 rad/s² per
// metre of H_s, whatever ω₀ (λ ω₀ σ_w² = λ (5/16) e^{-5/4} H_s²).
TEST(WaveSpectrum, DefaultYawGainGivesTheDocumentedRms) {
  for (double hs : {0.5, 1.0, 2.0}) {
    for (double w0 : {0.0, 0.8, 1.6}) {
      const WaveParams sea{.significant_height = hs, .peak_frequency = w0};
      const double rms = sea.yaw_gain * std::sqrt(LinearWaveResponse::continuous_output_variance(
                                            sea.resolved_peak_frequency(), sea.damping, sea.response_gain()));
      EXPECT_NEAR(rms, 0.09462174645334412 * hs, 1e-14);
    }
  }
}

// ---- the parameters ------------------------------------------------------------------------

template <class P>
void expect_refused(P params, const char* where, const char* key) {
  try {
    validate_params(params, where);
    ADD_FAILURE() << where << '.' << key << " accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.where(), std::string(where) + '.' + key);
  }
}

TEST(SeaParams, ValidationNamesTheKey) {
  const double nan = std::nan(""), inf = INFINITY;
  EXPECT_NO_THROW(validate_params(CurrentParams{}, "current"));
  EXPECT_NO_THROW(validate_params(WaveParams{}, "waves"));
  EXPECT_NO_THROW(validate_params(SensorNoiseParams{}, "sensor_noise"));
  expect_refused(CurrentParams{.speed = -1.0}, "current", "speed");
  expect_refused(CurrentParams{.direction = inf}, "current", "direction");
  expect_refused(CurrentParams{.speed_sigma = nan}, "current", "speed_sigma");
  expect_refused(CurrentParams{.direction_sigma = -0.1}, "current", "direction_sigma");
  expect_refused(CurrentParams{.time_constant = 0.0}, "current", "time_constant");
  expect_refused(CurrentParams{.seed = 1.5}, "current", "seed");
  expect_refused(WaveParams{.significant_height = -1.0}, "waves", "significant_height");
  expect_refused(WaveParams{.peak_frequency = -0.5}, "waves", "peak_frequency");
  expect_refused(WaveParams{.damping = 0.0}, "waves", "damping");
  expect_refused(WaveParams{.yaw_gain = nan}, "waves", "yaw_gain");
  expect_refused(WaveParams{.heading_gain = inf}, "waves", "heading_gain");
  expect_refused(WaveParams{.seed = -1.0}, "waves", "seed");
  expect_refused(WaveParams{.seed = 9007199254740994.0}, "waves", "seed");  // 2^53 + 2
  EXPECT_NO_THROW(validate_params(WaveParams{.seed = 9007199254740992.0}, "waves"));
  expect_refused(SensorNoiseParams{.position = -1.0}, "sensor_noise", "position");
  expect_refused(SensorNoiseParams{.heading = nan}, "sensor_noise", "heading");
  expect_refused(SensorNoiseParams{.yaw_rate = -1e-9}, "sensor_noise", "yaw_rate");
  expect_refused(SensorNoiseParams{.seed = inf}, "sensor_noise", "seed");
  EXPECT_THROW(SeaProcess(0.0), ParameterError);
  EXPECT_THROW(SeaProcess(CurrentParams{.speed = -1.0}, WaveParams{}, SensorNoiseParams{}, 0.1), ParameterError);
}

// ---- SeaProcess ----------------------------------------------------------------------------

/// Every channel on.
struct RoughSea {
  CurrentParams current{.speed = 0.6, .direction = 2.0, .speed_sigma = 0.1, .direction_sigma = 0.2,
                        .time_constant = 30.0, .seed = 1};
  WaveParams waves{.significant_height = 1.5, .yaw_gain = 1.0, .heading_gain = 0.02, .seed = 2};
  SensorNoiseParams sensors{.position = 0.5, .heading = 0.01, .yaw_rate = 0.002, .seed = 3};
  double step = 0.01;
  [[nodiscard]] SeaProcess make() const { return SeaProcess(current, waves, sensors, step); }
};

void expect_plus_zero(const SeaProcess::Sample& s) {
  ASSERT_EQ(bits(s.current_north), 0u);
  ASSERT_EQ(bits(s.current_east), 0u);
  ASSERT_EQ(bits(s.wave_yaw_acceleration), 0u);
  ASSERT_EQ(bits(s.wave_heading), 0u);
}

TEST(SeaProcess, ZeroParametersGiveExactlyZero) {
  const double step = 0.01;
  // The default, and seas that are switched off in other ways: no speed (whatever the
  // direction: no 0 cos(π) = -0), waves without a channel to act on.
  for (const SeaProcess& start :
       {SeaProcess(step), SeaProcess(CurrentParams{.direction = std::numbers::pi, .seed = 5},
                                     WaveParams{.significant_height = 2.0, .yaw_gain = 0.0, .seed = 6},
                                     SensorNoiseParams{.seed = 7}, step)}) {
    SeaProcess sea = start;
    EXPECT_TRUE(sea.calm());
    for (int k = 0; k < 1000; ++k, sea.advance()) {
      expect_plus_zero(sea.start());
      expect_plus_zero(sea.middle());
      expect_plus_zero(sea.end());
      expect_plus_zero(sea.at(0.3 * step));
      const auto n = sea.sensor_noise();
      ASSERT_EQ(bits(n.position_north) | bits(n.position_east) | bits(n.heading) | bits(n.yaw_rate), 0u);
    }
  }
  EXPECT_FALSE(RoughSea{}.make().calm());
}

TEST(SeaProcess, StageSamplesAreTheGeneratorsValues) {
  const RoughSea rough;
  SeaProcess sea = rough.make();
  const double h = rough.step;
  for (int k = 0; k < 500; ++k, sea.advance()) {
    const auto expected = [&](double s) {
      const double speed = rough.current.speed + sea.current_speed_variation().value_at(s);
      const double direction = rough.current.direction + sea.current_direction_variation().value_at(s);
      const double y = sea.wave_response().value_at(s);
      const trackline::math::SineCosine towards =
          trackline::math::sincos(direction);  // the simulation's functions (M0a)
      return SeaProcess::Sample{speed * towards.cos, speed * towards.sin, rough.waves.yaw_gain * y,
                                rough.waves.heading_gain * y};
    };
    for (const auto& [s, got] : {std::pair{0.0, sea.start()}, std::pair{h / 2, sea.middle()}, std::pair{h, sea.end()},
                                 std::pair{0.37 * h, sea.at(0.37 * h)}}) {
      const SeaProcess::Sample want = expected(s);
      ASSERT_EQ(bits(got.current_north), bits(want.current_north)) << s;
      ASSERT_EQ(bits(got.current_east), bits(want.current_east)) << s;
      ASSERT_EQ(bits(got.wave_yaw_acceleration), bits(want.wave_yaw_acceleration)) << s;
      ASSERT_EQ(bits(got.wave_heading), bits(want.wave_heading)) << s;
    }
    ASSERT_EQ(bits(sea.at(h / 2).wave_yaw_acceleration), bits(sea.middle().wave_yaw_acceleration));
    ASSERT_EQ(bits(sea.middle().wave_yaw_acceleration),
              bits(rough.waves.yaw_gain * sea.wave_response().value_at(h / 2)));
    const SeaProcess::Sample end = sea.end();
    SeaProcess next = sea;
    next.advance();
    ASSERT_EQ(bits(next.start().current_north), bits(end.current_north));
    ASSERT_EQ(bits(next.start().wave_yaw_acceleration), bits(end.wave_yaw_acceleration));
  }
}

TEST(SeaProcess, CurrentFlowsTowardsItsDirectionClockwiseFromNorth) {
  const auto at = [](double direction) {
    return SeaProcess(CurrentParams{.speed = 2.0, .direction = direction}, WaveParams{}, SensorNoiseParams{}, 0.1)
        .start();
  };
  EXPECT_EQ(at(0.0).current_north, 2.0);  // towards north
  EXPECT_EQ(at(0.0).current_east, 0.0);
  EXPECT_NEAR(at(std::numbers::pi / 2).current_north, 0.0, 1e-15);  // towards east
  EXPECT_EQ(at(std::numbers::pi / 2).current_east, 2.0);
  EXPECT_NEAR(at(-std::numbers::pi / 2).current_east, -2.0, 1e-15);  // towards west
}

// The values at the step boundaries, the sensor noise and the draws do not depend on how
// often, or where, the interval was queried in between.
TEST(SeaProcess, QueriesDoNotChangeTheDraws) {
  SeaProcess quiet = RoughSea{}.make(), busy = RoughSea{}.make();
  const double h = RoughSea{}.step;
  double sink = 0.0;
  for (int k = 0; k < 2000; ++k) {
    for (int q = 0; q < k % 7; ++q) {
      sink += busy.middle().wave_yaw_acceleration + busy.at(h * q / 7.0).current_north + busy.over_step().end.wave_heading;
      sink += busy.sensor_noise().heading;
    }
    ASSERT_EQ(bits(quiet.start().wave_yaw_acceleration), bits(busy.start().wave_yaw_acceleration));
    ASSERT_EQ(bits(quiet.end().current_east), bits(busy.end().current_east));
    ASSERT_EQ(bits(quiet.sensor_noise().position_north), bits(busy.sensor_noise().position_north));
    quiet.advance();
    busy.advance();
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(quiet.interval(), 2000u);
}

TEST(SeaProcess, ChannelsDrawFromIndependentStreams) {
  const RoughSea rough;
  const auto run = [](const RoughSea& r) {
    struct Trace {
      std::vector<std::uint64_t> current, waves, position, heading;
    } trace;
    SeaProcess sea = r.make();
    for (int k = 0; k < 300; ++k, sea.advance()) {
      trace.current.push_back(bits(sea.middle().current_north) ^ bits(sea.end().current_east));
      trace.waves.push_back(bits(sea.middle().wave_yaw_acceleration));
      trace.position.push_back(bits(sea.sensor_noise().position_east));
      trace.heading.push_back(bits(sea.sensor_noise().heading));
    }
    return trace;
  };
  const auto base = run(rough);
  RoughSea no_sensors = rough;
  no_sensors.sensors = {};
  RoughSea no_waves = rough;
  no_waves.waves.significant_height = 0.0;
  RoughSea other_wave_seed = rough;
  other_wave_seed.waves.seed = 12;
  RoughSea no_position_noise = rough;
  no_position_noise.sensors.position = 0.0;
  RoughSea same_seeds = rough;  // equal seeds in every section: still distinct streams
  same_seeds.current.seed = same_seeds.waves.seed = same_seeds.sensors.seed = 4;

  const auto t1 = run(no_sensors);
  EXPECT_EQ(t1.current, base.current);
  EXPECT_EQ(t1.waves, base.waves);
  const auto t2 = run(no_waves);
  EXPECT_EQ(t2.current, base.current);
  EXPECT_EQ(t2.position, base.position);
  const auto t3 = run(other_wave_seed);
  EXPECT_EQ(t3.current, base.current);
  EXPECT_EQ(t3.heading, base.heading);
  EXPECT_NE(t3.waves, base.waves);
  const auto t4 = run(no_position_noise);
  EXPECT_EQ(t4.heading, base.heading);
  const auto t5 = run(same_seeds);
  EXPECT_NE(t5.position, t5.heading);
  // The position noise's two axes draw from two streams.
  SeaProcess sea = rough.make();
  EXPECT_NE(sea.sensor_noise().position_north, sea.sensor_noise().position_east);
}

TEST(SeaProcess, NothingAllocatesAfterConstruction) {
  SeaProcess sea = RoughSea{}.make();
  double sink = 0.0;
  const long before = trackline::test::allocations();
  for (int k = 0; k < 1000; ++k) {
    sink += sea.over_step().middle.wave_yaw_acceleration + sea.at(0.003).current_north + sea.sensor_noise().yaw_rate;
    sea.advance();
  }
  EXPECT_EQ(trackline::test::allocations(), before);
  EXPECT_TRUE(std::isfinite(sink));
  static_assert(noexcept(sea.advance()) && noexcept(sea.at(0.1)) && noexcept(sea.over_step()));
}

}  // namespace test_sea
