// The design rule D1-D17 (control/design.hpp, docs/tuning.md): the paper's vessel without
// rudder limits gives the paper's gains bit for bit; elsewhere the caps hold, the bandwidth
// grows with the rudder, the time scales stay ordered, a given gain is kept and followed, and
// every derived set of gains is valid.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include "trackline/control/design.hpp"

namespace test_design {

using namespace trackline;

constexpr double none = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;

GainDesign derive_all(const NomotoParams& model, const YawInputLimits& limits, ControllerParams base = {}) {
  return design_gains(base, model, limits, [](std::string_view) { return false; });
}

double gain(const GainDesign& d, std::string_view key) {
  for (const DesignedGain& g : d.gains)
    if (g.key == key) return g.value;
  ADD_FAILURE() << "no gain " << key;
  return 0.0;
}

TEST(DesignRule, ThePapersVesselGivesThePapersGainsExactly) {
  const GainDesign d = derive_all(NomotoParams{}, YawInputLimits{});
  const ControllerParams paper{};
  ASSERT_EQ(d.gains.size(), gain_keys.size());
  for (const DesignedGain& g : d.gains) EXPECT_TRUE(g.derived) << g.key;
  // Bit for bit (==, not near): Table 2 and every paper output are unchanged under `derived`.
  EXPECT_EQ(d.controller.tlc.omega_n, 3.0);
  EXPECT_EQ(d.controller.tlc.zeta, 0.7);
  EXPECT_EQ(d.controller.tlc.k, 0.005);
  EXPECT_EQ(d.controller.tlc.sold.time_constant, paper.tlc.sold.time_constant);
  EXPECT_EQ(d.controller.ndo.gain, 1.0);
  EXPECT_EQ(d.controller.fdo.epsilon, 1.6);
  EXPECT_EQ(d.controller.fdo.lyapunov_weight, 1.0);
  EXPECT_EQ(d.controller.fdo.beta, 1000.0);
  EXPECT_EQ(d.controller.fdo.theta_bound, 10.0);
  EXPECT_EQ(d.controller.los.lookahead, 200.0);
  EXPECT_EQ(d.controller.los.integral_gain, 1.25);
  EXPECT_EQ(d.controller.los.adaptive_gain, paper.los.adaptive_gain);
  EXPECT_EQ(d.controller.reference.omega, 0.3);
  EXPECT_EQ(d.controller.reference.observer_gain, 0.3);
  EXPECT_EQ(d.controller.pid.integral_time, 0.0);
  for (const DesignedGain& g : d.gains) EXPECT_FALSE(g.reason.empty()) << g.key;
}

TEST(DesignRule, TheIssuesUsvIsCappedByItsRudder) {
  // K = 0.25 1/s, T = 4 s, U = 2.5 m/s, 35 deg (issue 24): authority |K/T| delta_max = 0.0382.
  const NomotoParams usv{0.25, 4.0, 0.0, 2.5};
  const YawInputLimits rudder{35 * deg, none};
  const GainDesign d = derive_all(usv, rudder);
  const double authority = 0.25 / 4.0 * 35 * deg;
  const double omega_n = gain(d, "omega_n");
  EXPECT_NEAR(omega_n, std::sqrt(0.5 * authority / 0.1), 1e-15);  // D2 acts
  EXPECT_LT(omega_n, 3.0 * std::sqrt((0.25 / 4.0) / (0.707 / 0.332)));
  // |eta_hat| <= M_theta can ask no more than the rudder gives (the issue: 0.52 vs 0.038).
  EXPECT_LE(gain(d, "fdo.theta_bound"), authority);
  EXPECT_NE(d.gains[0].reason.find("authority"), std::string::npos) << d.gains[0].reason;
}

TEST(DesignRule, CapsHoldAndTheBandwidthGrowsWithTheRudder) {
  using namespace design_constants;
  const NomotoParams vessels[] = {{0.25, 4.0, 0.0, 2.5},
                                  {0.1, 10.0, 0.0, 1.0},
                                  {1.5, 0.5, 0.0, 10.0},
                                  {0.05532, 28.38, 0.0, 7.7175},
                                  {-0.707, 0.332, 0.001, 5.0}};
  for (const NomotoParams& v : vessels) {
    const double b = std::abs(v.K / v.T);
    double previous = 0.0;
    for (const double angle : {1 * deg, 5 * deg, 10 * deg, 35 * deg, 90 * deg, none}) {
      for (const double rate : {1 * deg, 5 * deg, 20 * deg, none}) {
        const GainDesign d = derive_all(v, {angle, rate});
        const double w = d.controller.tlc.omega_n;
        const std::string what = "K " + std::to_string(v.K) + " T " + std::to_string(v.T) + " angle " +
                                 std::to_string(angle) + " rate " + std::to_string(rate);
        EXPECT_LE(w * w * heading_error / b, authority_share * angle * (1 + 1e-12)) << what;      // D2
        EXPECT_LE(w * w * w * heading_error / b, authority_share * rate * (1 + 1e-12)) << what;   // D3
        EXPECT_LE(w, 3.0 * std::min(1.0, std::sqrt(b / (0.707 / 0.332))) * (1 + 1e-15)) << what;  // D1
        EXPECT_LE(d.controller.fdo.theta_bound, b * angle * (1 + 1e-12)) << what;                 // D12
        // The time scales stay ordered: path pole k U < SOLD 1/T_s, omega_d < omega_n.
        const double path = d.controller.tlc.k * v.speed;
        EXPECT_LE(path, w / path_margin * (1 + 1e-12)) << what;
        EXPECT_LT(path, 1.0 / d.controller.tlc.sold.time_constant) << what;
        EXPECT_LT(1.0 / d.controller.tlc.sold.time_constant, w) << what;
        EXPECT_LT(path, d.controller.reference.omega) << what;
        EXPECT_LT(d.controller.reference.omega, w) << what;
        EXPECT_NO_THROW(d.controller.validate()) << what;
        if (rate == none) {
          EXPECT_GE(w, previous) << what;  // more rudder, never a slower loop
          previous = w;
        }
      }
    }
  }
}

TEST(DesignRule, AGivenGainIsKeptAndTheRulesAfterItFollowIt) {
  ControllerParams base;
  base.tlc.k = 0.02;
  const GainDesign d =
      design_gains(base, {0.25, 4.0, 0.0, 2.5}, {35 * deg, none}, [](std::string_view key) { return key == "k"; });
  EXPECT_EQ(d.controller.tlc.k, 0.02);
  EXPECT_FALSE(d.gains[2].derived);
  EXPECT_EQ(d.gains[2].key, "k");
  EXPECT_DOUBLE_EQ(d.controller.los.lookahead, 50.0);  // D13: 1/k of the given k
  // Everything given: the input unchanged.
  const GainDesign same =
      design_gains(base, {0.25, 4.0, 0.0, 2.5}, {35 * deg, none}, [](std::string_view) { return true; });
  EXPECT_EQ(same.controller.tlc.omega_n, base.tlc.omega_n);
  EXPECT_EQ(same.controller.fdo.beta, base.fdo.beta);
  for (const DesignedGain& g : same.gains) EXPECT_FALSE(g.derived) << g.key;
}

TEST(DesignRule, EveryGainKeyNamesWhoUsesIt) {
  for (const std::string_view key : gain_keys) EXPECT_FALSE(gain_used_by(key).empty()) << key;
  EXPECT_EQ(gain_used_by("omega_n"), "all");
  EXPECT_EQ(gain_used_by("fdo.beta"), "fdo-tlc");
  EXPECT_EQ(gain_used_by("los.integral_gain"), "ilos-pid");
}

}  // namespace test_design
