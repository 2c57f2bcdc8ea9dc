// Parameter validation everywhere (issue 4, item 1; model.md section 5.2): for every params
// struct, every field is refused with NaN, +inf, -inf and each out-of-range value, with an
// error naming the field (or scenario key path), the value and the rule; random values drawn
// inside the documented ranges are all accepted. Also the RK4 step bound of model.md section
// 5.1: its radius, which closed-loop mode sets it, and that it is where runs really diverge.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "support/line_plant.hpp"
#include "support/invariant_checks.hpp"
#include "support/test_support.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/core/error.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/scenario.hpp"

namespace test_validation {

using trackline::ControllerParams;
using trackline::ControllerType;
using trackline::ParameterError;
using trackline::Scenario;
using trackline::SimulationParams;
using trackline::test::expect_rejected_with;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The rules, as the messages spell them.
const std::string kPositive = "must be finite and > 0";
const std::string kNonnegative = "must be finite and >= 0";
const std::string kFinite = "must be finite";
const std::string kNonzero = "must be finite and != 0";
// The ranges with bounds of their own (the tables' `at_most`, `at_least`).
const std::string kYawTimeConstant = "must be finite and > 0 and <= 10000 s";
const std::string kNorrbin = "must be finite and >= 0 and <= 10000 s²";
const std::string kVesselSpeed = "must be finite and >= 0.001 m/s";
const std::string kFdoBeta = "must be finite and >= 0.001";

/// One rejected value of one field of a params struct P: `set` writes it, `rule` is (part of)
/// the rule the message must state.
template <class P>
struct BadValue {
  std::string key;
  std::function<void(P&, double)> set;
  double value;
  std::string rule;
};

/// NaN, +inf and -inf for a field whose rule is `rule` (a finite-only field's rule included).
template <class P>
void add_non_finite(std::vector<BadValue<P>>& rows, const std::string& key, std::function<void(P&, double)> set,
                    const std::string& rule) {
  for (double v : {kNaN, kInf, -kInf}) rows.push_back({key, set, v, rule});
}

/// Runs the table: each row spoils a fresh default P, `validate` must reject it as the row
/// says, and `construct` (the constructor that validates) must throw ParameterError too.
template <class P, class Validate, class Construct>
void run_table(const std::vector<BadValue<P>>& rows, const P& valid, Validate&& validate, Construct&& construct) {
  for (const BadValue<P>& row : rows) {
    P p = valid;
    row.set(p, row.value);
    SCOPED_TRACE(row.key + " = " + trackline::format_number(row.value));
    expect_rejected_with([&] { validate(p); }, row.key, row.value, row.rule);
    EXPECT_THROW(construct(p), ParameterError);
  }
  // The unspoiled value itself is accepted: the rows test the field, not a broken default.
  EXPECT_NO_THROW(validate(valid));
  EXPECT_NO_THROW(construct(valid));
}

// ---- NomotoParams ------------------------------------------------------------------------

TEST(ValidationTable, NomotoParamsEveryField) {
  using trackline::NomotoParams;
  std::vector<BadValue<NomotoParams>> rows;
  const auto K = [](NomotoParams& p, double v) { p.K = v; };
  const auto T = [](NomotoParams& p, double v) { p.T = v; };
  const auto alpha = [](NomotoParams& p, double v) { p.alpha = v; };
  const auto speed = [](NomotoParams& p, double v) { p.speed = v; };
  add_non_finite<NomotoParams>(rows, "vessel.K", K, kNonzero);
  rows.push_back({"vessel.K", K, 0.0, kNonzero});
  add_non_finite<NomotoParams>(rows, "vessel.T", T, kYawTimeConstant);
  for (double v : {0.0, -0.0}) rows.push_back({"vessel.T", T, v, kYawTimeConstant});
  // T < 0 (course-unstable) is refused with the reason (model.md section 5.2).
  for (double v : {-1.0, -0.332, -1e-300}) rows.push_back({"vessel.T", T, v, kYawTimeConstant + " (T < 0 is a course-unstable vessel and not supported: its yaw mode grows as exp(-t/T) whenever the rudder saturates)"});
  // A T so small that 1/T overflows (subnormal): the controllers divide by it.
  rows.push_back({"vessel.T", T, 1e-310, "1/T is finite"});
  add_non_finite<NomotoParams>(rows, "vessel.alpha", alpha, kNorrbin);
  for (double v : {-0.1, -1e-12})
    rows.push_back({"vessel.alpha", alpha, v, kNorrbin + " (alpha < 0 makes the cubic term destabilising: r escapes to infinity in finite time once r^2 > -1/alpha)"});
  add_non_finite<NomotoParams>(rows, "vessel.speed", speed, kVesselSpeed);
  for (double v : {0.0, -5.0}) rows.push_back({"vessel.speed", speed, v, kVesselSpeed});
  // K/T or its inverse not finite: K tiny against T, or K huge against a small T.
  // (T at its upper bound: beyond it T itself is refused first.)
  rows.push_back({"vessel.K", [](NomotoParams& p, double v) { p.K = v; p.T = 1e4; }, 1e-310, "rudder effectiveness K/T"});
  rows.push_back({"vessel.K", [](NomotoParams& p, double v) { p.K = v; p.T = 1e-10; }, 1e300, "rudder effectiveness K/T"});
  run_table<NomotoParams>(
      rows, NomotoParams{}, [](const NomotoParams& p) { p.validate("vessel"); },
      [](const NomotoParams& p) { (void)trackline::Nomoto(p); });
  // K < 0 (a rudder acting the other way) is inside the range.
  NomotoParams reversed;
  reversed.K = -0.707;
  EXPECT_NO_THROW(reversed.validate("vessel"));
}

// ---- TlcParams and SoldParams --------------------------------------------------------------

TEST(ValidationTable, TlcParamsEveryField) {
  using trackline::TlcParams;
  std::vector<BadValue<TlcParams>> rows;
  // The design model: each field under controller.model (the NomotoParams rules).
  add_non_finite<TlcParams>(rows, "controller.model.K", [](TlcParams& p, double v) { p.model.K = v; }, kNonzero);
  rows.push_back({"controller.model.K", [](TlcParams& p, double v) { p.model.K = v; }, 0.0, kNonzero});
  rows.push_back({"controller.model.T", [](TlcParams& p, double v) { p.model.T = v; }, -0.332, "course-unstable"});
  rows.push_back({"controller.model.T", [](TlcParams& p, double v) { p.model.T = v; }, 0.0, kYawTimeConstant});
  rows.push_back({"controller.model.alpha", [](TlcParams& p, double v) { p.model.alpha = v; }, -0.1, "finite time"});
  rows.push_back({"controller.model.speed", [](TlcParams& p, double v) { p.model.speed = v; }, 0.0, kVesselSpeed});
  const auto k = [](TlcParams& p, double v) { p.k = v; };
  const auto zeta = [](TlcParams& p, double v) { p.zeta = v; };
  const auto omega = [](TlcParams& p, double v) { p.omega_n = v; };
  const auto sold = [](TlcParams& p, double v) { p.sold.time_constant = v; };
  const auto command = [](TlcParams& p, double v) { p.command_we = v; };
  add_non_finite<TlcParams>(rows, "controller.k", k, kPositive);
  for (double v : {0.0, -0.005}) rows.push_back({"controller.k", k, v, kPositive});
  add_non_finite<TlcParams>(rows, "controller.zeta", zeta, kPositive);
  for (double v : {0.0, -0.7}) rows.push_back({"controller.zeta", zeta, v, kPositive});
  add_non_finite<TlcParams>(rows, "controller.omega_n", omega, kPositive);
  for (double v : {0.0, -3.0}) rows.push_back({"controller.omega_n", omega, v, kPositive});
  // omega_n^2 overflows or vanishes: A_cl is not Hurwitz in floating point.
  for (double v : {1e200, 1e-200}) rows.push_back({"controller.omega_n", omega, v, "tau1 = omega_n^2"});
  // 2 zeta omega_n vanishes although both are > 0.
  rows.push_back({"controller.zeta", [](TlcParams& p, double v) { p.zeta = v; p.omega_n = 1e-150; }, 1e-200,
                  "tau2 = 2 zeta omega_n"});
  add_non_finite<TlcParams>(rows, "controller.sold_time_constant", sold, kPositive);
  for (double v : {0.0, -2.3885}) rows.push_back({"controller.sold_time_constant", sold, v, kPositive});
  for (double v : {1e-200, 1e200}) rows.push_back({"controller.sold_time_constant", sold, v, "1/T_s^2"});
  add_non_finite<TlcParams>(rows, "controller.command_we", command, kFinite);
  rows.push_back({"controller.sold_start",
                  [](TlcParams& p, double v) { p.sold_start = static_cast<trackline::SoldStart>(static_cast<int>(v)); }, 7.0,
                  "must be output or command"});
  run_table<TlcParams>(
      rows, TlcParams{}, [](const TlcParams& p) { p.validate("controller"); },
      [](const TlcParams& p) { (void)trackline::Tlc(p); });
}

TEST(ValidationTable, SoldParamsAloneUsesItsOwnName) {
  using trackline::SoldParams;
  std::vector<BadValue<SoldParams>> rows;
  const auto t = [](SoldParams& p, double v) { p.time_constant = v; };
  add_non_finite<SoldParams>(rows, "SoldParams.time_constant", t, kPositive);
  for (double v : {0.0, -1.0}) rows.push_back({"SoldParams.time_constant", t, v, kPositive});
  rows.push_back({"SoldParams.time_constant", t, 1e-160, "1/T_s^2"});
  run_table<SoldParams>(
      rows, SoldParams{}, [](const SoldParams& p) { p.validate(); }, [](const SoldParams& p) { (void)trackline::Sold(p); });
}

// ---- NDO and FDO -------------------------------------------------------------------------

TEST(ValidationTable, NdoParamsEveryField) {
  using trackline::NdoTlcParams;
  std::vector<BadValue<NdoTlcParams>> rows;
  const auto gain = [](NdoTlcParams& p, double v) { p.ndo.gain = v; };
  add_non_finite<NdoTlcParams>(rows, "controller.ndo.gain", gain, kPositive);
  for (double v : {0.0, -1.0}) rows.push_back({"controller.ndo.gain", gain, v, kPositive});
  // The shared TLC part is checked too.
  rows.push_back({"controller.zeta", [](NdoTlcParams& p, double v) { p.tlc.zeta = v; }, 0.0, kPositive});
  run_table<NdoTlcParams>(
      rows, NdoTlcParams{}, [](const NdoTlcParams& p) { p.validate("controller"); },
      [](const NdoTlcParams& p) { (void)trackline::NdoTlc(p); });
  // NdoParams alone names its own default prefix.
  expect_rejected_with([] { trackline::validate_params(trackline::NdoParams{-1.0}, "controller.ndo"); }, "controller.ndo.gain", -1.0, kPositive);
}

TEST(ValidationTable, FdoParamsEveryField) {
  using trackline::FdoTlcParams;
  std::vector<BadValue<FdoTlcParams>> rows;
  const auto epsilon = [](FdoTlcParams& p, double v) { p.fdo.epsilon = v; };
  const auto beta = [](FdoTlcParams& p, double v) { p.fdo.beta = v; };
  const auto bound = [](FdoTlcParams& p, double v) { p.fdo.theta_bound = v; };
  const auto weight = [](FdoTlcParams& p, double v) { p.fdo.lyapunov_weight = v; };
  const auto width = [](FdoTlcParams& p, double v) { p.fdo.fuzzy.membership_width = v; };
  const auto spacing = [](FdoTlcParams& p, double v) { p.fdo.fuzzy.membership_spacing = v; };
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.epsilon", epsilon, kPositive);
  for (double v : {0.0, -1.6}) rows.push_back({"controller.fdo.epsilon", epsilon, v, kPositive});
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.beta", beta, kFdoBeta);
  for (double v : {0.0, -1000.0}) rows.push_back({"controller.fdo.beta", beta, v, kFdoBeta});
  rows.push_back({"controller.fdo.beta", beta, 1e-310, kFdoBeta + " (the robust term"});
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.theta_bound", bound, kPositive);  // M_theta <= 0 ...
  for (double v : {0.0, -10.0}) rows.push_back({"controller.fdo.theta_bound", bound, v, kPositive});
  for (double v : {1e200, 1e-200}) rows.push_back({"controller.fdo.theta_bound", bound, v, "M_theta^2"});
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.lyapunov_weight", weight, kPositive);
  for (double v : {0.0, -1.0}) rows.push_back({"controller.fdo.lyapunov_weight", weight, v, kPositive});
  rows.push_back({"controller.fdo.lyapunov_weight", weight, 1e308, "non-finite Lyapunov matrix P"});
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.membership_width", width, kPositive);
  for (double v : {0.0, -1.0}) rows.push_back({"controller.fdo.membership_width", width, v, kPositive});
  rows.push_back({"controller.fdo.membership_width", width, 1e-310, "1/width is finite"});
  add_non_finite<FdoTlcParams>(rows, "controller.fdo.membership_spacing", spacing, kPositive);
  for (double v : {0.0, -0.1}) rows.push_back({"controller.fdo.membership_spacing", spacing, v, kPositive});
  // Wider than 16 widths the basis' recurrence would divide 0 by 0.
  rows.push_back({"controller.fdo.membership_spacing", spacing, 16.5, "must be <= 16 membership_width = 16"});
  run_table<FdoTlcParams>(
      rows, FdoTlcParams{}, [](const FdoTlcParams& p) { p.validate("controller"); },
      [](const FdoTlcParams& p) { (void)trackline::FdoTlc(p); });
}

TEST(ValidationTable, FuzzyBasisRefusesWhatItsParamsRefuse) {
  using trackline::FuzzyParams;
  std::vector<BadValue<FuzzyParams>> rows;
  const auto width = [](FuzzyParams& p, double v) { p.membership_width = v; };
  const auto spacing = [](FuzzyParams& p, double v) { p.membership_spacing = v; };
  add_non_finite<FuzzyParams>(rows, "controller.fdo.membership_width", width, kPositive);
  rows.push_back({"controller.fdo.membership_width", width, 0.0, kPositive});
  add_non_finite<FuzzyParams>(rows, "controller.fdo.membership_spacing", spacing, kPositive);
  rows.push_back({"controller.fdo.membership_spacing", [](FuzzyParams& p, double v) { p.membership_width = 0.01; p.membership_spacing = v; },
                  0.17, "must be <= 16 membership_width"});
  run_table<FuzzyParams>(
      rows, FuzzyParams{}, [](const FuzzyParams& p) { p.validate(); },
      [](const FuzzyParams& p) { (void)trackline::FuzzyBasis(p); });
  // At the largest ratio the basis is finite everywhere, also between the centres.
  const trackline::FuzzyBasis basis(FuzzyParams{0.01, 16.0 * 0.01});
  for (double x = -0.5; x <= 0.5; x += 0.00125) {
    const auto b = basis(x, -x);
    double sum = 0.0;
    for (double v : b) {
      ASSERT_TRUE(std::isfinite(v)) << x;
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << x;
  }
}

TEST(ValidationTable, ControllerParamsTypeAndLyapunov) {
  ControllerParams p;
  p.type = static_cast<ControllerType>(9);
  expect_rejected_with([&] { p.validate("controller"); }, "controller.type", 9.0,
                       "must be tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid or alos-pid");
  // P of M19 is checked under every type (the FDO part is validated whatever the type).
  ControllerParams q;
  q.type = ControllerType::tlc;
  q.fdo.lyapunov_weight = 1e308;
  expect_rejected_with([&] { q.validate("controller"); }, "controller.fdo.lyapunov_weight", 1e308, "Lyapunov matrix P");
}

// ---- plant, path, rudder -------------------------------------------------------------------

TEST(ValidationTable, DisturbanceParamsEveryField) {
  using trackline::DisturbanceParams;
  DisturbanceParams valid;
  valid.constant = 0.05;
  valid.sine = {{0.2, 0.1, 0.0}, {0.3, 0.3, 1.0}};
  std::vector<BadValue<DisturbanceParams>> rows;
  add_non_finite<DisturbanceParams>(rows, "disturbance.constant", [](DisturbanceParams& p, double v) { p.constant = v; }, kFinite);
  for (int i : {0, 1}) {
    const std::string item = "disturbance.sine[" + std::to_string(i) + "].";
    const auto at = static_cast<std::size_t>(i);
    add_non_finite<DisturbanceParams>(rows, item + "amplitude", [at](DisturbanceParams& p, double v) { p.sine[at].amplitude = v; }, kFinite);
    const auto frequency = [at](DisturbanceParams& p, double v) { p.sine[at].frequency = v; };
    add_non_finite<DisturbanceParams>(rows, item + "frequency", frequency, kNonnegative);
    for (double v : {-0.1, -1e-300}) rows.push_back({item + "frequency", frequency, v, kNonnegative});
    add_non_finite<DisturbanceParams>(rows, item + "phase", [at](DisturbanceParams& p, double v) { p.sine[at].phase = v; }, kFinite);
  }
  run_table<DisturbanceParams>(
      rows, valid, [](const DisturbanceParams& p) { p.validate("disturbance"); },
      [](const DisturbanceParams& p) { (void)trackline::Disturbance(p, 0.01); });
}

TEST(ValidationTable, RudderLimitsEveryField) {
  using trackline::RudderLimits;
  std::vector<BadValue<RudderLimits>> rows;
  const std::string rule = "must be > 0 (or inf for no limit)";
  // The angle is at most pi/2 (rudder_angle_range), or inf for no limit.
  const std::string angle_rule = "must be finite and > 0 and <= π/2 rad or inf for no limit";
  // +inf is "no limit": only NaN, -inf, 0 and negatives are refused (and an angle beyond pi/2).
  for (double v : {kNaN, -kInf, 0.0, -0.61}) {
    rows.push_back({"rudder.max_angle", [](RudderLimits& p, double x) { p.max_angle = x; }, v, angle_rule});
    rows.push_back({"rudder.max_rate", [](RudderLimits& p, double x) { p.max_rate = x; }, v, rule});
  }
  for (double v : {std::nextafter(std::numbers::pi / 2.0, 4.0), 35.0, 1e300})
    rows.push_back({"rudder.max_angle", [](RudderLimits& p, double x) { p.max_angle = x; }, v, angle_rule});
  run_table<RudderLimits>(
      rows, RudderLimits{0.61, 0.17}, [](const RudderLimits& p) { trackline::validate_params(p, "rudder"); },
      [](const RudderLimits& p) { trackline::Validated<RudderLimits>(p, "rudder"); });
  EXPECT_NO_THROW(trackline::validate_params(RudderLimits{kInf, kInf}, "rudder"));
}

TEST(ValidationTable, StraightLinePathEveryField) {
  using trackline::StraightLinePath;
  std::vector<BadValue<StraightLinePath>> rows;
  add_non_finite<StraightLinePath>(rows, "path.x0", [](StraightLinePath& p, double v) { p.x0 = v; }, kFinite);
  add_non_finite<StraightLinePath>(rows, "path.y0", [](StraightLinePath& p, double v) { p.y0 = v; }, kFinite);
  add_non_finite<StraightLinePath>(rows, "path.course", [](StraightLinePath& p, double v) { p.course = v; }, kFinite);
  run_table<StraightLinePath>(
      rows, StraightLinePath{10.0, -20.0, 0.5}, [](const StraightLinePath& p) { p.validate("path"); },
      [](const StraightLinePath& p) { p.validate(); });
}

// ---- SimulationParams and the step bound --------------------------------------------------

TEST(ValidationTable, SimulationParamsEveryField) {
  const Scenario paper = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  const ControllerParams controller = paper.resolved_controller();
  const double bound = SimulationParams::max_step(paper.vessel, controller);
  std::vector<BadValue<SimulationParams>> rows;
  const auto duration = [](SimulationParams& p, double v) { p.duration = v; };
  const auto step = [](SimulationParams& p, double v) { p.step = v; };
  const auto band = [](SimulationParams& p, double v) { p.converged_cross_track = v; };
  add_non_finite<SimulationParams>(rows, "simulation.duration", duration, kNonnegative);
  for (double v : {-1.0, -0.01}) rows.push_back({"simulation.duration", duration, v, kNonnegative});  // negative duration
  rows.push_back({"simulation.duration", duration, 520.005, "must be a whole number of simulation.step = 0.01 s"});
  rows.push_back({"simulation.duration", [](SimulationParams& p, double v) { p.duration = v; p.step = 1e-6; }, 2e6,
                  "gives more than 1e12 steps"});
  add_non_finite<SimulationParams>(rows, "simulation.step", step, kPositive);
  for (double v : {0.0, -0.01}) rows.push_back({"simulation.step", step, v, kPositive});
  // Above the bound, by the smallest margin and by a lot; the message names the mode.
  for (double v : {std::nextafter(bound, kInf), 1.01 * bound, 0.25, 0.5})
    rows.push_back({"simulation.step", [](SimulationParams& p, double x) { p.step = x; p.duration = 0.0; }, v,
                    "must be <= 0.08537 s (RK4 stability bound |lambda| h <= 2.873 for the FDO adaptive loop"});
  add_non_finite<SimulationParams>(rows, "simulation.converged_cross_track", band, kPositive);
  for (double v : {0.0, -1.0}) rows.push_back({"simulation.converged_cross_track", band, v, kPositive});
  run_table<SimulationParams>(
      rows, paper.simulation, [&](const SimulationParams& p) { p.validate(paper.vessel, controller, "simulation"); },
      [&](const SimulationParams& p) { p.validate(paper.vessel, controller); });
  // The bound itself is accepted.
  SimulationParams at_bound;
  at_bound.step = bound;
  at_bound.duration = 0.0;
  EXPECT_NO_THROW(at_bound.validate(paper.vessel, controller));
}

TEST(StepBound, Rk4StabilityRadius) {
  // The real root of R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 = 1 on the negative axis.
  EXPECT_NEAR(trackline::rk4_stability_radius(std::numbers::pi), 2.785293563405282, 1e-12);
  // On the imaginary axis |R(iy)|^2 = 1 - y^6/72 + y^8/576: y = sqrt(8).
  EXPECT_NEAR(trackline::rk4_stability_radius(std::numbers::pi / 2.0), std::sqrt(8.0), 1e-12);
  // Every direction of the left half-plane: between the smallest radius (2.6156 at 122.8 deg)
  // and the largest (2.9601 near 98 deg), with |R| <= 1 on the ray up to it and > 1 just past.
  const auto amplification = [](double rho, double angle) {
    const std::complex<double> z = std::polar(rho, angle);
    return std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0);
  };
  double smallest = 10.0;
  for (int i = 0; i <= 90; ++i) {
    const double angle = std::numbers::pi / 2.0 + std::numbers::pi / 2.0 * i / 90.0;
    const double radius = trackline::rk4_stability_radius(angle);
    smallest = std::min(smallest, radius);
    EXPECT_GT(radius, 2.6155) << angle;
    EXPECT_LT(radius, 2.9602) << angle;
    for (int j = 1; j <= 100; ++j) EXPECT_LE(amplification(radius * (1.0 - 1e-9) * j / 100.0, angle), 1.0) << angle;
    EXPECT_GT(amplification(radius * (1.0 + 1e-9), angle), 1.0) << angle;
  }
  EXPECT_LT(smallest, 2.6157);
}

TEST(StepBound, NamesTheModeThatSetsIt) {
  constexpr double real_axis = 2.785293563405282;
  struct Row {
    ControllerType type;
    std::function<void(Scenario&)> change;
    std::string mode;
    double expected;  // max_step [s]
  };
  const std::vector<Row> rows = {
      // The paper's TLC: the PD-eigenvalues omega_n = 3 at zeta = 0.7 (134.4 deg, radius 2.698),
      // not the vessel's 1/T (0.9247 s).
      {ControllerType::tlc, [](Scenario&) {}, "the TLC stabiliser's PD-eigenvalues", 0.89931920},
      // omega_n = 2 (the printed NDO-TLC): the vessel's own pole 1/T is then the fastest.
      {ControllerType::ndo_tlc, [](Scenario& s) { s.controller.tlc.omega_n = 2.0; },
       "the vessel's open-loop yaw pole", real_axis * 0.332},
      {ControllerType::ndo_tlc, [](Scenario& s) { s.controller.ndo.gain = 50.0; }, "the NDO pole c", real_axis / 50.0},
      // zeta >= 1: the faster real root omega_n (zeta + sqrt(zeta^2 - 1)) = 20 rad/s.
      {ControllerType::tlc,
       [](Scenario& s) {
         s.controller.tlc.zeta = 1.25;
         s.controller.tlc.omega_n = 10.0;
       },
       "the TLC stabiliser's PD-eigenvalues", real_axis / 20.0},
      {ControllerType::tlc, [](Scenario& s) { s.controller.tlc.sold.time_constant = 0.01; }, "the SOLD's double pole",
       real_axis * 0.01},
      {ControllerType::tlc, [](Scenario& s) { s.controller.tlc.k = 10.0; }, "the path mode k U_n",
       real_axis / 50.0},
      {ControllerType::fdo_tlc, [](Scenario& s) { s.controller.fdo.epsilon = 100.0; }, "the FDO observer pole epsilon",
       real_axis / 100.0},
      // The paper's FDO-TLC: sqrt(beta (1 + P22)) = sqrt(1000 x 1.1323) = 33.65 1/s.
      {ControllerType::fdo_tlc, [](Scenario&) {}, "the FDO adaptive loop", 0.0853788},
      {ControllerType::tlc, [](Scenario& s) { s.vessel.of<trackline::Nomoto>().T = 0.01; }, "the vessel's open-loop yaw pole", real_axis * 0.01},
  };
  for (const Row& row : rows) {
    Scenario sc = trackline::paper::case_scenario(1, row.type);
    row.change(sc);
    SCOPED_TRACE(row.mode);
    const trackline::StepBound bound = SimulationParams::stability_bound(sc.vessel, sc.resolved_controller());
    EXPECT_NE(std::string(bound.mode).find(row.mode), std::string::npos) << bound.mode;
    EXPECT_TRUE(trackline::test::near_relative(bound.max_step, row.expected, 1e-6));
    EXPECT_TRUE(trackline::test::near_relative(bound.max_step, bound.radius / bound.pole_magnitude, 1e-15));
    // Scenario::validate uses it, and says which mode.
    sc.simulation.duration = 0.0;
    sc.output.interval = 0.0;
    sc.simulation.step = bound.max_step;
    EXPECT_NO_THROW(sc.validate());
    sc.simulation.step = bound.max_step * 1.001;
    expect_rejected_with([&] { sc.validate(); }, "simulation.step", sc.simulation.step, row.mode);
  }
  // The paper's scenarios (step 0.01 s) are all valid, the step far below every bound.
  for (ControllerType c : trackline::paper::table2_controllers)
    for (int k = 1; k <= 3; ++k)
      for (auto set : {trackline::paper::ParameterSet::reproduction, trackline::paper::ParameterSet::printed}) {
        const Scenario sc = trackline::paper::case_scenario(k, c, set);
        EXPECT_NO_THROW(sc.validate());
        EXPECT_GT(SimulationParams::max_step(sc.vessel, sc.resolved_controller()), 8.0 * sc.simulation.step);
      }
  // The vessel-only bound is 2.785 T.
  EXPECT_NEAR(trackline::VesselParams{}.step_bound().max_step, real_axis * 0.332, 1e-15);
}

/// Runs `sc` with step h (duration rounded to whole steps) without Scenario::validate.
template <class C>
trackline::RunResult run_with_step(Scenario sc, double h, double duration) {
  sc.simulation.step = h;
  sc.simulation.duration = static_cast<double>(std::llround(duration / h)) * h;
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  const C controller = trackline::make_controller_of<C>(sc.resolved_controller());
  return trackline::simulate(plant, controller, sc.initial, sc.simulation);
}

// The bound is where the closed loop really goes unstable when the mode that sets it is
// linear (model.md section 5.1 lists these figures): just below it the run converges with
// its ITAE almost unchanged, a few per cent above it the run ends non_finite.
TEST(StepBound, IsWhereTheClosedLoopDiverges) {
  const trackline::test::InvariantChecksOff deliberately_non_finite;
  {
    const Scenario sc = trackline::paper::case_scenario(1, ControllerType::tlc);
    const double bound = SimulationParams::max_step(sc.vessel, sc.resolved_controller());  // 0.8993 s
    const trackline::RunResult fine = run_with_step<trackline::Tlc>(sc, 0.99 * bound, 520.0);
    EXPECT_EQ(fine.status, trackline::RunStatus::converged);
    EXPECT_TRUE(trackline::test::near_relative(fine.metrics.itae_we, 16.82, 0.01)) << fine.metrics.itae_we;
    EXPECT_EQ(run_with_step<trackline::Tlc>(sc, 1.05 * bound, 520.0).status, trackline::RunStatus::non_finite);
  }
  {
    Scenario sc = trackline::paper::case_scenario(1, ControllerType::tlc);
    sc.controller.tlc.omega_n = 30.0;  // bound 0.08993 s
    const double bound = SimulationParams::max_step(sc.vessel, sc.resolved_controller());
    EXPECT_NE(run_with_step<trackline::Tlc>(sc, 0.99 * bound, 200.0).status, trackline::RunStatus::non_finite);
    EXPECT_EQ(run_with_step<trackline::Tlc>(sc, 1.05 * bound, 200.0).status, trackline::RunStatus::non_finite);
  }
  {
    Scenario sc = trackline::paper::case_scenario(3, ControllerType::ndo_tlc);
    sc.controller.ndo.gain = 50.0;  // bound 2.785/50 = 0.0557 s
    const double bound = SimulationParams::max_step(sc.vessel, sc.resolved_controller());
    EXPECT_NE(run_with_step<trackline::NdoTlc>(sc, 0.99 * bound, 200.0).status, trackline::RunStatus::non_finite);
    EXPECT_EQ(run_with_step<trackline::NdoTlc>(sc, 1.02 * bound, 200.0).status, trackline::RunStatus::non_finite);
  }
  {
    // FDO-TLC's bound takes the basis' worst case |vartheta| = 1; at rest |vartheta|^2 is
    // 0.0205 (paper memberships), so the paper's run stays stable well above it.
    const Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
    const double bound = SimulationParams::max_step(sc.vessel, sc.resolved_controller());  // 0.0854 s
    const trackline::RunResult fine = run_with_step<trackline::FdoTlc>(sc, bound, 520.0);
    EXPECT_EQ(fine.status, trackline::RunStatus::converged);
    EXPECT_TRUE(trackline::test::near_relative(fine.metrics.itae_we, 85.33, 0.01)) << fine.metrics.itae_we;
  }
}

// ---- Scenario: the key paths ------------------------------------------------------------

TEST(ValidationTable, ScenarioNamesEveryKeyPath) {
  std::vector<BadValue<Scenario>> rows;
  const auto add = [&rows](const std::string& key, std::function<void(Scenario&, double)> set, double value,
                           const std::string& rule) { rows.push_back({key, std::move(set), value, rule}); };
  add("vessel.K", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().K = v; }, 0.0, kNonzero);
  add("vessel.T", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().T = v; }, -1.0, "course-unstable");
  add("vessel.T", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().T = v; }, kNaN, kYawTimeConstant);
  add("vessel.alpha", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().alpha = v; }, -0.1, "escapes to infinity in finite time");
  add("vessel.speed", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().speed = v; }, -kInf, kVesselSpeed);
  add("initial.x", [](Scenario& s, double v) { s.initial.x = v; }, kNaN, kFinite);
  add("initial.y", [](Scenario& s, double v) { s.initial.y = v; }, kInf, kFinite);
  add("initial.psi", [](Scenario& s, double v) { s.initial.psi = v; }, -kInf, kFinite);
  add("initial.r", [](Scenario& s, double v) { s.initial.r = v; }, kNaN, kFinite);
  add("disturbance.constant", [](Scenario& s, double v) { s.disturbance.constant = v; }, kInf, kFinite);
  add("disturbance.sine[1].amplitude", [](Scenario& s, double v) { s.disturbance.sine[1].amplitude = v; }, kNaN, kFinite);
  add("disturbance.sine[1].frequency", [](Scenario& s, double v) { s.disturbance.sine[1].frequency = v; }, -0.3, kNonnegative);
  add("disturbance.sine[0].phase", [](Scenario& s, double v) { s.disturbance.sine[0].phase = v; }, -kInf, kFinite);
  add("path.x0", [](Scenario& s, double v) { s.path.of<trackline::StraightLine>().x0 = v; }, kNaN, kFinite);
  add("path.y0", [](Scenario& s, double v) { s.path.of<trackline::StraightLine>().y0 = v; }, kInf, kFinite);
  add("path.course", [](Scenario& s, double v) { s.path.of<trackline::StraightLine>().course = v; }, kNaN, kFinite);
  add(
      "rudder.max_angle", [](Scenario& s, double v) { s.rudder.max_angle = v; }, 0.0,
      "must be finite and > 0 and <= π/2");
  add("rudder.max_rate", [](Scenario& s, double v) { s.rudder.max_rate = v; }, kNaN, "must be > 0");
  add(
      "controller.type",
      [](Scenario& s, double v) { s.controller.type = static_cast<ControllerType>(static_cast<int>(v)); }, 9.0,
      "must be tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid or alos-pid");
  // An explicit design model (controller_model_from_vessel = false) and the vessel's.
  add("controller.model.T", [](Scenario& s, double v) { s.controller_model_from_vessel = false; s.controller.tlc.model.T = v; },
      0.0, kYawTimeConstant);
  add("controller.k", [](Scenario& s, double v) { s.controller.tlc.k = v; }, -0.005, kPositive);
  add("controller.zeta", [](Scenario& s, double v) { s.controller.tlc.zeta = v; }, 0.0, kPositive);
  add("controller.omega_n", [](Scenario& s, double v) { s.controller.tlc.omega_n = v; }, kInf, kPositive);
  add("controller.sold_time_constant", [](Scenario& s, double v) { s.controller.tlc.sold.time_constant = v; }, -1.0, kPositive);
  add("controller.command_we", [](Scenario& s, double v) { s.controller.tlc.command_we = v; }, kNaN, kFinite);
  add("controller.ndo.gain", [](Scenario& s, double v) { s.controller.ndo.gain = v; }, 0.0, kPositive);
  add("controller.fdo.epsilon", [](Scenario& s, double v) { s.controller.fdo.epsilon = v; }, -1.0, kPositive);
  add("controller.fdo.beta", [](Scenario& s, double v) { s.controller.fdo.beta = v; }, kInf, kFdoBeta);
  add("controller.fdo.theta_bound", [](Scenario& s, double v) { s.controller.fdo.theta_bound = v; }, 0.0, kPositive);
  add("controller.fdo.theta_bound", [](Scenario& s, double v) { s.controller.fdo.theta_bound = v; }, -kInf, kPositive);
  add("controller.fdo.lyapunov_weight", [](Scenario& s, double v) { s.controller.fdo.lyapunov_weight = v; }, kNaN, kPositive);
  add("controller.fdo.membership_width", [](Scenario& s, double v) { s.controller.fdo.fuzzy.membership_width = v; }, 0.0, kPositive);
  add("controller.fdo.membership_spacing", [](Scenario& s, double v) { s.controller.fdo.fuzzy.membership_spacing = v; }, 20.0,
      "must be <= 16 membership_width");
  add("simulation.duration", [](Scenario& s, double v) { s.simulation.duration = v; }, -520.0, kNonnegative);
  add("simulation.step", [](Scenario& s, double v) { s.simulation.step = v; }, 0.0, kPositive);
  add("simulation.step", [](Scenario& s, double v) { s.simulation.step = v; s.simulation.duration = 0.0; }, 0.1,
      "RK4 stability bound");
  // A fast vessel tightens the bound below the default step.
  add("simulation.step", [](Scenario& s, double v) { s.vessel.of<trackline::Nomoto>().T = 0.003; s.simulation.step = v; }, 0.01,
      "the vessel's open-loop yaw pole 1/T (vessel.T)");
  add("simulation.converged_cross_track", [](Scenario& s, double v) { s.simulation.converged_cross_track = v; }, kNaN, kPositive);
  add("output.interval", [](Scenario& s, double v) { s.output.interval = v; }, -0.1, kNonnegative);
  add("output.interval", [](Scenario& s, double v) { s.output.interval = v; }, kInf, kNonnegative);
  add("output.interval", [](Scenario& s, double v) { s.output.interval = v; }, 0.015, "whole multiple (>= 1) of simulation.step");
  run_table<Scenario>(
      rows, trackline::paper::case_scenario(3, ControllerType::fdo_tlc), [](const Scenario& s) { s.validate(); },
      [](const Scenario& s) { (void)trackline::simulate(s); });
}

// ---- Property: everything inside the documented ranges is accepted ------------------------

/// A scenario with every field drawn inside its documented range (model.md section 5.2):
/// log-uniform over [1e-6, 1e6] for positive scale parameters (wide, and far from overflow),
/// uniform for signed values, and the step inside the bound of the drawn parameters.
Scenario random_valid_scenario(std::mt19937_64& rng) {
  using trackline::test::log_uniform;
  using trackline::test::uniform;
  const auto coin = [&rng] { return std::bernoulli_distribution(0.5)(rng); };
  const auto scale = [&rng] { return trackline::test::log_uniform(rng, 1e-6, 1e6); };
  const auto nomoto = [&] {
    trackline::NomotoParams p;
    // T <= 1e4 s, 1e-6 <= |K/T| <= 1e6 1/s^2 and alpha <= 1e4 s^2 (NomotoParams::validate, issue 12).
    p.T = trackline::test::log_uniform(rng, 1e-6, trackline::max_yaw_time_constant);
    p.K = (coin() ? 1.0 : -1.0) * p.T * scale();
    p.alpha = coin() ? 0.0 : trackline::test::log_uniform(rng, 1e-6, trackline::max_norrbin_coefficient);
    p.speed = trackline::test::log_uniform(rng, trackline::min_vessel_speed, 1e6);  // >= 1 mm/s (issue 21)
    return p;
  };
  Scenario s;
  s.name = "random";
  s.vessel.of<trackline::Nomoto>() = nomoto();
  // Angles within a full turn (signed_angle_range).
  const double turn = 2.0 * std::numbers::pi;
  s.initial = {uniform(rng, -1e6, 1e6), uniform(rng, -1e6, 1e6), uniform(rng, -turn, turn), uniform(rng, -1e3, 1e3)};
  s.disturbance.constant = uniform(rng, -1e6, 1e6);
  const int sines = std::uniform_int_distribution<int>(0, 4)(rng);
  for (int i = 0; i < sines; ++i)
    s.disturbance.sine.push_back({uniform(rng, -1e6, 1e6), coin() ? 0.0 : scale(), uniform(rng, -turn, turn)});
  s.path.of<trackline::StraightLine>() = {uniform(rng, -1e6, 1e6), uniform(rng, -1e6, 1e6), uniform(rng, -turn, turn)};
  s.rudder = {coin() ? kInf : std::min(scale(), std::numbers::pi / 2.0), coin() ? kInf : scale()};
  const auto& types = trackline::all_controller_types;  // every registered controller
  s.controller.type = types[std::uniform_int_distribution<std::size_t>(0, types.size() - 1)(rng)];
  s.controller_model_from_vessel = coin();
  s.controller.tlc.model = nomoto();
  s.controller.tlc.k = scale();
  s.controller.tlc.zeta = log_uniform(rng, 1e-3, 1e3);
  s.controller.tlc.omega_n = scale();
  s.controller.tlc.sold.time_constant = scale();
  s.controller.tlc.command_we = uniform(rng, -turn, turn);
  s.controller.tlc.sold_start = coin() ? trackline::SoldStart::output : trackline::SoldStart::command;
  s.controller.ndo.gain = scale();
  s.controller.fdo.epsilon = scale();
  s.controller.fdo.beta = trackline::test::log_uniform(rng, trackline::min_fdo_beta, 1e6);  // beta >= 1e-3
  s.controller.fdo.theta_bound = scale();
  s.controller.fdo.lyapunov_weight = scale();
  s.controller.fdo.fuzzy.membership_width = scale();
  s.controller.fdo.fuzzy.membership_spacing =
      s.controller.fdo.fuzzy.membership_width * std::min(log_uniform(rng, 1e-6, 16.0), 16.0);
  s.controller.los.lookahead = scale();
  s.controller.los.integral_gain = scale();
  s.controller.reference.omega = scale();
  s.controller.reference.zeta = log_uniform(rng, 1e-3, 1e3);
  s.controller.reference.max_rate = coin() ? 0.0 : scale();
  // The PID loop must be Hurwitz: resolved T_i > 1/(2 zeta omega_n), T_i = 10/omega_n for 0.
  const double routh = 1.0 / (2.0 * s.controller.tlc.zeta * s.controller.tlc.omega_n);
  s.controller.pid.integral_time = coin() && s.controller.tlc.zeta > 0.05 ? 0.0 : routh * log_uniform(rng, 1.001, 1e6);
  // The step anywhere (log-uniformly) in (1e-6, 1] of its bound; a whole number of steps.
  const double bound = SimulationParams::max_step(s.vessel, s.resolved_controller());
  s.simulation.step = bound * std::min(log_uniform(rng, 1e-6, 1.0), 1.0);
  s.simulation.duration = static_cast<double>(std::uniform_int_distribution<int>(0, 1000000)(rng)) * s.simulation.step;
  s.simulation.converged_cross_track = scale();
  s.output.interval = static_cast<double>(std::uniform_int_distribution<int>(0, 100)(rng)) * s.simulation.step;
  // The coordinates within U h 2^32 of the origin (Scenario::validate, issue 21): the drawn
  // +-1e6 m scaled into that reach when the step's increment is smaller.
  const double reach = s.vessel.of<trackline::Nomoto>().speed * s.simulation.step *
                       std::ldexp(0.999, 52 - trackline::min_step_increment_ulps_log2);
  if (reach < 1e6)
    for (double* c : {&s.initial.x, &s.initial.y, &s.path.of<trackline::StraightLine>().x0, &s.path.of<trackline::StraightLine>().y0}) *c *= reach / 1e6;
  // A sine's omega h < pi (Scenario::validate_resolution): drawn in (0, 1) of that limit.
  for (auto& sine : s.disturbance.sine)
    if (!(sine.frequency * s.simulation.step < trackline::max_resolved_phase_per_step))
      sine.frequency = trackline::max_resolved_phase_per_step / s.simulation.step * uniform(rng, 0.0, 0.999);
  return s;
}

TEST(ValidationProperty, EveryValueInsideTheDocumentedRangesIsAccepted) {
  SCOPED_TRACE(trackline::test::seed_note());
  std::mt19937_64 rng = trackline::test::engine(0x7a11da7e);
  const int n = trackline::test::cases() * 250;
  for (int i = 0; i < n; ++i) {
    const Scenario s = random_valid_scenario(rng);
    SCOPED_TRACE("case " + std::to_string(i));
    try {
      s.validate();
    } catch (const ParameterError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    // Every struct's own validate and every constructor that validates accepts it too.
    const ControllerParams controller = s.resolved_controller();
    EXPECT_NO_THROW(s.vessel.validate("vessel"));
    EXPECT_NO_THROW(controller.validate("controller"));
    EXPECT_NO_THROW(s.simulation.validate(s.vessel, controller));
    EXPECT_NO_THROW((void)trackline::Nomoto(s.vessel.of<trackline::Nomoto>()));
    EXPECT_NO_THROW((void)trackline::Disturbance(s.disturbance, s.simulation.step));
    EXPECT_NO_THROW((void)trackline::test::line_plant(s));
    EXPECT_NO_THROW((void)trackline::Sold(controller.tlc.sold));
    EXPECT_NO_THROW((void)trackline::FuzzyBasis(controller.fdo.fuzzy));
    EXPECT_NO_THROW((void)trackline::Tlc(controller.tlc));
    EXPECT_NO_THROW((void)trackline::NdoTlc(trackline::NdoTlcParams{controller.tlc, controller.ndo}));
    EXPECT_NO_THROW((void)trackline::FdoTlc(trackline::FdoTlcParams{controller.tlc, controller.fdo}));
    EXPECT_NO_THROW((void)trackline::make_controller(controller));
    // The derived quantities the controllers divide by are finite.
    const trackline::FdoTlc fdo(trackline::FdoTlcParams{controller.tlc, controller.fdo});
    EXPECT_TRUE(std::isfinite(fdo.law().inverse_rudder_effectiveness()));
    EXPECT_TRUE(std::isfinite(fdo.law().tau1()) && fdo.law().tau1() > 0.0);
    for (const auto& row : fdo.lyapunov_matrix())
      for (double v : row) EXPECT_TRUE(std::isfinite(v));
    const auto basis = trackline::FuzzyBasis(controller.fdo.fuzzy)(trackline::test::uniform(rng, -10.0, 10.0), trackline::test::uniform(rng, -10.0, 10.0));
    for (double v : basis) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace test_validation
