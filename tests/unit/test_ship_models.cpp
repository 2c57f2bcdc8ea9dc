// The two manoeuvring ship models (plant/mariner.hpp, plant/container.hpp; docs/vessels.md
// M51, M52): derivatives against an independent evaluation of the published equations and
// against MSS itself, sign conventions, straight running, the linear steady turn, the
// current, the state arithmetic, the step bounds and validation.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "trackline/core/error.hpp"
#include "trackline/core/finite.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/plant/container.hpp"
#include "trackline/plant/mariner.hpp"

namespace test_ship_models {

using trackline::Container;
using trackline::ContainerParams;
using trackline::ContainerState;
using trackline::EnvironmentSample;
using trackline::Mariner;
using trackline::MarinerParams;
using trackline::MarinerState;
using trackline::ParameterError;
using trackline::Pose;

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;
constexpr double U0 = 7.7175;  // [m/s]

/// |actual - expected| <= tolerance |expected| component by component (exact when 0).
template <class S>
void expect_relative(const S& actual, const std::array<double, S::size>& expected, double tolerance,
                     const std::string& what, double* worst = nullptr) {
  for (std::size_t i = 0; i < S::size; ++i) {
    const double error = std::abs(actual[i] - expected[i]);
    EXPECT_LE(error, tolerance * std::abs(expected[i])) << what << " component " << i << ": " << actual[i]
                                                        << " vs " << expected[i];
    if (worst != nullptr && expected[i] != 0.0) *worst = std::fmax(*worst, error / std::abs(expected[i]));
  }
}

template <class S>
S from_array(const std::array<double, S::size>& a) {
  S s;
  for (std::size_t i = 0; i < S::size; ++i) s[i] = a[i];
  return s;
}

// ---- independent hand computation ------------------------------------------------------
// tests/unit/ship_models_reference.py evaluates the published equations literally (the
// Mariner in MSS's perturbation form and hydrodynamic rudder sign, mapped; atan and sin of the
// rudder's angle of attack, 1/J^2 as written) in plain Python floats. Its output, 17 digits:

struct MarinerCase {
  std::array<double, 7> state;  // u v r x y psi delta (trackline: total u, delta > 0 to starboard)
  double command;               // [rad]
  EnvironmentSample environment;
  std::array<double, 7> rate;
};
const MarinerCase mariner_cases[] = {
    {{7, 0.29999999999999999, 0.0040000000000000001, 100, -50, 0.69999999999999996, 0.10000000000000001},
     0.14999999999999999,
     {},
     {0.0067000403490367318, -0.021881376538623865, -0.00028808364349955015, 5.1606300048201126, 4.7389764668491834,
      0.0040000000000000001, 0.049999999999999989}},
    {{8.1999999999999993, -0.5, -0.01, 0, 0, -2, -0.29999999999999999},
     0.80000000000000004,
     {},
     {-0.0078418688237122131, 0.070143399067288406, 0.00050602826936338972, -3.8670527730994082, -7.2481654816970185,
      -0.01, 0.087266462599716474}},
    {{5.5, 0.80000000000000004, 0.02, 10, 20, 3.5, 0.5},
     -0.10000000000000001,
     {1e-4, 0.5, -0.3},
     {0.026201991390993707, -0.022293201209703219, -0.0015970952071758032, -4.369885197947684, -2.9784731021255464,
      0.02, -0.087266462599716474}},
    {{7.7175000000000002, 0, 0, 0, 0, 0, 0},
     0,
     {},
     {0, -0.00088110909303860615, 8.1606032496635866e-05, 7.7175000000000002, 0, 0, 0}},
};

struct ContainerCase {
  std::array<double, 10> state;  // u v r x y psi p phi delta n
  double command;                // [rad]
  double shaft_speed;            // n_c [rpm]
  EnvironmentSample environment;
  std::array<double, 10> rate;
};
const ContainerCase container_cases[] = {
    {{7, 0.20000000000000001, 0.0030000000000000001, 0, 0, 0.29999999999999999, 0.001, 0.02, 0.050000000000000003, 70},
     0.059999999999999998,
     70,
     {},
     {0.0035693583582052518, -0.018420278802213409, -0.0003506743059869866, 6.628263202961219, 2.2596705322686983,
      0.0029994000199997334, -0.0012045877664770221, 0.001, 0.009999999999999995, 0}},
    {{8.5, -0.40000000000000002, -0.0060000000000000001, 0, 0, -1.2, -0.0040000000000000001, -0.050000000000000003,
      -0.14999999999999999, 90},
     0.29999999999999999,
     70,
     {},
     {0.011471765798341317, 0.052281541339166154, 0.0005226010956460612, 2.7076912011285041, -8.0670941913773078,
      -0.0059925015623697982, 0.0025592265691351539, -0.0040000000000000001, 0.087266462599716474,
      -5.3097345132743348}},
    {{6, 0.59999999999999998, 0.01, 0, 0, 2.5, 0.01, 0.10000000000000001, 0.12, 15},
     -0.20000000000000001,
     70,
     {2e-5, -0.4, 0.6},
     {-0.0063973805869560153, -0.052911799173189382, -0.0013819200325667124, -5.5641510589933869, 3.7125481239506817,
      0.0099500416527802584, -0.0056700436830043419, 0.01, -0.087266462599716474, 2.9208709506107278}},
};

// The Mariner's rudder rate of the reference is 0.05 - 1e-17 (0.15 - 0.1 in floats); the
// servo computes the same difference, so the 1e-12 relative bound holds there too.
TEST(ShipModels, MarinerDerivativeMatchesHandComputation) {
  const Mariner ship(MarinerParams{});
  double worst = 0.0;
  for (const MarinerCase& c : mariner_cases) {
    const MarinerState s = from_array<MarinerState>(c.state);
    expect_relative(ship.derivative(s, c.command, c.environment, 0.0), c.rate, 1e-12, "Mariner", &worst);
  }
  std::printf("Mariner vs hand computation: max relative difference %.3g\n", worst);
}

TEST(ShipModels, ContainerDerivativeMatchesHandComputation) {
  double worst = 0.0;
  for (const ContainerCase& c : container_cases) {
    ContainerParams p;
    p.shaft_speed = c.shaft_speed;
    const Container ship(p);
    const ContainerState s = from_array<ContainerState>(c.state);
    expect_relative(ship.derivative(s, c.command, c.environment, 0.0), c.rate, 1e-12, "container", &worst);
  }
  std::printf("container vs hand computation: max relative difference %.3g\n", worst);
}

// ---- MSS's own values ------------------------------------------------------------------
// These are MSS's values: mariner.m and container.m (revision 736a3d1) evaluated by GNU
// Octave at fixed states (/work/mss-ref/out/derivatives.csv, 17 digits). MSS's Mariner state
// holds u - U0 and the rudder with the hydrodynamic sign; its input ui is trackline's command.
// So u = U0 + x(1), delta = -x(7), and delta' = -xdot(7); everything else maps one to one.

struct MssMarinerCase {
  std::array<double, 7> x;  // MSS: u-U0 v r x y psi delta_h
  double ui;
  std::array<double, 7> xdot;
};
const MssMarinerCase mss_mariner[] = {
    {{0, 0, 0, 0, 0, 0, 0}, 0, {0, -0.00088110909303860615, 8.1606032496635866e-05, 7.7175000000000002, 0, 0, -0}},
    {{0, 0.5, 0.01, 0, 0, 0.29999999999999999, 0.10000000000000001},
     0.20000000000000001,
     {0.0032779723279177998, -0.036290650954747504, -0.0019263970816287713, 7.2250492514961957, 2.7583454394716913,
      0.01, -0.087266462599716474}},
    {{-0.29999999999999999, -0.40000000000000002, -0.0050000000000000001, 100, -50, -0.20000000000000001,
      -0.050000000000000003},
     -0.029999999999999999,
     {0.0038969399552775548, 0.021351183423642801, 0.0011043750990567779, 7.1901761088193865, -1.8656563923088634,
      -0.0050000000000000001, 0.080000000000000002}},
    {{0.20000000000000001, 0.10000000000000001, -0.002, 0, 0, 1, 0.29999999999999999},
     0.80000000000000004,
     {-0.006430645063803757, 0.020911275838552807, -0.0010121043896781983, 4.193696408230208, 6.7163767528033347,
      -0.002, -0.087266462599716474}},
};

struct MssContainerCase {
  std::array<double, 10> x;
  double delta_c, n_c;
  std::array<double, 10> xdot;
};
const MssContainerCase mss_container[] = {
    {{7, 0, 0, 0, 0, 0, 0, 0, 0, 70}, 0, 70, {0.0029002768356588839, -0, 0, 7, 0, 0, 0, 0, 0, 0}},
    {{7, 0.5, 0.01, 0, 0, 0.29999999999999999, 0.01, 0.050000000000000003, 0.10000000000000001, 70},
     0.20000000000000001,
     70,
     {0.0093160915219257876, -0.053465134401915054, -0.0012948879098672054, 6.5397799822017486, 2.5457127302688831,
      0.0099875026039496634, -0.0038571776473047721, 0.010000000000000002, 0.074532925199432942, 0}},
    {{6.5, -0.40000000000000002, -0.0050000000000000001, 100, -50, -0.20000000000000001, -0.0050000000000000001,
      -0.029999999999999999, -0.050000000000000003, 60},
     -0.080000000000000002,
     80,
     {0.00081825754982222418, 0.028185496563323722, 0.00071340296025692803, 6.2910007814476341, -1.6832008825508851,
      -0.0049977501687449369, 0.0018668380345773581, -0.0049999999999999992, -0.029999999999999999,
      3.5398230088495568}},
    {{5, 0.20000000000000001, 0.0030000000000000001, 0, 0, 0.10000000000000001, 0, 0.02, 0.050000000000000003, 15},
     0.050000000000000003,
     20,
     {-0.0092479864120742425, -0.012562947754626767, -0.00031914215849448535, 4.95505813626432, 0.69812811744978942,
      0.0029994000199997334, -0.0011639072701633934, 0, 0, 0.26553372278279352}},
};

TEST(ShipModels, MarinerMatchesMss) {
  const Mariner ship(MarinerParams{});
  double worst = 0.0;
  for (const MssMarinerCase& c : mss_mariner) {
    MarinerState s = from_array<MarinerState>(c.x);
    s.u = U0 + c.x[0];
    s.delta = -c.x[6];
    std::array<double, 7> expected = c.xdot;
    expected[6] = -c.xdot[6];
    expect_relative(ship.derivative(s, c.ui, EnvironmentSample{}, 0.0), expected, 1e-12, "Mariner vs MSS", &worst);
  }
  std::printf("Mariner vs MSS mariner.m: max relative difference %.3g\n", worst);
}

TEST(ShipModels, ContainerMatchesMss) {
  double worst = 0.0;
  for (const MssContainerCase& c : mss_container) {
    ContainerParams p;
    p.shaft_speed = c.n_c;
    const Container ship(p);
    expect_relative(ship.derivative(from_array<ContainerState>(c.x), c.delta_c, EnvironmentSample{}, 0.0), c.xdot,
                    1e-12, "container vs MSS", &worst);
  }
  std::printf("container vs MSS container.m: max relative difference %.3g\n", worst);
}

// ---- the interface ---------------------------------------------------------------------

TEST(ShipModels, DerivativeWithPoseIsTheSame) {
  const Mariner mariner(MarinerParams{});
  for (const MarinerCase& c : mariner_cases) {
    const MarinerState s = from_array<MarinerState>(c.state);
    const MarinerState a = mariner.derivative(s, c.command, c.environment, 0.0);
    const MarinerState b = mariner.derivative(s, mariner.pose(s, c.environment), c.command, c.environment, 0.0);
    for (std::size_t i = 0; i < MarinerState::size; ++i) EXPECT_EQ(a[i], b[i]);
  }
  const Container container(ContainerParams{});
  for (const ContainerCase& c : container_cases) {
    const ContainerState s = from_array<ContainerState>(c.state);
    const ContainerState a = container.derivative(s, c.command, c.environment, 0.0);
    const ContainerState b = container.derivative(s, container.pose(s, c.environment), c.command, c.environment, 0.0);
    for (std::size_t i = 0; i < ContainerState::size; ++i) EXPECT_EQ(a[i], b[i]);
  }
}

TEST(ShipModels, InitialStateAndPosition) {
  const trackline::VesselState start{10.0, -20.0, 0.5, 0.001};
  const Mariner mariner(MarinerParams{});
  const MarinerState m = mariner.initial_state(start);
  EXPECT_EQ(m.u, U0);
  EXPECT_EQ(m.v, 0.0);
  EXPECT_EQ(m.r, 0.001);
  EXPECT_EQ(m.x, 10.0);
  EXPECT_EQ(m.y, -20.0);
  EXPECT_EQ(m.psi, 0.5);
  EXPECT_EQ(mariner.yaw_input(m), 0.0);
  const Pose pm = mariner.position(m);
  EXPECT_EQ(pm.x, 10.0);
  EXPECT_EQ(pm.heading, 0.5);
  EXPECT_TRUE(std::isnan(pm.cos_heading));
  const Container container(ContainerParams{});
  const ContainerState c = container.initial_state(start);
  EXPECT_EQ(c.u, container.steady_speed());
  EXPECT_EQ(c.n, 70.0);
  EXPECT_EQ(c.psi, 0.5);
  EXPECT_EQ(c.phi, 0.0);
}

// ---- straight running ------------------------------------------------------------------

// At U0 with v = r = delta = 0 the Mariner's surge force vanishes exactly (X has no constant
// term), but Y0 and N0 (the single screw's asymmetry) give v' and r' != 0: the hand
// computation's -8.8110909303860615e-4 m/s^2 and +8.1606032496635866e-5 rad/s^2. With zero
// rudder the ship settles into a slow turn to starboard. ship_models_reference.py solves
// X = Y = N = 0 (Newton on the literal polynomials): u = 7.626572249261514 m/s,
// v = -0.22451068639138999 m/s, r = 2.967367748014016e-3 rad/s (R = 2571 m); the linear
// estimate (Yv v + Yr r = -Y0, Nv v + Nr r = -N0) would say v = -0.274 m/s, r = 3.58e-3 rad/s.
// The simulation reaches the nonlinear steady state (3000 s, 25 times the slowest mode's
// 118 s time constant) to 1e-9 relative.
TEST(ShipModels, MarinerStraightRunningAndItsDrift) {
  const Mariner ship(MarinerParams{});
  MarinerState s = ship.initial_state({});
  const MarinerState d = ship.derivative(s, 0.0, {}, 0.0);
  EXPECT_EQ(d.u, 0.0);
  EXPECT_NEAR(d.v, -0.00088110909303860615, 1e-12 * 0.00088110909303860615);
  EXPECT_NEAR(d.r, 8.1606032496635866e-05, 1e-12 * 8.1606032496635866e-05);
  const auto f = [&](double, const MarinerState& x) { return ship.derivative(x, 0.0, {}, 0.0); };
  for (int n = 0; n < 6000; ++n) s = trackline::rk4_step(f, s, 0.5);
  std::printf("Mariner, zero rudder, steady: u = %.9f m/s, v = %.9f m/s, r = %.9e rad/s, R = %.1f m\n", s.u, s.v,
              s.r, std::hypot(s.u, s.v) / s.r);
  EXPECT_NEAR(s.u, 7.626572249261514, 1e-9 * 7.626572249261514);
  EXPECT_NEAR(s.v, -0.22451068639138999, 1e-9 * 0.22451068639138999);
  EXPECT_NEAR(s.r, 2.967367748014016e-3, 1e-9 * 2.967367748014016e-3);
}

TEST(ShipModels, ContainerSteadySurgeSpeed) {
  const Container ship(ContainerParams{});
  // ship_models_reference.py's bisection on the literal X: 7.3295883458488191 m/s at 70 rpm.
  EXPECT_NEAR(ship.steady_speed(), 7.3295883458488191, 1e-12 * 7.3295883458488191);
  const ContainerState s = ship.initial_state({});
  // X(u) ~ 5e-4 (1 - u/u*) near the root: the bisection ends within a few ulps of u.
  EXPECT_LT(std::abs(ship.forces(s).X), 1e-17);
  const ContainerState d = ship.derivative(s, 0.0, {}, 0.0);
  for (std::size_t i : {0, 1, 2, 5, 6, 7, 8, 9}) EXPECT_LT(std::abs(d[i]), 1e-15) << i;
  // The closed form: at v = r = 0 the surge balance is a quadratic in U,
  // X_uu U^2 + (1-t) 2 D^4/L^2 n^2 (K_T0 + K_TJ (1-w) U/(n D)) = 0.
  const double D = 6.533, L = 175.0, n = 70.0 / 60.0, c = (1.0 - 0.175) * 2.0 * std::pow(D, 4) / (L * L);
  const double a = -0.0004226, b = c * n * n * (-0.455) * (1.0 - 0.184) / (n * D), k = c * n * n * 0.527;
  const double root = (-b - std::sqrt(b * b - 4.0 * a * k)) / (2.0 * a);
  EXPECT_NEAR(ship.steady_speed(), root, 1e-12 * root);
  std::printf("container steady surge speed at 70 rpm: %.17g m/s\n", ship.steady_speed());
}

// ---- signs -------------------------------------------------------------------------------

// trackline's sign: delta > 0 turns to starboard, r and psi increase, for both models (the
// Mariner's derivatives have the opposite sign, mapped in Mariner::derivative; container.m's
// already is trackline's). +-10 deg, well above the Mariner's 1.1 deg zero-rudder bias.
TEST(ShipModels, PositiveRudderTurnsToStarboard) {
  const Mariner mariner(MarinerParams{});
  const Container container(ContainerParams{});
  for (const double command : {10.0 * deg, -10.0 * deg}) {
    MarinerState m = mariner.initial_state({});
    ContainerState c = container.initial_state({});
    // The instantaneous yaw acceleration, rudder held at the command.
    m.delta = command;
    c.delta = command;
    const double m0 = mariner.derivative(mariner.initial_state({}), 0.0, {}, 0.0).r;
    EXPECT_GT((mariner.derivative(m, command, {}, 0.0).r - m0) * command, 0.0);
    EXPECT_GT(container.derivative(c, command, {}, 0.0).r * command, 0.0);
    // And over a minute of the servo turning the rudder.
    m = mariner.initial_state({});
    c = container.initial_state({});
    const auto fm = [&](double, const MarinerState& x) { return mariner.derivative(x, command, {}, 0.0); };
    const auto fc = [&](double, const ContainerState& x) { return container.derivative(x, command, {}, 0.0); };
    for (int n = 0; n < 600; ++n) {
      m = trackline::rk4_step(fm, m, 0.1);
      c = trackline::rk4_step(fc, c, 0.1);
    }
    EXPECT_GT(m.r * command, 0.0);
    EXPECT_GT(m.psi * command, 0.0);
    EXPECT_GT(c.r * command, 0.0);
    EXPECT_GT(c.psi * command, 0.0);
    EXPECT_NEAR(m.delta, command, 1e-12);
    EXPECT_NEAR(c.delta, command, 1e-12);
  }
}

// ---- the steady turn -------------------------------------------------------------------

// The linearised Mariner (linear derivatives only, hydrodynamic rudder delta_h = -delta) in
// nondimensional form: M' nu'' = [Yv Yr; Nv Nr] (v', r') + [Yd; Nd] delta_h. At the steady
// state the inertia drops out, and Cramer's rule on
//   Yv v' + Yr r' = -Yd delta_h,   Nv v' + Nr r' = -Nd delta_h
// gives r' = (Nv Yd - Yv Nd)/(Yv Nr - Yr Nv) delta_h = -(Nv Yd - Yv Nd)/(Yv Nr - Yr Nv) delta,
// r = r' U/L and the turning radius R = U/r = L/r'. With Yv = -1160e-5, Yr = -499e-5,
// Nv = -264e-5, Nr = -166e-5, Yd = 278e-5, Nd = -139e-5: r'/delta = 3.8576 [1/rad]
// (r = 3.2312e-3 rad/s and R = 2390 m at 1 deg). Simulated here with the MSS mass matrix.
constexpr double Yv = -1160e-5, Yr = -499e-5, Nv = -264e-5, Nr = -166e-5, Yd = 278e-5, Nd = -139e-5;

TEST(ShipModels, LinearisedMarinerSteadyTurnMatchesClosedForm) {
  const double slope = -(Nv * Yd - Yv * Nd) / (Yv * Nr - Yr * Nv);  // r'/delta [1/rad]
  EXPECT_NEAR(slope, 3.8575562278048126, 1e-14);
  constexpr double L = Mariner::length, m = 798e-5, xG = -0.023, Iz = 39.2e-5;
  constexpr double m22 = m + 748e-5, m23 = m * xG + 9.354e-5, m32 = m * xG - 4.646e-5, m33 = Iz + 43.8e-5;
  constexpr double det = m22 * m33 - m23 * m32;
  const double delta = 1.0 * deg, dh = -delta;
  std::array<double, 2> x{};  // v [m/s], r [rad/s]
  const auto f = [&](double, const std::array<double, 2>& s) {
    const double Y = Yv * s[0] / U0 + Yr * s[1] * L / U0 + Yd * dh;
    const double N = Nv * s[0] / U0 + Nr * s[1] * L / U0 + Nd * dh;
    return std::array<double, 2>{(m33 * Y - m23 * N) * U0 * U0 / (L * det), (-m32 * Y + m22 * N) * U0 * U0 / (L * L * det)};
  };
  for (int n = 0; n < 8000; ++n) x = trackline::rk4_step(f, x, 0.5);
  const double r_ss = slope * delta * U0 / L;
  EXPECT_NEAR(x[1], r_ss, 1e-10 * r_ss);
  EXPECT_NEAR(U0 / x[1], L / (slope * delta), 1e-9 * L / (slope * delta));
  std::printf("linearised Mariner at 1 deg: r = %.6e rad/s, R = %.1f m\n", x[1], U0 / x[1]);
}

// The full model cannot be compared with that closed form directly: Y0 and N0 hold it, at
// zero rudder, in a slow turn (v' = -0.0294, r' = 0.0626, du' = -0.0119), and the Mariner's
// course-stability margin Yv Nr - Yr Nv = 6.1e-6 is a small difference of 1.9e-5 and 1.3e-5,
// so the cubic terms (Nvvr v r, Yvvr v r ...) at that operating point cut the rudder's gain by a
// third. ship_models_reference.py linearises the literal X, Y, N about the zero-rudder steady
// state and solves the 3x3 (du', v', r') steady balance: r'/delta = 2.4285365383605817 there
// (the straight-running closed form says 3.8576). The full model's antisymmetric slope
// (r'(+delta) - r'(-delta))/(2 delta), which removes every even-order term, approaches it as
// delta^2: measured 1.71 % above at 0.5 deg and 0.44 % at 0.25 deg (ratio 3.9, the O(delta^2)
// of the cubic terms). Tolerances: 2.5 % at 0.5 deg, 0.7 % at 0.25 deg, ratio in [3.5, 4.5].
TEST(ShipModels, MarinerSteadyTurnApproachesTheLinearisation) {
  constexpr double slope = 2.4285365383605817;
  const Mariner ship(MarinerParams{});
  const auto steady = [&](double command) {
    MarinerState s = ship.initial_state({});
    const auto f = [&](double, const MarinerState& x) { return ship.derivative(x, command, {}, 0.0); };
    for (int n = 0; n < 8000; ++n) s = trackline::rk4_step(f, s, 0.5);
    return s.r * Mariner::length / std::hypot(s.u, s.v);  // r' = r L/U
  };
  std::array<double, 2> relative{};
  const std::array<double, 2> rudders{0.5 * deg, 0.25 * deg}, tolerances{0.025, 0.007};
  for (std::size_t i = 0; i < 2; ++i) {
    const double measured = 0.5 * (steady(rudders[i]) - steady(-rudders[i])) / rudders[i];
    relative[i] = measured / slope - 1.0;
    std::printf("Mariner steady turn at %.2f deg: r'/delta = %.6f (linearised %.6f, %+.3f %%)\n", rudders[i] / deg,
                measured, slope, 100.0 * relative[i]);
    EXPECT_LT(std::abs(relative[i]), tolerances[i]);
  }
  EXPECT_GT(relative[0] / relative[1], 3.5);
  EXPECT_LT(relative[0] / relative[1], 4.5);
}

// ---- the current -------------------------------------------------------------------------

// Relative-velocity formulation: the hydrodynamics see only the velocities through the
// water, so a current changes nothing but the ground track, which moves by exactly V_c t.
TEST(ShipModels, CurrentOnlyMovesTheGroundTrack) {
  const EnvironmentSample current{0.0, 0.6, -0.8};
  const Mariner mariner(MarinerParams{});
  const Container container(ContainerParams{});
  MarinerState m_still = mariner.initial_state({0.0, 0.0, 0.3, 0.0}), m_current = m_still;
  ContainerState c_still = container.initial_state({0.0, 0.0, 0.3, 0.0}), c_current = c_still;
  const double h = 0.5;
  const int steps = 1200;
  for (int n = 0; n < steps; ++n) {
    m_still = trackline::rk4_step([&](double, const MarinerState& x) { return mariner.derivative(x, 0.0, {}, 0.0); },
                                  m_still, h);
    m_current = trackline::rk4_step(
        [&](double, const MarinerState& x) { return mariner.derivative(x, 0.0, current, 0.0); }, m_current, h);
    c_still = trackline::rk4_step(
        [&](double, const ContainerState& x) { return container.derivative(x, 0.0, {}, 0.0); }, c_still, h);
    c_current = trackline::rk4_step(
        [&](double, const ContainerState& x) { return container.derivative(x, 0.0, current, 0.0); }, c_current, h);
  }
  const double t = steps * h;
  for (std::size_t i : {0, 1, 2, 5, 6}) EXPECT_EQ(m_still[i], m_current[i]) << i;
  for (std::size_t i : {0, 1, 2, 5, 6, 7, 8, 9}) EXPECT_EQ(c_still[i], c_current[i]) << i;
  EXPECT_NEAR(m_current.x - m_still.x, 0.6 * t, 1e-9 * t);
  EXPECT_NEAR(m_current.y - m_still.y, -0.8 * t, 1e-9 * t);
  EXPECT_NEAR(c_current.x - c_still.x, 0.6 * t, 1e-9 * t);
  EXPECT_NEAR(c_current.y - c_still.y, -0.8 * t, 1e-9 * t);
  // The pose: velocity over ground = through the water + V_c, the derivative integrates it.
  const Pose still = mariner.pose(m_still, {}), drifted = mariner.pose(m_still, current);
  EXPECT_EQ(drifted.velocity_north, still.velocity_north + 0.6);
  EXPECT_EQ(drifted.velocity_east, still.velocity_east - 0.8);
  EXPECT_NEAR(drifted.speed, std::hypot(drifted.velocity_north, drifted.velocity_east), 1e-15);
  const MarinerState dm = mariner.derivative(m_still, 0.0, current, 0.0);
  EXPECT_EQ(dm.x, drifted.velocity_north);
  EXPECT_EQ(dm.y, drifted.velocity_east);
  // In still water the course is the heading plus the drift angle atan2(v, u).
  EXPECT_NEAR(still.course, m_still.psi + std::atan2(m_still.v, m_still.u), 1e-15);
  const Pose cs = container.pose(c_still, {}), cd = container.pose(c_still, current);
  EXPECT_EQ(cd.velocity_north, cs.velocity_north + 0.6);
  EXPECT_EQ(cd.velocity_east, cs.velocity_east - 0.8);
}

TEST(ShipModels, CourseIsHeadingWithoutCurrentAndSway) {
  const Mariner mariner(MarinerParams{});
  const Container container(ContainerParams{});
  for (const double psi : {0.0, 0.4, -2.0, 7.0}) {
    MarinerState m = mariner.initial_state({0.0, 0.0, psi, 0.0});
    m.r = 0.01;
    const Pose pm = mariner.pose(m, {});
    EXPECT_EQ(pm.course, psi);
    EXPECT_EQ(pm.speed, U0);
    const trackline::math::SineCosine heading = trackline::math::sincos(psi);  // the simulation's functions (M0a)
    EXPECT_EQ(pm.velocity_north, U0 * heading.cos);
    EXPECT_EQ(pm.velocity_east, U0 * heading.sin);
    ContainerState c = container.initial_state({0.0, 0.0, psi, 0.0});
    c.phi = 0.1;  // roll alone does not make a drift angle
    const Pose pc = container.pose(c, {});
    EXPECT_EQ(pc.course, psi);
    EXPECT_EQ(pc.speed, container.steady_speed());
  }
}

// ---- the state arithmetic -----------------------------------------------------------------

template <class S>
void check_state_arithmetic() {
  std::array<double, S::size> s{}, k1{}, k2{}, k3{}, k4{};
  for (std::size_t i = 0; i < S::size; ++i) {
    s[i] = 1.0 + 0.5 * static_cast<double>(i);
    k1[i] = 0.1 * static_cast<double>(i) - 0.3;
    k2[i] = 2.0 - 0.7 * static_cast<double>(i);
    k3[i] = 0.25 * static_cast<double>(i * i);
    k4[i] = -1.5 + 0.01 * static_cast<double>(i);
  }
  const double h = 0.37;
  const S a = axpy(from_array<S>(s), h, from_array<S>(k1));
  const S c = rk4_combine(from_array<S>(s), h, from_array<S>(k1), from_array<S>(k2), from_array<S>(k3),
                          from_array<S>(k4));
  const auto ra = trackline::axpy(s, h, k1);
  const auto rc = trackline::rk4_combine(s, h, k1, k2, k3, k4);
  for (std::size_t i = 0; i < S::size; ++i) {
    EXPECT_EQ(a[i], ra[i]) << i;
    EXPECT_EQ(c[i], rc[i]) << i;
  }
  EXPECT_EQ(finite_probe(from_array<S>(s)), 0.0);
  for (std::size_t i = 0; i < S::size; ++i)
    for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      S broken = from_array<S>(s);
      broken[i] = bad;
      EXPECT_TRUE(std::isnan(finite_probe(broken))) << i;
      EXPECT_FALSE(trackline::all_finite(broken)) << i;
    }
}

TEST(ShipModels, StateArithmetic) {
  check_state_arithmetic<MarinerState>();
  check_state_arithmetic<ContainerState>();
  MarinerState m{1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(m[0], 1.0);
  EXPECT_EQ(m[3], 4.0);
  EXPECT_EQ(m[6], 7.0);
  ContainerState c{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_EQ(c[6], 7.0);
  EXPECT_EQ(c[9], 10.0);
}

// ---- the servo ---------------------------------------------------------------------------

TEST(ShipModels, RudderServoLimits) {
  const Mariner mariner(MarinerParams{});
  const Container container(ContainerParams{});
  // {command, delta, Mariner's rate, container's rate} [rad], [rad/s]
  const std::array<std::array<double, 4>, 5> table{{
      {0.02, 0.0, 0.02, 0.02},                    // linear servo
      {0.5, 0.0, 5.0 * deg, 5.0 * deg},           // rate-limited
      {1.0, 40.0 * deg, 0.0, -5.0 * deg},         // angle-limited command: 40 deg / 10 deg
      {-1.0, -39.0 * deg, -1.0 * deg, 5.0 * deg}, // at -40 deg it stops; -10 deg is above -39
      {-0.01, 0.0, -0.01, -0.01},
  }};
  for (const auto& row : table) {
    EXPECT_NEAR(mariner.rudder_rate(row[0], row[1]), row[2], 1e-15);
    EXPECT_NEAR(container.rudder_rate(row[0], row[1]), row[3], 1e-15);
  }
}

// ---- the step bounds ---------------------------------------------------------------------

/// Every mode of the full model's Jacobian at `s` (central differences, Eigen) allows at
/// least `bound` [s]; returns the tightest mode's step.
template <class Ship>
double tightest_mode_step(const Ship& ship, const typename Ship::State& s) {
  using S = typename Ship::State;
  constexpr std::size_t n = S::size;
  Eigen::MatrixXd J(n, n);
  for (std::size_t j = 0; j < n; ++j) {
    const double step = 1e-6 * std::fmax(1e-3, std::abs(s[j]));
    S plus = s, minus = s;
    plus[j] += step;
    minus[j] -= step;
    const S fp = ship.derivative(plus, ship.yaw_input(s), {}, 0.0);
    const S fm = ship.derivative(minus, ship.yaw_input(s), {}, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = (fp[i] - fm[i]) / (2.0 * step);
  }
  const Eigen::VectorXcd lambda = J.eigenvalues();
  double tightest = HUGE_VAL;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    const double magnitude = std::abs(lambda(i));
    if (magnitude < 1e-9) continue;  // the position and heading integrators
    const double angle = std::atan2(std::abs(lambda(i).imag()), lambda(i).real());
    tightest = std::fmin(tightest, trackline::rk4_stability_radius(angle) / magnitude);
  }
  return tightest;
}

TEST(ShipModels, StepBounds) {
  const trackline::StepBound mariner = Mariner::step_bound(MarinerParams{});
  const trackline::StepBound container = Container::step_bound(ContainerParams{});
  std::printf("Mariner step bound %.6f s (%s)\ncontainer step bound %.6f s (%s)\n", mariner.max_step, mariner.mode,
              container.max_step, container.mode);
  // The servo's pole 1 s^-1 binds: 2.7853 s, RK4's radius on the negative real axis.
  EXPECT_NEAR(mariner.max_step, 2.785293563, 1e-6);
  EXPECT_NEAR(container.max_step, 2.785293563, 1e-6);
  EXPECT_EQ(mariner.pole_magnitude, 1.0);
  const Mariner m(MarinerParams{});
  const Container c(ContainerParams{});
  // The full models' modes at straight running all allow at least the bound (the rudder
  // held, so that the servo's mode is linear).
  const double m_modes = tightest_mode_step(m, m.initial_state({}));
  const double c_modes = tightest_mode_step(c, c.initial_state({}));
  EXPECT_NEAR(m_modes, mariner.max_step, 1e-6 * mariner.max_step);
  EXPECT_NEAR(c_modes, container.max_step, 1e-6 * container.max_step);
  // A slower servo leaves the hull's fastest mode binding: check the models' own bounds.
  MarinerParams slow;
  slow.servo.rudder_time_constant = 100.0;
  const trackline::StepBound hull = Mariner::step_bound(slow);
  EXPECT_NEAR(hull.pole_magnitude, 0.12881605406989766, 1e-12);  // ship_models_reference.py
  ContainerParams slow_c;
  slow_c.servo.rudder_time_constant = 100.0;
  const trackline::StepBound hull_c = Container::step_bound(slow_c);
  const Container sc(slow_c);
  EXPECT_NEAR(hull_c.max_step, tightest_mode_step(sc, sc.initial_state({})), 1e-5 * hull_c.max_step);
  std::printf("hull modes: Mariner %.4f s (%s), container %.4f s (%s)\n", hull.max_step, hull.mode, hull_c.max_step,
              hull_c.mode);
}

// ---- validation --------------------------------------------------------------------------

TEST(ShipModels, ValidationNamesTheKey) {
  // The key as a scenario spells it (issue 21 item 6: vessel.rudder_time_constant and
  // vessel.shaft_speed, which do not exist, were named).
  const auto expect_error = [](auto construct, const std::string& key) {
    try {
      construct();
      ADD_FAILURE() << "no error for " << key;
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.where(), key) << e.what();
      EXPECT_TRUE(std::string(e.what()).starts_with(key + " = ")) << e.what();
    }
  };
  MarinerParams m;
  m.speed = -1.0;
  expect_error([&] { Mariner{m}; }, "vessel.mariner.speed");
  m = {};
  m.servo.max_rudder = 2.0;
  expect_error([&] { Mariner{m}; }, "vessel.mariner.max_rudder");
  m = {};
  m.servo.rudder_time_constant = std::nan("");
  expect_error([&] { Mariner{m}; }, "vessel.mariner.rudder_time_constant");
  ContainerParams c;
  c.shaft_speed = 200.0;
  expect_error([&] { Container{c}; }, "vessel.container.shaft_speed");
  c = {};
  c.shaft_speed = 0.001;
  expect_error([&] { Container{c}; }, "vessel.container.shaft_speed");  // no straight-running speed
  c = {};
  c.servo.max_rudder_rate = 0.0;
  expect_error([&] { Container{c}; }, "vessel.container.max_rudder_rate");
}

TEST(ShipModels, StepBoundsNameTheShipsKeys) {
  // The mode text names the key whose value sets it: the scenario reader blames that key when
  // it was given after simulation.step (a key that does not exist was never blamed).
  MarinerParams m;
  m.servo.rudder_time_constant = 1e-3;
  EXPECT_NE(std::string(Mariner::step_bound(m).mode).find("(vessel.mariner.rudder_time_constant)"), std::string::npos)
      << Mariner::step_bound(m).mode;
  ContainerParams c;
  c.servo.rudder_time_constant = 1e-3;
  EXPECT_NE(std::string(Container::step_bound(c).mode).find("(vessel.container.rudder_time_constant)"),
            std::string::npos)
      << Container::step_bound(c).mode;
  EXPECT_NE(std::string(Mariner::step_bound(MarinerParams{}).mode).find("vessel.mariner."), std::string::npos)
      << Mariner::step_bound(MarinerParams{}).mode;
}

}  // namespace test_ship_models
