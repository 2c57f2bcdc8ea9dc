// The true vessel (plant/nomoto.hpp, core/vessel_params.hpp): closed-form step response,
// sign conventions and parameter validation (paper eq. 2-4).
#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "trackline/core/error.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/plant/nomoto.hpp"

namespace test_nomoto {

using trackline::Nomoto;
using trackline::NomotoParams;
using trackline::ParameterError;
using trackline::VesselState;

using State4 = std::array<double, 4>;

State4 pack(const VesselState& s) { return {s.x, s.y, s.psi, s.r}; }
VesselState unpack(const State4& a) { return {a[0], a[1], a[2], a[3]}; }

// With alpha = 0 the yaw channel is linear, r' = (-r + K delta0)/T, and from r(0) = psi(0) = 0:
//   r(t)   = K delta0 (1 - exp(-t/T))
//   psi(t) = K delta0 (t - T (1 - exp(-t/T)))
TEST(NomotoPlant, LinearStepResponseMatchesClosedForm) {
  NomotoParams p;
  p.alpha = 0.0;
  const Nomoto vessel(p);
  const double delta0 = 0.1;  // [rad]
  const double h = 0.01;      // [s]
  const int steps = 300;      // 3 s, about 9 time constants: the transient and the ramp both tested
  State4 x{};
  auto f = [&](double, const State4& s) { return pack(vessel.derivative(unpack(s), delta0, 0.0)); };
  const double r_inf = p.K * delta0;
  // RK4's per-step error on the transient K delta0 exp(-t/T) is (h/T)^5/120 of it; summed over
  // n steps and decayed, the global error in r is n (h/T)^5/120 K delta0 exp(-n h/T), whose
  // maximum over n is (T/h) e^-1 (h/T)^5/120 K delta0 = 2.6e-9 K delta0 here. psi integrates
  // that error: its integral over all t is e T times the peak. 1.5x margin, no more.
  const double z = h / p.T;
  const double predicted_r = std::exp(-1.0) / z * std::pow(z, 5) / 120.0 * r_inf;
  const double tol_r = 1.5 * predicted_r;
  const double tol_psi = 1.5 * predicted_r * std::exp(1.0) * p.T;
  double worst_r = 0.0;
  double worst_psi = 0.0;
  for (int n = 1; n <= steps; ++n) {
    x = trackline::rk4_step(f, x, h);
    const double t = n * h;
    const double decay = std::exp(-t / p.T);
    worst_r = std::max(worst_r, std::abs(x[3] - r_inf * (1.0 - decay)));
    worst_psi = std::max(worst_psi, std::abs(x[2] - r_inf * (t - p.T * (1.0 - decay))));
  }
  EXPECT_LT(worst_r, tol_r);
  EXPECT_LT(worst_psi, tol_psi);
  // The bound is tight: the measured error is the predicted RK4 truncation, not something
  // smaller that a looser bound would also accept.
  EXPECT_GT(worst_r, 0.5 * predicted_r);
  std::printf("linear Nomoto step: max |r error| %.3g (predicted %.3g), max |psi error| %.3g\n", worst_r, predicted_r,
              worst_psi);
}

// The same closed form at a different T and a negative rudder: catches a K/T or sign mix-up
// that the paper's values could hide.
TEST(NomotoPlant, LinearStepResponseOtherParameters) {
  NomotoParams p;
  p.K = 0.3;
  p.T = 2.0;
  p.alpha = 0.0;
  p.speed = 3.0;
  const Nomoto vessel(p);
  const double delta0 = -0.2;
  State4 x{};
  auto f = [&](double, const State4& s) { return pack(vessel.derivative(unpack(s), delta0, 0.0)); };
  for (int n = 0; n < 1000; ++n) x = trackline::rk4_step(f, x, 0.01);
  const double t = 10.0;
  const double r_inf = p.K * delta0;
  EXPECT_NEAR(x[3], r_inf * (1.0 - std::exp(-t / p.T)), 1e-10);
  EXPECT_NEAR(x[2], r_inf * (t - p.T * (1.0 - std::exp(-t / p.T))), 1e-9);
}

struct SignRow {
  const char* what;
  VesselState state;
  double rudder;
  double eta;
};

// Sign conventions as a table: each row's derivative is checked against the formula written
// out independently here (paper eq. 2-4): x' = U cos psi, y' = U sin psi, psi' = r,
// r' = -(r + alpha r^3)/T + (K/T) delta + eta; and the sign each row is about.
TEST(NomotoPlant, DerivativeSignConventions) {
  const NomotoParams p;  // paper values
  const Nomoto vessel(p);
  const std::vector<SignRow> rows = {
      {"positive rudder turns to positive r'", {0, 0, 0, 0}, +0.1, 0.0},
      {"negative rudder turns to negative r'", {0, 0, 0, 0}, -0.1, 0.0},
      {"yaw rate is damped", {0, 0, 0, 0.2}, 0.0, 0.0},
      {"negative yaw rate is damped", {0, 0, 0, -0.2}, 0.0, 0.0},
      {"psi' = r", {0, 0, 0.4, 0.05}, 0.0, 0.0},
      {"positive heading moves to positive y", {0, 0, 0.3, 0}, 0.0, 0.0},
      {"negative heading moves to negative y", {0, 0, -0.3, 0}, 0.0, 0.0},
      {"disturbance adds to r'", {0, 0, 0, 0}, 0.0, 0.05},
      {"position does not enter", {123.0, -456.0, 0.1, 0.1}, 0.02, -0.01},
  };
  for (const SignRow& row : rows) {
    SCOPED_TRACE(row.what);
    const VesselState d = vessel.derivative(row.state, row.rudder, row.eta);
    const VesselState& s = row.state;
    const double r_dot = -(s.r + p.alpha * s.r * s.r * s.r) / p.T + p.K / p.T * row.rudder + row.eta;
    EXPECT_NEAR(d.x, p.speed * std::cos(s.psi), 1e-14);
    EXPECT_NEAR(d.y, p.speed * std::sin(s.psi), 1e-14);
    EXPECT_EQ(d.psi, s.r);
    EXPECT_NEAR(d.r, r_dot, 1e-14);
    EXPECT_EQ(vessel.yaw_acceleration(s.r, row.rudder, row.eta), d.r);
  }
  // The signs themselves, stated once more so a consistent sign flip in formula and code
  // would still be caught.
  EXPECT_GT(vessel.derivative({}, +0.1, 0.0).r, 0.0);
  EXPECT_LT(vessel.derivative({}, -0.1, 0.0).r, 0.0);
  EXPECT_LT(vessel.derivative({0, 0, 0, 0.2}, 0.0, 0.0).r, 0.0);
  EXPECT_GT(vessel.derivative({0, 0, 0.3, 0}, 0.0, 0.0).y, 0.0);
  EXPECT_LT(vessel.derivative({0, 0, -0.3, 0}, 0.0, 0.0).y, 0.0);
  EXPECT_GT(vessel.derivative({0, 0, 0.3, 0}, 0.0, 0.0).x, 0.0);
  EXPECT_DOUBLE_EQ(vessel.derivative({}, 0.0, 0.0).x, p.speed);
  EXPECT_DOUBLE_EQ(vessel.derivative({}, 0.0, 0.05).r, 0.05);
}

TEST(NomotoPlant, CubicTermDampsLargeYawRate) {
  NomotoParams p;
  p.alpha = 0.5;
  const Nomoto vessel(p);
  const double r = 2.0;
  EXPECT_NEAR(vessel.yaw_acceleration(r, 0.0, 0.0), -(r + 0.5 * r * r * r) / p.T, 1e-14);
  EXPECT_DOUBLE_EQ(p.rudder_effectiveness(), p.K / p.T);
}

struct ValidationRow {
  const char* field;
  double NomotoParams::*member;
  double value;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every rejected value, field by field; the message and where() must name "vessel.<field>".
TEST(NomotoParamsValidation, RejectsBadValuesNamingTheField) {
  const std::vector<ValidationRow> rows = {
      {"K", &NomotoParams::K, 0.0},         {"K", &NomotoParams::K, kNaN},
      {"K", &NomotoParams::K, kInf},        {"K", &NomotoParams::K, -kInf},
      {"T", &NomotoParams::T, 0.0},         {"T", &NomotoParams::T, -1.0},
      {"T", &NomotoParams::T, -0.0},        {"T", &NomotoParams::T, kNaN},
      {"T", &NomotoParams::T, kInf},        {"alpha", &NomotoParams::alpha, -1e-6},
      {"alpha", &NomotoParams::alpha, kNaN}, {"alpha", &NomotoParams::alpha, kInf},
      {"speed", &NomotoParams::speed, 0.0}, {"speed", &NomotoParams::speed, -5.0},
      {"speed", &NomotoParams::speed, kNaN}, {"speed", &NomotoParams::speed, kInf},
  };
  for (const ValidationRow& row : rows) {
    NomotoParams p;
    p.*row.member = row.value;
    const std::string expected = std::string("vessel.") + row.field;
    SCOPED_TRACE(expected + " = " + std::to_string(row.value));
    try {
      p.validate("vessel");
      ADD_FAILURE() << "validate() accepted the value";
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.where(), expected);
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
    // The plant's constructor validates under the same name.
    EXPECT_THROW(Nomoto{p}, ParameterError);
  }
}

TEST(NomotoParamsValidation, DefaultWhereIsTheStructName) {
  NomotoParams p;
  p.T = -1.0;
  try {
    p.validate();
    FAIL() << "accepted T = -1";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.where(), "NomotoParams.T");
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << "message should carry the value: " << e.what();
  }
}

TEST(NomotoParamsValidation, AcceptsBoundaryValues) {
  NomotoParams p;
  EXPECT_NO_THROW(p.validate());  // paper values
  p.alpha = 0.0;                  // linear Nomoto
  EXPECT_NO_THROW(p.validate());
  p.K = -0.5;                     // reversed rudder sign is a vessel, not an error
  EXPECT_NO_THROW(p.validate());
  p.T = 1e-6;
  p.speed = 1e-3;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace test_nomoto
