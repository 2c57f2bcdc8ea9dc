// Nomoto identification (study/identification.hpp, docs/model.md M60-M67): synthetic zig-zag
// records of vessels with known parameters, simulated here by an RK4 loop of its own (50 steps
// per sample, far finer than the fit's), recovered by fit_nomoto.
//
// Set TRACKLINE_TEST_VERBOSE=1 to print the measured recovery numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/identification.hpp"
#include "trackline/study/random.hpp"

namespace trackline {
namespace test_identification {

constexpr double deg = std::numbers::pi / 180.0;

struct TrueVessel {
  double K;       ///< [1/s]
  double T;       ///< [s]
  double alpha;   ///< [s^2]
  double offset;  ///< delta_0 [rad]
};

/// The paper's LanXin USV (paper section 5) and a strongly nonlinear vessel whose cubic term
/// is 7 % (10/10) and 23 % (20/20) of r at the zig-zag's largest yaw rate.
constexpr TrueVessel lanxin{0.707, 0.332, 0.001, 0.0};
constexpr TrueVessel nonlinear{0.3, 12.0, 40.0, 0.0};

/// A zig-zag delta_z/psi_z: rudder to +delta_z, reversed at the samples where the heading
/// change has reached +-psi_z, held between samples (the fit's zero-order hold). RK4 with
/// `substeps` steps per sample of T r' + r + alpha r^3 = K (delta + delta_0), psi' = r.
ManoeuvreRecord zigzag(const TrueVessel& v, double rudder_deg, double heading_deg, double dt, double duration,
                       int substeps = 50) {
  ManoeuvreRecord rec;
  rec.sample_time = dt;
  const auto n = static_cast<std::size_t>(std::lround(duration / dt));
  double r = 0.0, psi = 0.0, side = 1.0;
  auto f = [&](double rate, double delta) { return (-(rate + v.alpha * rate * rate * rate) + v.K * (delta + v.offset)) / v.T; };
  for (std::size_t k = 0; k < n; ++k) {
    if (side > 0.0 && psi >= heading_deg * deg) side = -1.0;
    else if (side < 0.0 && psi <= -heading_deg * deg) side = 1.0;
    const double delta = side * rudder_deg * deg;
    rec.rudder.push_back(delta);
    rec.yaw_rate.push_back(r);
    rec.heading.push_back(psi);
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) {
      const double k1 = f(r, delta), k2 = f(r + 0.5 * h * k1, delta), k3 = f(r + 0.5 * h * k2, delta),
                   k4 = f(r + h * k3, delta);
      psi += h / 6.0 * (r + 2.0 * (r + 0.5 * h * k1) + 2.0 * (r + 0.5 * h * k2) + (r + h * k3));
      r += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return rec;
}

ManoeuvreRecord without_heading(ManoeuvreRecord rec) {
  rec.heading.clear();
  return rec;
}

double relative_error(double estimate, double truth) { return std::abs(estimate - truth) / std::abs(truth); }

bool verbose() { return std::getenv("TRACKLINE_TEST_VERBOSE") != nullptr; }

void report(const char* label, const NomotoFit& fit, const TrueVessel& v) {
  if (!verbose()) return;
  std::printf(
      "%s: K %.10g (rel err %.2e, CI half %.2e) T %.10g (rel err %.2e, CI half %.2e) alpha %.10g (rel err %.2e, "
      "CI [%.6g, %.6g]) delta0 %.3e (SE %.2e) rms %.3e R2 %.8f it %d conv %d substeps %d rho1 %.2f share %.3g "
      "relSE %.3g corr %.4f\n  warning: %s\n",
      label, fit.K.value, relative_error(fit.K.value, v.K), fit.K.ci95_high - fit.K.value, fit.T.value,
      relative_error(fit.T.value, v.T), fit.T.ci95_high - fit.T.value, fit.alpha.value,
      relative_error(fit.alpha.value, v.alpha), fit.alpha.ci95_low, fit.alpha.ci95_high, fit.rudder_offset.value,
      fit.rudder_offset.standard_error, fit.residual_rms, fit.r_squared, fit.iterations, fit.converged ? 1 : 0,
      fit.substeps, fit.residual_autocorrelation, fit.alpha_identifiability.cubic_contribution,
      fit.alpha_identifiability.relative_standard_error, fit.alpha_identifiability.correlation_with_linear_term,
      fit.warning.c_str());
}

// ---- (1) noise-free: the strongly nonlinear vessel --------------------------------------------

struct ZigZagCase {
  double rudder_deg, heading_deg;
};

class NoiseFreeNonlinear : public ::testing::TestWithParam<ZigZagCase> {};

TEST_P(NoiseFreeNonlinear, RecoversKTAndAlpha) {
  const ZigZagCase c = GetParam();
  const ManoeuvreRecord rec = zigzag(nonlinear, c.rudder_deg, c.heading_deg, 0.5, 400.0);
  for (bool heading : {false, true}) {
    const NomotoFit fit = fit_nomoto(heading ? rec : without_heading(rec));
    report(heading ? "nonlinear noise-free with heading" : "nonlinear noise-free", fit, nonlinear);
    EXPECT_TRUE(fit.converged);
    EXPECT_LT(relative_error(fit.K.value, nonlinear.K), 1e-6);
    EXPECT_LT(relative_error(fit.T.value, nonlinear.T), 1e-6);
    EXPECT_LT(relative_error(fit.alpha.value, nonlinear.alpha), 0.01);
    EXPECT_LT(std::abs(fit.rudder_offset.value), 1e-7);
    EXPECT_TRUE(fit.alpha_identifiability.identifiable);
    EXPECT_EQ(fit.warning.find("alpha cannot"), std::string::npos) << fit.warning;
    EXPECT_GT(fit.alpha_identifiability.cubic_contribution, 0.05);
    EXPECT_GT(fit.r_squared, 1.0 - 1e-9);
    // Noise-free, the only residual is the fit's own RK4 discretisation error (about 1e-11
    // rad/s), which is systematic: T absorbs it (a bias near 1e-8) while the intervals, built
    // from that residual, are 1e-10 wide. So the intervals are not asserted here but with a
    // little white noise below; the warning says why (correlated residuals).
    EXPECT_NE(fit.warning.find("residuals are correlated"), std::string::npos) << fit.warning;
  }
}

// With white noise of 1e-6 rad/s (5e-5 of the largest r) the intervals are honest: each
// contains its true value, and the estimates are still within 1e-4.
TEST_P(NoiseFreeNonlinear, NearlyNoiseFreeIntervalsContainTheTruth) {
  const ZigZagCase c = GetParam();
  ManoeuvreRecord rec = without_heading(zigzag(nonlinear, c.rudder_deg, c.heading_deg, 0.5, 400.0));
  io::Random random(11);
  for (double& r : rec.yaw_rate) r += 1e-6 * random.normal();
  const NomotoFit fit = fit_nomoto(rec);
  report("nonlinear sigma 1e-6", fit, nonlinear);
  EXPECT_TRUE(fit.K.contains(nonlinear.K));
  EXPECT_TRUE(fit.T.contains(nonlinear.T));
  EXPECT_TRUE(fit.alpha.contains(nonlinear.alpha));
  EXPECT_TRUE(fit.rudder_offset.contains(0.0));
  EXPECT_LT(relative_error(fit.K.value, nonlinear.K), 1e-4);
  EXPECT_LT(relative_error(fit.T.value, nonlinear.T), 1e-4);
  EXPECT_LT(relative_error(fit.alpha.value, nonlinear.alpha), 1e-3);
  EXPECT_EQ(fit.warning, "");
}

INSTANTIATE_TEST_SUITE_P(ZigZags, NoiseFreeNonlinear, ::testing::Values(ZigZagCase{10, 10}, ZigZagCase{20, 20}));

// ---- (2) the paper's LanXin vessel ---------------------------------------------------------

class LanXin : public ::testing::TestWithParam<ZigZagCase> {};

// The LanXin's alpha = 0.001 s^2 makes alpha r^3 at most 1.5e-5 (10/10) or 6e-5 (20/20) of r:
// no zig-zag excites it. Noise-free, the fit still finds K and T to 1e-6 and even alpha to
// 1e-6 (measured 5e-7: without noise nothing hides the cubic term), but it must say that alpha
// is not identifiable and why: any real record's noise or unmodelled dynamics exceeds 1e-5 of
// r. (The intervals are not asserted noise-free, see NoiseFreeNonlinear; the noisy test below
// asserts them.)
TEST_P(LanXin, KAndTRecoveredAlphaFlaggedAsNotExcited) {
  const ZigZagCase c = GetParam();
  const ManoeuvreRecord rec = without_heading(zigzag(lanxin, c.rudder_deg, c.heading_deg, 0.1, 60.0));
  const NomotoFit fit = fit_nomoto(rec);
  report("LanXin noise-free", fit, lanxin);
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(relative_error(fit.K.value, lanxin.K), 1e-6);
  EXPECT_LT(relative_error(fit.T.value, lanxin.T), 1e-6);
  EXPECT_FALSE(fit.alpha_identifiability.identifiable);
  EXPECT_LT(fit.alpha_identifiability.cubic_contribution, 1e-4);
  EXPECT_NE(fit.warning.find("cannot excite"), std::string::npos) << fit.warning;
  EXPECT_NE(fit.warning.find("zig-zag"), std::string::npos) << fit.warning;
  EXPECT_NE(fit.warning.find("turning circle"), std::string::npos) << fit.warning;
  EXPECT_LT(relative_error(fit.alpha.value, lanxin.alpha), 1e-5);
}

// With a realistic gyro (sigma = 0.002 rad/s, 1.6 % of the largest r) K and T stay within 1 %,
// alpha is lost in the noise: the warning is there and the interval contains the truth.
TEST_P(LanXin, WithNoiseKAndTWithinOnePercentAlphaWarned) {
  const ZigZagCase c = GetParam();
  ManoeuvreRecord rec = without_heading(zigzag(lanxin, c.rudder_deg, c.heading_deg, 0.1, 60.0));
  io::Random random(20180601);
  for (double& r : rec.yaw_rate) r += 0.002 * random.normal();
  const NomotoFit fit = fit_nomoto(rec);
  report("LanXin noisy", fit, lanxin);
  EXPECT_LT(relative_error(fit.K.value, lanxin.K), 0.01);
  EXPECT_LT(relative_error(fit.T.value, lanxin.T), 0.01);
  EXPECT_FALSE(fit.alpha_identifiability.identifiable);
  EXPECT_NE(fit.warning.find("cannot excite"), std::string::npos) << fit.warning;
  EXPECT_TRUE(fit.alpha.contains(lanxin.alpha)) << fit.alpha.ci95_low << " " << fit.alpha.ci95_high;
  EXPECT_TRUE(fit.K.contains(lanxin.K));
  EXPECT_TRUE(fit.T.contains(lanxin.T));
}

INSTANTIATE_TEST_SUITE_P(ZigZags, LanXin, ::testing::Values(ZigZagCase{10, 10}, ZigZagCase{20, 20}));

// ---- (3) noise: coverage of the 95 % intervals ---------------------------------------------

struct NoiseCase {
  const char* name;
  TrueVessel vessel;
  ZigZagCase zz;
  double dt, duration, sigma_r;  ///< [s], [s], [rad/s]
  double sigma_psi = 0.0;        ///< heading noise [rad]; 0: the record has no heading
};

class Coverage : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(Coverage, TrueValuesInsideTheIntervals) {
  const NoiseCase c = GetParam();
  ManoeuvreRecord clean = zigzag(c.vessel, c.zz.rudder_deg, c.zz.heading_deg, c.dt, c.duration);
  if (c.sigma_psi == 0.0) clean.heading.clear();
  NomotoFitOptions options;
  if (c.sigma_psi > 0.0) options.heading_weight = c.sigma_r / c.sigma_psi;  // the ML weight (M63)
  // 50 seeds, at least 40 inside: with 200 seeds each interval's measured coverage is
  // 92.5-97 % (docs/model.md, Nomoto identification), and with only 20 seeds a coverage of
  // 92.5 % falls below 16 of 20 for one of the 16 intervals checked here far too often.
  constexpr int seeds = 50;
  int inside_K = 0, inside_T = 0, inside_alpha = 0, inside_offset = 0;
  double rms_sum = 0.0, heading_rms_sum = 0.0;
  for (int s = 0; s < seeds; ++s) {
    ManoeuvreRecord rec = clean;
    io::Random random(io::case_seed(20180601, static_cast<std::uint64_t>(s)));
    for (double& r : rec.yaw_rate) r += c.sigma_r * random.normal();
    for (double& psi : rec.heading) psi += c.sigma_psi * random.normal();
    const NomotoFit fit = fit_nomoto(rec, options);
    heading_rms_sum += fit.heading_residual_rms;
    inside_K += fit.K.contains(c.vessel.K);
    inside_T += fit.T.contains(c.vessel.T);
    inside_alpha += fit.alpha.contains(c.vessel.alpha);
    inside_offset += fit.rudder_offset.contains(c.vessel.offset);
    rms_sum += fit.residual_rms;
    EXPECT_TRUE(fit.converged) << "seed " << s;
    if (verbose() && s == 0) report(c.name, fit, c.vessel);
  }
  const double rms = rms_sum / seeds;
  if (verbose())
    std::printf("%s coverage of %d: K %d T %d alpha %d delta0 %d; mean residual RMS %.4e (sigma %.4e)\n", c.name,
                seeds, inside_K, inside_T, inside_alpha, inside_offset, rms, c.sigma_r);
  EXPECT_GE(inside_K, 40);
  EXPECT_GE(inside_T, 40);
  EXPECT_GE(inside_alpha, 40);
  EXPECT_GE(inside_offset, 40);
  EXPECT_NEAR(rms / c.sigma_r, 1.0, 0.05);
  if (c.sigma_psi > 0.0) EXPECT_NEAR(heading_rms_sum / seeds / c.sigma_psi, 1.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Seeds, Coverage,
                         ::testing::Values(NoiseCase{"nonlinear 20/20", nonlinear, {20, 20}, 0.5, 400.0, 0.002},
                                           NoiseCase{"nonlinear 10/10", nonlinear, {10, 10}, 0.5, 400.0, 0.001},
                                           NoiseCase{"LanXin 10/10", lanxin, {10, 10}, 0.1, 60.0, 0.002},
                                           NoiseCase{"nonlinear 20/20 with heading", nonlinear, {20, 20}, 0.5, 400.0,
                                                     0.002, 0.01}),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// A compass heading wrapped to [-pi, pi) gives the same fit as the continuous one.
TEST(Identification, UnwrapsTheHeading) {
  ManoeuvreRecord rec = zigzag(nonlinear, 20, 20, 0.5, 400.0);
  io::Random random(5);
  for (double& psi : rec.heading) psi += 3.0 + 0.01 * random.normal();  // crosses pi
  ManoeuvreRecord wrapped = rec;
  for (double& psi : wrapped.heading) psi = std::remainder(psi, 2.0 * std::numbers::pi);
  ASSERT_LT(*std::min_element(wrapped.heading.begin(), wrapped.heading.end()), -2.5);
  const NomotoFit a = fit_nomoto(rec), b = fit_nomoto(wrapped);
  EXPECT_NEAR(a.K.value, b.K.value, 1e-12);
  EXPECT_NEAR(a.T.value, b.T.value, 1e-9);
  EXPECT_NEAR(a.heading_residual_rms, b.heading_residual_rms, 1e-12);
  // The heading noise (0.01 rad, weighted 0.1 1/s) moves K by about 1.4e-4 (measured).
  EXPECT_LT(relative_error(a.K.value, nonlinear.K), 1e-3);
}

// ---- (4) rudder offset ------------------------------------------------------------------------

TEST(Identification, RecoversARudderOffset) {
  for (const TrueVessel v : {TrueVessel{0.3, 12.0, 40.0, 0.02}, TrueVessel{0.707, 0.332, 0.001, -0.015}}) {
    const double dt = v.T > 1.0 ? 0.5 : 0.1;
    const ManoeuvreRecord rec = without_heading(zigzag(v, 20, 20, dt, v.T > 1.0 ? 400.0 : 60.0));
    const NomotoFit fit = fit_nomoto(rec);
    report("offset", fit, v);
    EXPECT_LT(std::abs(fit.rudder_offset.value - v.offset), 1e-7);
    EXPECT_LT(relative_error(fit.K.value, v.K), 1e-6);
    EXPECT_LT(relative_error(fit.T.value, v.T), 1e-6);
    // Without the offset in the model, the fit is worse and the estimates biased.
    NomotoFitOptions no_offset;
    no_offset.fit_rudder_offset = false;
    const NomotoFit biased = fit_nomoto(rec, no_offset);
    EXPECT_EQ(biased.rudder_offset.value, 0.0);
    EXPECT_FALSE(biased.rudder_offset.fitted);
    EXPECT_GT(biased.residual_rms, 100.0 * fit.residual_rms);
  }
}

// ---- (5) bad records and options ---------------------------------------------------------------

void expect_refused(const ManoeuvreRecord& rec, const std::string& where, const std::string& text,
                    const NomotoFitOptions& options = {}) {
  try {
    (void)fit_nomoto(rec, options);
    ADD_FAILURE() << "accepted; expected " << text;
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.where(), where) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(Identification, RefusesBadRecords) {
  const ManoeuvreRecord good = zigzag(nonlinear, 20, 20, 0.5, 100.0);
  ASSERT_NO_THROW((void)fit_nomoto(good));

  ManoeuvreRecord rec = good;
  rec.sample_time = 0.0;
  expect_refused(rec, "ManoeuvreRecord.sample_time", "ManoeuvreRecord.sample_time = 0 must be finite and > 0");
  rec.sample_time = std::nan("");
  expect_refused(rec, "ManoeuvreRecord.sample_time", "must be finite and > 0");

  rec = good;
  rec.rudder.resize(19);
  rec.yaw_rate.resize(19);
  rec.heading.resize(19);
  expect_refused(rec, "ManoeuvreRecord.yaw_rate", "the record is too short: 19 samples, at least 20 are needed");

  rec = good;
  rec.rudder.pop_back();
  expect_refused(rec, "ManoeuvreRecord", "rudder has 199 samples but yaw_rate has 200");

  rec = good;
  rec.heading.pop_back();
  expect_refused(rec, "ManoeuvreRecord.heading", "heading has 199 samples");

  rec = good;
  rec.yaw_rate[37] = std::numeric_limits<double>::infinity();
  expect_refused(rec, "ManoeuvreRecord.yaw_rate[37]", "ManoeuvreRecord.yaw_rate[37] = inf must be finite");
  rec = good;
  rec.rudder[5] = std::nan("");
  expect_refused(rec, "ManoeuvreRecord.rudder[5]", "= nan must be finite");
  rec = good;
  rec.heading[0] = std::nan("");
  expect_refused(rec, "ManoeuvreRecord.heading[0]", "must be finite");

  rec = good;
  for (double& d : rec.rudder) d = 0.1;
  expect_refused(rec, "ManoeuvreRecord.rudder", "the rudder is constant (0.1 rad throughout): there is nothing to identify");

  rec = good;
  for (double& r : rec.yaw_rate) r = 0.0;
  expect_refused(rec, "ManoeuvreRecord", "the record does not determine 1/T");

  rec = good;
  for (double& r : rec.yaw_rate) r = 0.05;
  expect_refused(rec, "ManoeuvreRecord", "linearly dependent");
}

TEST(Identification, RefusesBadOptions) {
  const ManoeuvreRecord good = zigzag(nonlinear, 20, 20, 0.5, 100.0);
  auto with = [](auto change) {
    NomotoFitOptions o;
    change(o);
    return o;
  };
  expect_refused(good, "NomotoFitOptions.max_iterations", "NomotoFitOptions.max_iterations = 0 must be >= 1",
                 with([](auto& o) { o.max_iterations = 0; }));
  expect_refused(good, "NomotoFitOptions.tolerance", "must be finite and > 0",
                 with([](auto& o) { o.tolerance = -1.0; }));
  expect_refused(good, "NomotoFitOptions.fixed_alpha", "must be finite and >= 0",
                 with([](auto& o) { o.fixed_alpha = -1.0; }));
  expect_refused(good, "NomotoFitOptions.heading_weight", "must be finite and >= 0",
                 with([](auto& o) { o.heading_weight = std::nan(""); }));
  expect_refused(good, "NomotoFitOptions.equation_error_window", "must be >= 1",
                 with([](auto& o) { o.equation_error_window = 0; }));
  expect_refused(good, "NomotoFitOptions.equation_error_window", "too few equation-error rows",
                 with([](auto& o) { o.equation_error_window = 195; }));
  expect_refused(good, "NomotoFitOptions.substeps", "must be in [0, 1000]", with([](auto& o) { o.substeps = -1; }));
  expect_refused(good, "NomotoFitOptions.alpha_contribution_threshold", "must be in (0, 1)",
                 with([](auto& o) { o.alpha_contribution_threshold = 1.0; }));
}

// ---- (6) equation error alone against the output-error refinement ---------------------------

class Refinement : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(Refinement, DoesNotMakeTheFitWorse) {
  const NoiseCase c = GetParam();
  const ManoeuvreRecord clean = without_heading(zigzag(c.vessel, c.zz.rudder_deg, c.zz.heading_deg, c.dt, c.duration));
  for (int s = 0; s < 5; ++s) {
    ManoeuvreRecord rec = clean;
    io::Random random(io::case_seed(7, static_cast<std::uint64_t>(s)));
    for (double& r : rec.yaw_rate) r += c.sigma_r * random.normal();
    NomotoFitOptions ee_only;
    ee_only.output_error = false;
    const NomotoFit ee = fit_nomoto(rec, ee_only);
    const NomotoFit oe = fit_nomoto(rec);
    if (verbose() && s == 0) {
      report((std::string(c.name) + " equation error").c_str(), ee, c.vessel);
      report((std::string(c.name) + " output error").c_str(), oe, c.vessel);
    }
    // The same yaw-rate residual (simulated from r_0) scores both; r(0) fitted only in oe.
    EXPECT_LE(oe.residual_rms, ee.residual_rms) << "seed " << s;
    EXPECT_EQ(ee.iterations, 0);
    EXPECT_NE(ee.formulation.find("equation error"), std::string::npos);
    EXPECT_NE(oe.formulation.find("output error"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Refinement,
                         ::testing::Values(NoiseCase{"nonlinear 20/20 noise-free", nonlinear, {20, 20}, 0.5, 400.0, 0.0},
                                           NoiseCase{"nonlinear 20/20 noisy", nonlinear, {20, 20}, 0.5, 400.0, 0.002},
                                           NoiseCase{"LanXin 10/10 noisy", lanxin, {10, 10}, 0.1, 60.0, 0.002}),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

// ---- fixed alpha, the linear model -----------------------------------------------------------

TEST(Identification, FixedAlphaIsHeldAndNotReported) {
  const ManoeuvreRecord rec = without_heading(zigzag(nonlinear, 20, 20, 0.5, 400.0));
  NomotoFitOptions options;
  options.fit_alpha = false;
  options.fixed_alpha = nonlinear.alpha;
  const NomotoFit fit = fit_nomoto(rec, options);
  EXPECT_FALSE(fit.alpha.fitted);
  EXPECT_EQ(fit.alpha.value, nonlinear.alpha);
  EXPECT_EQ(fit.alpha.standard_error, 0.0);
  EXPECT_LT(relative_error(fit.K.value, nonlinear.K), 1e-6);
  EXPECT_LT(relative_error(fit.T.value, nonlinear.T), 1e-6);
  EXPECT_NE(fit.formulation.find("alpha fixed at 40 s^2"), std::string::npos) << fit.formulation;
}

// ---- the controller.model fragment -------------------------------------------------------------

TEST(Identification, ModelYamlReadsBackExactly) {
  ManoeuvreRecord rec = without_heading(zigzag(nonlinear, 20, 20, 0.5, 400.0));
  io::Random random(3);
  for (double& r : rec.yaw_rate) r += 0.002 * random.normal();
  const NomotoFit fit = fit_nomoto(rec);
  const std::string text = nomoto_model_yaml(fit, 7.7175, "trial 3, Lake Ontario\nsecond line");
  if (verbose()) std::printf("%s", text.c_str());
  const YAML::Node root = YAML::Load(text);
  const YAML::Node model = root["controller"]["model"];
  EXPECT_EQ(model["K"].as<double>(), fit.K.value);
  EXPECT_EQ(model["T"].as<double>(), fit.T.value);
  EXPECT_EQ(model["alpha"].as<double>(), std::max(fit.alpha.value, 0.0));
  EXPECT_EQ(model["speed"].as<double>(), 7.7175);
  EXPECT_EQ(model.size(), 4u);
  EXPECT_EQ(root.size(), 1u);
  EXPECT_NE(text.find("# trial 3, Lake Ontario\n# second line\n"), std::string::npos) << text;
  EXPECT_NE(text.find("95 % CI ["), std::string::npos);
  const NomotoParams params = fit.as_params(7.7175);
  EXPECT_EQ(params.K, fit.K.value);
  EXPECT_THROW((void)nomoto_model_yaml(fit, 0.0, ""), ParameterError);
  // The fragment is a scenario file the strict reader accepts as it is.
  EXPECT_NO_THROW((void)io::parse_scenario(text, "identified.yaml"));
}

TEST(Identification, ReportsNoConvergence) {
  ManoeuvreRecord rec = without_heading(zigzag(nonlinear, 20, 20, 0.5, 400.0));
  NomotoFitOptions options;
  options.max_iterations = 1;
  const NomotoFit fit = fit_nomoto(rec, options);
  EXPECT_FALSE(fit.converged);
  EXPECT_EQ(fit.iterations, 1);
  EXPECT_NE(fit.warning.find("did not converge in 1 iterations"), std::string::npos) << fit.warning;
  EXPECT_NE(nomoto_model_yaml(fit, 5.0, "").find("NOT converged"), std::string::npos);
}

}  // namespace test_identification
}  // namespace trackline
