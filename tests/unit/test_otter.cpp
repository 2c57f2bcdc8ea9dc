// The Otter USV (plant/otter.hpp, docs/vessels.md M53) against MSS otter.m / SIMotter.m.
//
// Reference numbers: MSS (Fossen) revision 736a3d1 (otter.m e1dff2a, SIMotter.m 75a813f) run
// under GNU Octave 7.3.0 (octave-cli, one thread) by the reference tools outside the project,
// tools/otter_constants.m (the derived constants of otter.m for three payload cases, the
// allocation, the PID design model, and otter.m's xdot plus one rk4.m step at three states)
// and tools/straight_run.m (open-loop straight running and its Jacobian). Typed in here with
// 17 significant digits from their outputs otter_constants.json, otter_xdot_checks.json and
// straight_run.json; the test reads no file.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>

#include "support/allocation_counter.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/plant/otter.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace test_otter {

using trackline::Otter;
using trackline::OtterParams;
using State = Otter::State;
using I = Otter::Component;

static_assert(trackline::RegisteredVessel<Otter>);
static_assert(trackline::VesselWithDesignModel<Otter>);

constexpr double tolerance = 1e-9;  // relative

/// |actual - expected| <= 1e-9 max(|expected|, scale): `scale` is the size of the quantity
/// the value belongs to (a matrix's largest entry, a state's), for entries that are 0.
void expect_relative(double actual, double expected, double scale, const std::string& what) {
  const double bound = tolerance * std::max(std::fabs(expected), scale);
  EXPECT_LE(std::fabs(actual - expected), bound) << what << ": " << actual << " vs " << expected;
}
void expect_relative(double actual, double expected, const std::string& what) {
  expect_relative(actual, expected, 1e-300, what);
}

template <std::size_t N>
void expect_matrix(const std::array<std::array<double, N>, N>& actual, const double (&expected)[N][N],
                   const std::string& what) {
  double scale = 0.0;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) scale = std::max(scale, std::fabs(expected[i][j]));
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j)
      expect_relative(actual[i][j], expected[i][j], scale, what + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
}

OtterParams sim_payload() { return OtterParams{}; }  // SIMotter.m:61-62: 25 kg at (0.05, 0, -0.35)

// ---- the derived constants (otter_constants.json, "sim_payload") -------------------------

TEST(Otter, ConstantsOfSimotterPayloadMatchMss) {
  const trackline::OtterConstants c = Otter(sim_payload()).constants();
  expect_relative(c.mass_total, 80.0, "mass");
  expect_relative(c.nabla, 0.07804878048780488, "nabla");
  expect_relative(c.T, 0.19512195121951217, "draft T");
  expect_relative(c.rg_total[0], 0.153125, "r_g x");
  expect_relative(c.rg_total[1], 0.0, 1e-12, "r_g y");
  expect_relative(c.rg_total[2], -0.246875, "r_g z");
  const double Ig[3][3] = {{10.651038750000001, 0, -0.38671874999999994},
                           {0, 14.5234375, 0},
                           {-0.38671874999999994, 0, 14.13671875}};
  expect_matrix(c.Ig, Ig, "I_g");
  const double MRB[6][6] = {{80, 0, 0, 0, -19.75, 0},        {0, 80, 0, 19.75, 0, 12.25},
                            {0, 0, 80, 0, -12.25, 0},        {0, 19.75, 0, 15.52682, 0, 2.6375},
                            {-19.75, 0, -12.25, 0, 21.275, 0}, {0, 12.25, 0, 2.6375, 0, 16.0125}};
  expect_matrix(c.MRB, MRB, "M_RB");
  expect_relative(c.Xudot, -5.281521009576395, "X_udot");
  expect_relative(c.Yvdot, -82.5, "Y_vdot");
  expect_relative(c.Zwdot, -55.0, "Z_wdot");
  expect_relative(c.Kpdot, -2.1302077500000003, "K_pdot");
  expect_relative(c.Mqdot, -11.61875, "M_qdot");
  expect_relative(c.Nrdot, -24.032421875, "N_rdot");
  const double M[6][6] = {{85.2815210095764, 0, 0, 0, -19.75, 0},    {0, 162.5, 0, 19.75, 0, 12.25},
                          {0, 0, 135, 0, -12.25, 0},                 {0, 19.75, 0, 17.65702775, 0, 2.6375},
                          {-19.75, 0, -12.25, 0, 32.89375, 0},       {0, 12.25, 0, 2.6375, 0, 40.044921875}};
  expect_matrix(c.M, M, "M");
  const double Minv[6][6] = {
      {0.013697030478386708, 0, 0.0007723465572485587, 0, 0.008511574304371872, 0},
      {0, 0.007234439109377785, 0, -0.007838515783811766, 0, -0.0016967892688659252},
      {0.0007723465572485587, 0, 0.007710030714325803, 0, 0.0033350323619578217, 0},
      {0, -0.007838515783811766, 0, 0.06569043129140256, 0, -0.0019287512763908998},
      {0.008511574304371872, 0, 0.0033350323619578217, 0, 0.03675341786647395, 0},
      {0, -0.0016967892688659252, 0, -0.0019287512763908998, 0, 0.025618048481586376}};
  expect_matrix(c.Minv, Minv, "M^-1");
  expect_relative(c.Aw_pont, 0.375, "A_w,pont");
  expect_relative(c.I_T, 0.12003214285714288, "I_T");
  expect_relative(c.I_L, 0.26666666666666666, "I_L");
  expect_relative(c.KB, 0.1365853658536585, "KB");
  expect_relative(c.BM_T, 1.537911830357143, "BM_T");
  expect_relative(c.BM_L, 3.4166666666666665, "BM_L");
  expect_relative(c.KM_T, 1.6744971962108015, "KM_T");
  expect_relative(c.KM_L, 3.553252032520325, "KM_L");
  expect_relative(c.KG, 0.4419969512195122, "KG");
  expect_relative(c.GM_T, 1.2325002449912894, "GM_T");
  expect_relative(c.GM_L, 3.111255081300813, "GM_L");
  expect_relative(c.G33, 7541.4375, "G33");
  expect_relative(c.G44, 967.2661922691639, "G44");
  expect_relative(c.G55, 2441.712987804878, "G55 (about the CF)");
  const double G[6][6] = {{0, 0, 0, 0, 0, 0},
                          {0, 0, 0, 0, 0, 0},
                          {0, 0, 7541.4375, 0, 1508.2875000000001, 0},
                          {0, 0, 0, 967.2661922691639, 0, 0},
                          {0, 0, 1508.2875000000001, 0, 2743.3704878048784, 0},
                          {0, 0, 0, 0, 0, 0}};
  expect_matrix(c.G, G, "G");
  expect_relative(c.w3, 7.474122022017034, "w3");
  expect_relative(c.w4, 7.40140560292506, "w4");
  expect_relative(c.w5, 8.615700884914729, "w5");
  expect_relative(c.Xu, -77.55443234836703, "X_u");
  expect_relative(c.Yv, -162.5, "Y_v");
  expect_relative(c.Zw, -605.4038837833798, "Z_w");
  expect_relative(c.Kp, -52.27472964794131, "K_p");
  expect_relative(c.Mq, -226.72216878653106, "M_q");
  expect_relative(c.Nr, -40.044921875, "N_r");
  expect_relative(c.N_absr_r, -400.44921875, "N_|r|r");
  expect_relative(c.Cd_2D, 1.0042099953598398, "C_d (Hoerner)");
  expect_relative(c.k_pos, 0.01108, "k_pos");
  expect_relative(c.k_neg, 0.006445, "k_neg");
  expect_relative(c.n_max, 103.93086427398005, "n_max");
  expect_relative(c.n_min, -101.73666550381692, "n_min");
  // The allocation matrix's inverse (otter_constants.json "propeller": invQR(B_prop)).
  const double Binv[2][2] = {{45.12635379061373, 114.24393364712336}, {45.12635379061371, -114.24393364712331}};
  expect_matrix(c.Binv, Binv, "B_prop^-1");
}

TEST(Otter, StaticEquilibriumMatchesMss) {
  // The model's static equilibrium with the payload trim recomputed at its own attitude
  // (otter_constants.json "static_equilibrium_eta", where otter.m's xdot is 0 to 4e-16).
  const Otter otter(sim_payload());
  State s{};
  s[I::z] = 0.03771260856775812;
  s[I::theta] = -0.026016442603738456;
  const State d = otter.derivative(s, 0.0, trackline::EnvironmentSample{}, 0.0);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_LE(std::fabs(d[i]), 1e-12) << i;
}

TEST(Otter, ConstantsOfOtherPayloadsMatchMss) {
  // "otter_noargs": otter() without arguments, 25 kg at the origin (SIMotter's PID design).
  OtterParams origin;
  origin.payload_x = origin.payload_y = origin.payload_z = 0.0;
  const trackline::OtterConstants c = Otter(origin).constants();
  const double M[6][6] = {{85.2815210095764, 0, 0, 0, -11, 0}, {0, 162.5, 0, 11, 0, 11},
                          {0, 0, 135, 0, -11, 0},              {0, 11, 0, 14.654684000000001, 0, 2.2},
                          {-11, 0, -11, 0, 30.25, 0},          {0, 11, 0, 2.2, 0, 40.49375}};
  expect_matrix(c.M, M, "M (payload at the origin)");
  // "no_payload": the empty hull.
  OtterParams empty;
  empty.payload_mass = 0.0;
  const trackline::OtterConstants e = Otter(empty).constants();
  expect_relative(e.T, 0.13414634146341461, "draft (no payload)");
  expect_relative(e.M[5][5], 39.325, "M66 (no payload)");
  expect_relative(e.Cd_2D, 0.8470352385515114, "C_d (no payload)");
  expect_relative(e.GM_T, 1.9967187598986382, "GM_T (no payload)");
}

TEST(Otter, DesignModelIsSimottersPid) {
  // SIMotter.m:98-99: T = 1, K = T/M66 with M66 = 40.49375 ("pid": K = 0.024695169007562898).
  const trackline::NomotoParams model = Otter::design_model(sim_payload());
  EXPECT_EQ(model.T, 1.0);
  expect_relative(model.K, 0.024695169007562898, "K [(rad/s)/(N m)]");
  EXPECT_EQ(model.alpha, 0.0);
  expect_relative(model.speed, 100.0 / 77.55443234836703, "speed");
  EXPECT_NO_THROW(model.validate());
}

// ---- the derivative at otter_xdot_checks.json's three points ------------------------------

struct CheckPoint {
  std::array<double, 12> x;
  std::array<double, 2> n;  // as MSS passed them (otter.m clamps them, otter.m:220)
  double V_c, beta_c;
  std::array<double, 12> xdot;
  std::array<double, 12> after_rk4;  // rk4.m, h = 0.05, n held
};

const std::array<CheckPoint, 3> check_points{{
    // 1: at rest, zero attitude, no current, propellers off.
    {{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
     {0, 0},
     0.0,
     0.0,
     {0.085044813257848892, 0, 1.8499891983498948, 0, 0.36722790018251866, 0, 0, 0, 0, 0, 0, 0},
     {0.0017757825456060656, 0, 0.079861040409136719, 0, 0.0080186286353953144, 0, 0.00011759813278651469, 0,
      0.0021017535546482761, 0, 0.00028539358828005927, 0}},
    // 2: forward motion, both propellers positive, SIMotter's current.
    {{1.2, 0.1, 0.02, 0.01, -0.02, 0.05, 10, -5, 0.05, 0.03, -0.02, 0.7},
     {80, 60},
     0.3,
     0.52359877559829882,
     {0.23660205474885454, -0.03603658135471121, -0.96263476141223103, -1.5531556393444146, -1.0925233039953353,
      0.030297484850522905, 0.85385046859686797, 0.84917060281598411, 0.0157691023855858, 0.010286584163341415,
      -0.021359289193672124, 0.049435441695445184},
     {1.2148064158382492, 0.097388745408800867, -0.02211989274849287, -0.060671670851807642, -0.06015726985746013,
      0.051146527153278311, 10.042918055129803, -4.9572906838385062, 0.049733041608182621, 0.028682807547454989,
      -0.022190759766085096, 0.70247366578890591}},
    // 3: both propellers beyond their limits, reversing left, psi > pi, strong yaw rate.
    {{0.4, -0.3, -0.05, -0.08, 0.04, -0.6, -20, 35, -0.02, -0.1, 0.06, 4},
     {-120, 130},
     0.5,
     -1.7453292519943295,
     {0.34179396461444023, 0.59945654870906673, 2.1233244049072466, 4.4053573395682672, -3.6896685300884693,
      3.2203052244145129, -0.48888779932382392, -0.10202127345602369, -0.055501166066306055,
      -0.12990867530358788, -0.014784252580487996, -0.60321828697926194},
     {0.42020538088258647, -0.26911859169856867, 0.050760970971886255, 0.1292289997337398, -0.10920125712895726,
      -0.48509683450543251, -20.024226045890938, 34.994065932359433, -0.020281547921010282,
      -0.10081755763682101, 0.055524087348509929, 3.9734414050874869}},
}};

/// MSS's (V_c, beta_c) as the earth-frame current of an EnvironmentSample.
trackline::EnvironmentSample current_of(const CheckPoint& point) {
  trackline::EnvironmentSample env;
  env.current_north = point.V_c * std::cos(point.beta_c);
  env.current_east = point.V_c * std::sin(point.beta_c);
  return env;
}

/// The state with MSS's shaft speeds as otter.m uses them (clamped to [n_min, n_max]).
State state_of(const Otter& otter, const CheckPoint& point) {
  State s{};
  for (std::size_t i = 0; i < 12; ++i) s[i] = point.x[i];
  const auto& c = otter.constants();
  s[I::n1] = std::clamp(point.n[0], c.n_min, c.n_max);
  s[I::n2] = std::clamp(point.n[1], c.n_min, c.n_max);
  return s;
}

double largest(const std::array<double, 12>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, std::fabs(v));
  return m;
}

TEST(Otter, DerivativeMatchesMssAtThreePoints) {
  const Otter otter(sim_payload());
  for (std::size_t k = 0; k < check_points.size(); ++k) {
    const CheckPoint& point = check_points[k];
    const State d = otter.derivative(state_of(otter, point), 0.0, current_of(point), 0.0);
    // A component MSS gives as 0 is checked against 1e-9 of the largest (they are 0 by symmetry).
    const double scale = 1e-6 * largest(point.xdot);
    double worst = 0.0;
    for (std::size_t i = 0; i < 12; ++i) {
      expect_relative(d[i], point.xdot[i], scale, "point " + std::to_string(k + 1) + " xdot(" + std::to_string(i + 1) + ")");
      worst = std::max(worst, std::fabs(d[i] - point.xdot[i]) / std::max(std::fabs(point.xdot[i]), scale));
    }
    std::printf("point %zu: largest relative difference from otter.m %.2g\n", k + 1, worst);
  }
  // Shaft speeds beyond the limits give the clamped thrust, as otter.m:220.
  const CheckPoint& beyond = check_points[2];
  State raw = state_of(otter, beyond);
  raw[I::n1] = beyond.n[0];
  raw[I::n2] = beyond.n[1];
  const State d_raw = otter.derivative(raw, 0.0, current_of(beyond), 0.0);
  const State d_clamped = otter.derivative(state_of(otter, beyond), 0.0, current_of(beyond), 0.0);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(d_raw[i], d_clamped[i]) << i;
}

/// The command (surge force, yaw moment) whose allocation is exactly the shaft speeds `n`
/// when both are inside the limits: [tau_X; tau_N] = B_prop [n1|n1|; n2|n2|].
std::array<double, 2> command_holding(const Otter& otter, double n1, double n2) {
  const auto& B = otter.constants().B_prop;
  const double a = n1 * std::fabs(n1), b = n2 * std::fabs(n2);
  return {B[0][0] * a + B[0][1] * b, B[1][0] * a + B[1][1] * b};
}

TEST(Otter, OneRk4StepMatchesMss) {
  // rk4.m holds n over the step; here n follows its lag, so each point's command is chosen
  // so that the allocation gives n_c = n (n' = 0 to rounding, 1e-13 rad/s^2 at point 2).
  for (std::size_t k = 0; k < check_points.size(); ++k) {
    const CheckPoint& point = check_points[k];
    OtterParams params = sim_payload();
    double yaw_moment = 0.0;
    if (k == 0) {
      // At rest with the shafts stopped: the surge force must be > 0; 1e-12 N commands
      // n_c = 6.7e-6 rad/s, whose thrust over the step is below 1e-21 N.
      params.surge_force = 1e-12;
    } else if (k == 1) {
      const auto command = command_holding(Otter(params), point.n[0], point.n[1]);
      params.surge_force = command[0];
      yaw_moment = command[1];
    } else if (k == 2) {
      // Both at opposite limits: u1 << -n_min^2, u2 >> n_max^2, so n_c is clamped to (n_min, n_max).
      params.surge_force = 1.0;
      yaw_moment = -200.0;
    }
    const Otter otter(params);
    const State s = state_of(otter, point);
    const State d = otter.derivative(s, yaw_moment, current_of(point), 0.0);
    EXPECT_LE(std::fabs(d[I::n1]), 1e-4) << k;
    EXPECT_LE(std::fabs(d[I::n2]), 1e-4) << k;
    const trackline::EnvironmentSample env = current_of(point);
    const State next = trackline::rk4_step(
        [&](double, const State& x) noexcept { return otter.derivative(x, yaw_moment, env, 0.0); }, s, 0.05);
    const double scale = 1e-6 * largest(point.after_rk4);
    for (std::size_t i = 0; i < 12; ++i)
      expect_relative(next[i], point.after_rk4[i], scale, "point " + std::to_string(k + 1) + " rk4(" + std::to_string(i + 1) + ")");
  }
}

TEST(Otter, YawAccelerationAddsToYawRate) {
  const Otter otter(sim_payload());
  const State s = state_of(otter, check_points[1]);
  trackline::EnvironmentSample env = current_of(check_points[1]);
  const State base = otter.derivative(s, 3.0, env, 0.0);
  env.yaw_acceleration = 0.25;
  const State pushed = otter.derivative(s, 3.0, env, 0.0);
  for (std::size_t i = 0; i < 14; ++i) EXPECT_EQ(pushed[i], i == I::r ? base[i] + 0.25 : base[i]) << i;
}

// ---- allocation, thrust, applied moment ----------------------------------------------------

TEST(Otter, AllocationIsSimottersRule) {
  const Otter otter(sim_payload());
  const auto& c = otter.constants();
  // Straight: u = Binv [100; 0] = 4512.6 for both, n_c = 67.176 rad/s (straight_run.json n0).
  const trackline::OtterShaftCommand straight = otter.allocate(100.0, 0.0);
  expect_relative(straight.left, 67.17615186255739, "n_c straight");
  expect_relative(straight.right, 67.17615186255739, "n_c straight");
  // Inside the limits the allocation inverts k_pos n|n|: the thrusts give back (tau_X, tau_N).
  const trackline::OtterShaftCommand turn = otter.allocate(100.0, 10.0);
  const double T1 = otter.thrust(turn.left), T2 = otter.thrust(turn.right);
  expect_relative(T1 + T2, 100.0, "tau_X delivered");
  expect_relative(c.y_pont * (T1 - T2), 10.0, "tau_N delivered");
  // A negative u gives a negative shaft speed; its thrust uses k_neg, so reversing is
  // under-delivered by k_neg/k_pos = 0.58 (MSS inverts B_prop built with k_pos only).
  const trackline::OtterShaftCommand reverse = otter.allocate(10.0, 30.0);
  EXPECT_LT(reverse.right, 0.0);
  expect_relative(otter.thrust(reverse.right), -c.k_neg * reverse.right * reverse.right, "k_neg");
  // One saturates: each shaft is clamped alone, so the yaw moment is cut and the surge force
  // changes with it.
  const trackline::OtterShaftCommand one = otter.allocate(200.0, 60.0);
  EXPECT_EQ(one.left, c.n_max);
  EXPECT_LT(one.right, c.n_max);
  // Both saturate at the same limit: the yaw moment is lost entirely.
  const trackline::OtterShaftCommand both = otter.allocate(300.0, 10.0);
  EXPECT_EQ(both.left, c.n_max);
  EXPECT_EQ(both.right, c.n_max);
  // At opposite limits: the largest turning moment, y_pont (T(n_max) - T(n_min)).
  const trackline::OtterShaftCommand opposite = otter.allocate(1.0, 500.0);
  EXPECT_EQ(opposite.left, c.n_max);
  EXPECT_EQ(opposite.right, c.n_min);
}

TEST(Otter, YawPriorityKeepsTheYawMoment) {
  OtterParams params = sim_payload();
  params.allocation = trackline::OtterAllocation::yaw_priority;
  const Otter otter(params);
  const Otter mss(sim_payload());
  const auto& c = otter.constants();
  // Inside the limits, shafts ahead, both rules agree (to rounding).
  const trackline::OtterShaftCommand inside = otter.allocate(100.0, 10.0), inside_mss = mss.allocate(100.0, 10.0);
  EXPECT_NEAR(inside.left, inside_mss.left, 1e-12);
  EXPECT_NEAR(inside.right, inside_mss.right, 1e-12);
  // A shaft astern: yaw_priority delivers the command (k_neg), clip under-delivers it.
  const trackline::OtterShaftCommand astern = otter.allocate(10.0, 30.0);
  expect_relative(otter.thrust(astern.left) + otter.thrust(astern.right), 10.0, "tau_X astern");
  expect_relative(c.y_pont * (otter.thrust(astern.left) - otter.thrust(astern.right)), 30.0, "tau_N astern");
  // A shaft would saturate (clip cuts the moment): the surge force yields, the moment is kept.
  for (const auto& [surge, yaw] : {std::pair{300.0, 10.0}, std::pair{200.0, 60.0}, std::pair{239.0, -40.0}}) {
    const trackline::OtterShaftCommand n = otter.allocate(surge, yaw);
    const double T1 = otter.thrust(n.left), T2 = otter.thrust(n.right);
    expect_relative(c.y_pont * (T1 - T2), yaw, "tau_N kept");
    EXPECT_LT(T1 + T2, surge);
    EXPECT_LE(std::max(n.left, n.right), c.n_max);
  }
  // Beyond the shafts' reach: the opposite limits, as clip.
  const trackline::OtterShaftCommand most = otter.allocate(1.0, 500.0);
  EXPECT_NEAR(most.left, c.n_max, 1e-12);
  EXPECT_NEAR(most.right, c.n_min, 1e-12);
}

TEST(Otter, AppliedYawMomentIsThePropellersMoment) {
  const Otter otter(sim_payload());
  State s{};
  s[I::n1] = 80.0;
  s[I::n2] = 60.0;
  expect_relative(otter.yaw_input(s), 0.395 * 0.01108 * (6400.0 - 3600.0), "forward");
  s[I::n1] = -50.0;
  s[I::n2] = 50.0;
  expect_relative(otter.yaw_input(s), 0.395 * (-0.006445 * 2500.0 - 0.01108 * 2500.0), "port astern");
  s[I::n1] = 200.0;  // beyond n_max: clamped, as otter.m:220
  s[I::n2] = 0.0;
  expect_relative(otter.yaw_input(s), 0.395 * 0.5 * 24.4 * 9.81, "clamped");
}

// ---- parameters, bounds, the Vessel hooks --------------------------------------------------

TEST(Otter, RefusesBadParameters) {
  const auto refuses = [](auto change, const char* key) {
    OtterParams p;
    change(p);
    try {
      const Otter otter(p);
      ADD_FAILURE() << key << " accepted";
    } catch (const trackline::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refuses([](OtterParams& p) { p.payload_mass = -1.0; }, "payload_mass");
  refuses([](OtterParams& p) { p.payload_mass = std::nan(""); }, "payload_mass");
  refuses([](OtterParams& p) { p.payload_x = 1.5; }, "payload_x");
  refuses([](OtterParams& p) { p.payload_y = -0.6; }, "payload_y");
  refuses([](OtterParams& p) { p.payload_z = 0.5; }, "payload_z");
  refuses([](OtterParams& p) { p.surge_force = 0.0; }, "surge_force");
  refuses([](OtterParams& p) { p.surge_force = 240.0; }, "surge_force");
  refuses([](OtterParams& p) { p.propeller_time_constant = 0.0; }, "propeller_time_constant");
  refuses([](OtterParams& p) { p.initial_surge = -0.1; }, "initial_surge");
  EXPECT_NO_THROW(Otter{OtterParams{}});
}

/// The RK4 bound of the stable eigenvalues of `J` (Eigen's solver; 0 and growing modes bound nothing).
double eigen_bound(const Eigen::MatrixXd& J, double* fastest = nullptr) {
  double bound = 1e300;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(J);
  const Eigen::VectorXcd eigenvalues = solver.eigenvalues();
  for (const std::complex<double>& lambda : eigenvalues) {
    if (!(lambda.real() < 0.0) || std::abs(lambda) < 1e-6) continue;
    const double b = trackline::rk4_stability_radius(std::atan2(std::fabs(lambda.imag()), lambda.real())) / std::abs(lambda);
    if (b < bound && fastest != nullptr) *fastest = std::abs(lambda);
    bound = std::min(bound, b);
  }
  return bound;
}

Eigen::MatrixXd jacobian12(const Otter& otter, const State& s, double yaw_moment);

TEST(Otter, StepBoundIsTheFastestMode) {
  // The shaft lag 1/T_n = 10 1/s allows h <= 2.7853/10 = 0.279 s; the hull's pitch mode
  // (coupled to surge and heave) in straight running, -4.13 +- 10.66i at 1.29 m/s
  // (straight_run.json), binds tighter.
  const Otter otter(sim_payload());
  const trackline::StepBound bound = Otter::step_bound(sim_payload());
  EXPECT_LT(bound.max_step, trackline::real_pole_bound(10.0, "").max_step);
  EXPECT_NE(std::string(bound.mode).find("hull modes"), std::string::npos) << bound.mode;
  // The same bound from Eigen's eigenvalues of the same Jacobians.
  double fastest = 0.0;
  const double at_speed = eigen_bound(jacobian12(otter, otter.straight_running(100.0 / 77.55443234836703), 0.0), &fastest);
  const double at_rest = eigen_bound(jacobian12(otter, otter.straight_running(0.0), 0.0));
  EXPECT_NEAR(bound.max_step, std::min(at_speed, at_rest), 1e-9);
  EXPECT_NEAR(fastest, std::hypot(4.130128739987901, 10.660165133721593), 1e-4);
  // The solver's eigenvalues against Eigen's, one by one (sorted by magnitude then sign of imag).
  const auto mine = otter.hull_eigenvalues(otter.straight_running(1.2894169549305639), 0.0);
  const Eigen::VectorXcd theirs =
      Eigen::EigenSolver<Eigen::MatrixXd>(jacobian12(otter, otter.straight_running(1.2894169549305639), 0.0)).eigenvalues();
  for (const std::complex<double>& lambda : mine) {
    double nearest = 1e300;
    for (const std::complex<double>& other : theirs) nearest = std::min(nearest, std::abs(lambda - other));
    EXPECT_LT(nearest, 1e-7) << lambda;
  }
  std::printf("step bound %.4f s (|lambda| %.4f 1/s): at speed %.4f s, at rest %.4f s, shaft lag %.4f s\n", bound.max_step,
              bound.pole_magnitude, at_speed, at_rest, trackline::real_pole_bound(10.0, "").max_step);
  // A slow lag leaves the hull's bound; a fast one binds.
  OtterParams fast = sim_payload();
  fast.propeller_time_constant = 0.01;
  EXPECT_NE(std::string(Otter::step_bound(fast).mode).find("shaft lag"), std::string::npos);
}

TEST(Otter, StartAndPose) {
  const Otter otter(sim_payload());
  const State s = otter.initial_state(trackline::VesselState{3.0, -4.0, 0.5, 0.01});
  for (std::size_t i = 0; i < 14; ++i) {
    const double expected = i == I::x ? 3.0 : i == I::y ? -4.0 : i == I::psi ? 0.5 : i == I::r ? 0.01 : 0.0;
    EXPECT_EQ(s[i], expected) << i;
  }
  expect_relative(Otter::start_speed(sim_payload()), 100.0 / 77.55443234836703, "start speed (at rest)");
  OtterParams moving = sim_payload();
  moving.initial_surge = 1.5;
  EXPECT_EQ(Otter::start_speed(moving), 1.5);
  EXPECT_EQ(Otter(moving).initial_state(trackline::VesselState{})[I::u], 1.5);
  // The pose's velocity is what derivative() integrates as x', y' (with a current, too: nu is
  // over ground), its course psi + the drift, unwrapped like psi.
  const CheckPoint& point = check_points[2];
  const State t = state_of(otter, point);
  const trackline::Pose p = otter.pose(t, current_of(point));
  const State d = otter.derivative(t, 0.0, current_of(point), 0.0);
  EXPECT_EQ(p.velocity_north, d[I::x]);
  EXPECT_EQ(p.velocity_east, d[I::y]);
  EXPECT_EQ(p.heading, 4.0);
  EXPECT_EQ(p.yaw_rate, -0.6);
  expect_relative(p.speed, std::hypot(d[I::x], d[I::y]), "speed");
  EXPECT_NEAR(std::cos(p.course), d[I::x] / p.speed, 1e-12);
  EXPECT_NEAR(std::sin(p.course), d[I::y] / p.speed, 1e-12);
  EXPECT_LT(std::fabs(p.course - p.heading), std::numbers::pi);
}

TEST(Otter, DerivativeAllocatesNothing) {
  const Otter otter(sim_payload());
  const trackline::EnvironmentSample env = current_of(check_points[1]);
  State s = state_of(otter, check_points[1]);
  const long before = trackline::test::allocations();
  for (int k = 0; k < 1000; ++k)
    s = trackline::rk4_step([&](double, const State& x) noexcept { return otter.derivative(x, 5.0, env, 0.0); }, s, 0.05);
  const trackline::Pose p = otter.pose(s, env);
  EXPECT_EQ(trackline::test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(p.course));
}

// ---- the physics: straight-running instability, thrust step, turning circle ----------------

/// The Jacobian of the 12 MSS states at `s` (central differences of derivative()).
Eigen::MatrixXd jacobian12(const Otter& otter, const State& s, double yaw_moment) {
  Eigen::MatrixXd J(12, 12);
  for (std::size_t j = 0; j < 12; ++j) {
    const double step = 1e-6 * std::max(1.0, std::fabs(s[j]));
    State plus = s, minus = s;
    plus[j] += step;
    minus[j] -= step;
    const State dp = otter.derivative(plus, yaw_moment, trackline::EnvironmentSample{}, 0.0);
    const State dm = otter.derivative(minus, yaw_moment, trackline::EnvironmentSample{}, 0.0);
    for (std::size_t i = 0; i < 12; ++i)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (dp[i] - dm[i]) / (2.0 * step);
  }
  return J;
}

TEST(Otter, StraightRunningIsUnstable) {
  // straight_run.json: n1 = n2 = 67.176 rad/s (tau_X = 100 N), no current, the state settled
  // after 150 s; otter.m's Jacobian there has the real eigenvalue +0.13506672336487355 1/s.
  const Otter otter(sim_payload());
  State s{};
  const std::array<double, 12> settled{1.2894169549305639, 0, 9.9177607193515696e-17, 0, -2.5031711239363782e-17, 0,
                                       191.99985153783757, 0, 0.037712608567758106, 0, -0.026016442603738432, 0};
  for (std::size_t i = 0; i < 12; ++i) s[i] = settled[i];
  s[I::n1] = s[I::n2] = 67.17615186255739;
  const State d = otter.derivative(s, 0.0, trackline::EnvironmentSample{}, 0.0);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_LE(std::fabs(d[i]), 1e-12) << i;  // an equilibrium
  EXPECT_LE(std::fabs(d[I::n1]), 1e-12);
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(jacobian12(otter, s, 0.0)).eigenvalues();
  double largest_real = -1e9;
  double largest_magnitude = 0.0;
  for (const std::complex<double>& lambda : eigenvalues) {
    largest_real = std::max(largest_real, lambda.real());
    largest_magnitude = std::max(largest_magnitude, std::abs(lambda));
  }
  EXPECT_NEAR(largest_real, 0.13506672336487355, 1e-6);
  // The hull's fastest mode there (the pitch pair -4.13 +- 10.66i, straight_run.json).
  EXPECT_NEAR(largest_magnitude, std::hypot(4.130128739987901, 10.660165133721593), 1e-5);
  std::printf("straight running: largest real eigenvalue %.6f 1/s, fastest |lambda| %.4f 1/s\n", largest_real,
              largest_magnitude);
}

/// RK4 at h = 0.05 s (SIMotter's step) from `s` for `duration` [s] under the yaw moment.
State run(const Otter& otter, State s, double yaw_moment, double duration, double* time_to_63 = nullptr,
          double target = 0.0) {
  const double h = 0.05;
  const trackline::EnvironmentSample env{};
  const long steps = std::lround(duration / h);
  for (long k = 0; k < steps; ++k) {
    const State next =
        trackline::rk4_step([&](double, const State& x) noexcept { return otter.derivative(x, yaw_moment, env, 0.0); }, s, h);
    if (time_to_63 != nullptr && *time_to_63 < 0.0 && next[I::u] >= 0.632 * target) {
      // Linear interpolation between the two steps.
      const double fraction = (0.632 * target - s[I::u]) / (next[I::u] - s[I::u]);
      *time_to_63 = (static_cast<double>(k) + fraction) * h;
    }
    s = next;
  }
  return s;
}

TEST(Otter, ThrustStepSettlesWhereThrustBalancesDamping) {
  // Both shafts from rest, tau_X = 100 N, tau_N = 0, straight (exactly symmetric: v = p = r
  // stay 0). Steady surge: the thrust balances the linear surge damping, u = tau_X/(-X_u)
  // (the cross-flow drag and the Coriolis terms have no surge part at v = r = 0).
  const Otter otter(sim_payload());
  const double steady = 100.0 / 77.55443234836703;
  double t63 = -1.0;
  const State s = run(otter, otter.initial_state(trackline::VesselState{}), 0.0, 120.0, &t63, steady);
  EXPECT_NEAR(s[I::u], steady, 1e-9);
  EXPECT_EQ(s[I::v], 0.0);
  EXPECT_EQ(s[I::r], 0.0);
  EXPECT_NEAR(s[I::n1], 67.17615186255739, 1e-9);
  // The surge time constant M11/(-X_u) = 1.10 s (with the shaft lag and the pitch coupling).
  EXPECT_GT(t63, 1.0);
  EXPECT_LT(t63, 1.6);
  std::printf("thrust step: steady u %.6f m/s, 63 %% at %.3f s, z %.6f m, theta %.6f rad\n", s[I::u], t63, s[I::z],
              s[I::theta]);
}

TEST(Otter, TurningCircleAtConstantYawMoment) {
  // tau_N = 20 N m from straight running: a steady turn to starboard.
  const Otter otter(sim_payload());
  State s = otter.initial_state(trackline::VesselState{});
  s = run(otter, s, 20.0, 300.0);
  const State d = otter.derivative(s, 20.0, trackline::EnvironmentSample{}, 0.0);
  EXPECT_GT(s[I::r], 0.0);
  EXPECT_LE(std::fabs(d[I::r]), 1e-9);  // steady
  EXPECT_LE(std::fabs(d[I::u]), 1e-9);
  const trackline::Pose p = otter.pose(s);
  const double radius = p.speed / s[I::r];
  // One more revolution: the positions lie on the circle of that radius about its centre, a
  // radius to starboard of the course.
  const double centre_x = p.x - radius * std::sin(p.course);
  const double centre_y = p.y + radius * std::cos(p.course);
  State t = s;
  const double period = 2.0 * std::numbers::pi / s[I::r];
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    t = run(otter, t, 20.0, period / 20.0);
    worst = std::max(worst, std::fabs(std::hypot(t[I::x] - centre_x, t[I::y] - centre_y) - radius));
  }
  EXPECT_LT(worst, 0.01 * radius);
  std::printf("turning circle tau_N = 20 N m: r %.6f rad/s (%.4f deg/s), speed %.6f m/s, u %.6f, v %.6f, radius %.4f m, "
              "phi %.5f rad, worst deviation %.4f m\n",
              s[I::r], s[I::r] * 180.0 / std::numbers::pi, p.speed, s[I::u], s[I::v], radius, s[I::phi], worst);
}

TEST(Otter, PerturbedStraightRunTurnsAsMss) {
  // straight_run.m: equal shafts n0 = sqrt(50/k_pos) held (here the command (100 N, 0) keeps
  // n = n_c), 150 s from rest to settle straight, then r = 0.01 rad/s and 300 s more: the
  // unstable mode turns the vessel into a steady turn of 1.0858530453011046 deg/s, heading
  // 312.90502179967081 deg at 300 s (straight_run.json, runs[0]).
  const Otter otter(sim_payload());
  State s{};
  s[I::n1] = s[I::n2] = std::sqrt(50.0 / 0.01108);
  s = run(otter, s, 0.0, 150.0);
  expect_relative(s[I::u], 1.2894169549305639, "settled u");
  s[I::r] = 0.01;
  s = run(otter, s, 0.0, 300.0);
  const double to_degrees = 180.0 / std::numbers::pi;
  EXPECT_NEAR(s[I::r] * to_degrees, 1.0858530453011046, 1e-9);
  EXPECT_NEAR(s[I::psi] * to_degrees, 312.90502179967081, 1e-6);
  std::printf("perturbed straight run: r %.13f deg/s, psi(300 s) %.10f deg\n", s[I::r] * to_degrees, s[I::psi] * to_degrees);
}

TEST(Otter, StepCost) {
  // The open-loop RK4 step's wall time (not a pass/fail measure beyond finiteness): what
  // Otter::step_cost_ns is set from (docs/vessels.md).
  const Otter otter(sim_payload());
  const trackline::EnvironmentSample env = current_of(check_points[1]);
  State s = otter.initial_state(trackline::VesselState{});
  const int steps = 200000;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k)
    s = trackline::rk4_step([&](double, const State& x) noexcept { return otter.derivative(x, 1.0, env, 0.0); }, s, 0.05);
  const auto stop = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(stop - start).count() / steps;
  EXPECT_TRUE(std::isfinite(s[I::x]));
  std::printf("open-loop RK4 step: %.1f ns\n", ns);
}

}  // namespace test_otter
