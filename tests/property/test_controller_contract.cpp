// One contract for every controller (Tlc, NdoTlc, FdoTlc): the concepts, noexcept update,
// reset() reproducibility bit for bit, independent copies, finite outputs, and convergence
// of the full closed loop from seeded random initial conditions.
//
// Seed and size: TRACKLINE_TEST_SEED and TRACKLINE_TEST_CASES (environment, or the CMake
// cache variables of the same names for the defaults), e.g.
//   TRACKLINE_TEST_SEED=99 TRACKLINE_TEST_CASES=50 ctest --test-dir build-core -R Contract
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "support/line_plant.hpp"
#include "support/registered_controllers.hpp"
#include "support/sampled_loop.hpp"
#include "support/test_support.hpp"
#include "trackline/control/controller.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_controller_contract {

using trackline::ControlOutput;
using trackline::Measurement;

// Compile-time part of the contract, for every registered controller.
template <class C>
constexpr bool compile_time_contract() {
  using Sampled = trackline::Sampled<C>;
  static_assert(trackline::ContinuousController<C>);
  static_assert(trackline::RegisteredController<C>);
  static_assert(trackline::SampledController<Sampled>);
  static_assert(noexcept(std::declval<Sampled&>().update(std::declval<const Measurement&>(), 0.01)));
  static_assert(noexcept(std::declval<Sampled&>().reset()));
  static_assert(std::is_nothrow_copy_constructible_v<Sampled> && std::is_nothrow_copy_assignable_v<Sampled>);
  static_assert(std::is_nothrow_copy_constructible_v<C> && std::is_nothrow_copy_assignable_v<C>);
  return true;
}
static_assert([]<class... C>(trackline::ControllerList<C...>*) { return (compile_time_contract<C>() && ...); }(
    static_cast<trackline::Controllers*>(nullptr)));

bool same_bits(const ControlOutput& a, const ControlOutput& b) {
  return a.rudder == b.rudder && a.output_we == b.output_we && a.nominal_we == b.nominal_we &&
         a.disturbance_estimate == b.disturbance_estimate;
}

bool finite(const ControlOutput& o) {
  return std::isfinite(o.rudder) && std::isfinite(o.output_we) && std::isfinite(o.nominal_we) &&
         std::isfinite(o.disturbance_estimate);
}

template <class C>
class ControllerContract : public ::testing::Test {
 protected:
  static constexpr trackline::ControllerType type = trackline::controller_type_of<C>;
  /// The paper's case with this controller, run for T_c: the paper's 520 s, longer for a
  /// controller whose slowest mode is slower than the path pole (convergence_duration).
  static trackline::Scenario scenario(int paper_case) {
    trackline::Scenario s = trackline::paper::case_scenario(paper_case, type);
    s.simulation.duration = trackline::test::convergence_duration(type, s.controller, s.simulation.duration);
    return s;
  }
  /// The controller in its sampled (real-time) mode.
  static trackline::Sampled<C> make(int paper_case = 3) {
    return trackline::Sampled<C>(trackline::make_controller_of<C>(scenario(paper_case).controller));
  }

  // A realistic measurement sequence: what the vessel measures in a sampled run of case 3.
  static std::vector<Measurement> measurements(std::int64_t steps) {
    trackline::Sampled<C> c = make();
    std::vector<Measurement> seq;
    const trackline::Scenario sc = scenario(3);
    trackline::test::run_sampled(c, trackline::test::line_plant(sc), sc.initial, 0.01, steps,
                                 [&](std::int64_t, const Measurement& m, const ControlOutput&, const auto&) { seq.push_back(m); });
    return seq;
  }
};

// Every registered controller (control/controller.hpp), so a new one joins the contract.
using ControllerTypes = trackline::test::RegisteredControllers;
TYPED_TEST_SUITE(ControllerContract, ControllerTypes);

TYPED_TEST(ControllerContract, ResetReproducesOutputsBitForBit) {
  const std::vector<Measurement> seq = TestFixture::measurements(3000);
  auto c = TestFixture::make();
  std::vector<ControlOutput> first;
  for (const Measurement& m : seq) first.push_back(c.update(m, 0.01));
  c.reset();
  auto fresh = TestFixture::make();
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const ControlOutput again = c.update(seq[i], 0.01);
    ASSERT_TRUE(same_bits(again, first[i])) << "after reset(), step " << i;
    ASSERT_TRUE(same_bits(fresh.update(seq[i], 0.01), first[i])) << "fresh controller, step " << i;
    ASSERT_TRUE(finite(again)) << "step " << i;
  }
  EXPECT_EQ(c.state(), fresh.state());
}

// reset() must not keep the latched start: after reset the first measurement is latched again
// (s1 = w_e of that measurement, so e1 = 0 and nominal w̄_e = w_e at the first output).
TYPED_TEST(ControllerContract, ResetRelatchesOnTheNextMeasurement) {
  auto c = TestFixture::make();
  (void)c.update(Measurement{300.0, 0.0, 0.0}, 0.01);
  (void)c.update(Measurement{299.0, 0.01, 0.01}, 0.01);
  c.reset();
  const Measurement m{-120.0, 0.4, -0.05};
  const ControlOutput o = c.update(m, 0.01);
  EXPECT_EQ(o.nominal_we, o.output_we);
  auto fresh = TestFixture::make();
  EXPECT_TRUE(same_bits(o, fresh.update(m, 0.01)));
}

TYPED_TEST(ControllerContract, CopiesAreIndependent) {
  const std::vector<Measurement> seq = TestFixture::measurements(1500);
  const std::size_t split = 1000;
  // Reference: one controller through the whole sequence.
  auto reference = TestFixture::make();
  std::vector<ControlOutput> expected;
  for (const Measurement& m : seq) expected.push_back(reference.update(m, 0.01));

  auto original = TestFixture::make();
  for (std::size_t i = 0; i < split; ++i) (void)original.update(seq[i], 0.01);
  auto copy = original;  // copy mid-run
  // Drive the copy somewhere else entirely, and reset it.
  for (int i = 0; i < 700; ++i) (void)copy.update(Measurement{-50.0 + i, 0.3, 0.02}, 0.02);
  copy.reset();
  (void)copy.update(Measurement{1.0, 2.0, 3.0}, 0.05);
  for (std::size_t i = split; i < seq.size(); ++i)
    ASSERT_TRUE(same_bits(original.update(seq[i], 0.01), expected[i])) << "the copy disturbed the original at step " << i;
  // And the other way: a copy continues exactly as the original would.
  auto twin = TestFixture::make();
  for (std::size_t i = 0; i < split; ++i) (void)twin.update(seq[i], 0.01);
  auto twin_copy = twin;
  for (std::size_t i = split; i < seq.size(); ++i) ASSERT_TRUE(same_bits(twin_copy.update(seq[i], 0.01), expected[i]));
}

struct RunSummary {
  trackline::RunResult result;
  double end_we = 0.0;       ///< w_e(T_c) [rad], signed, T_c the run's duration
  double end_y = 0.0;        ///< y(T_c) [m], signed
  double tail_max_we = 0.0;  ///< max |w_e| over the last 10 % [rad]
  bool all_finite = true;
};

template <class C>
RunSummary run_from(const trackline::Scenario& sc) {
  const C c = trackline::make_controller_of<C>(sc.controller);
  RunSummary out;
  const double tail_start = 0.9 * sc.simulation.duration;
  out.result = trackline::simulate(
      trackline::test::line_plant(sc), c, sc.initial, sc.simulation,
      [&](const trackline::Sample& s) {
        out.all_finite = out.all_finite && finite(s.control) && std::isfinite(s.rudder);
        if (s.time >= tail_start) out.tail_max_we = std::max(out.tail_max_we, std::abs(s.control.output_we));
        out.end_we = s.control.output_we;
        out.end_y = s.measurement.cross_track;
      },
      1);
  return out;
}

// Seeded random starts, y0 in +-500 m, psi0 in +-1 rad, r0 in +-0.2 rad/s, full closed loop
// through trackline::simulate over T_c (the fixture's scenario: the paper's 520 s, longer for
// a controller with a slower mode); every recorded output finite.
//
// Case 1 (no disturbance): converged, |y(T_c)| < 0.05 m and |w_e(T_c)| < 1e-6 rad. The slow
// mode is the path pole -k U: e^{-0.025 * 520} = 2.3e-6 of a 500 m offset is 1.1e-3 m.
//
// Case 3 (0.2 sin 0.1t + 0.3 sin 0.3t) never lets the state settle to 0: "converged" means
// the run ends on the forced response, the same one whatever the start. Checked against a
// run from the paper's start: w_e(T_c) within 1 % of the forced amplitude (tail max |w_e|),
// y(T_c) within 0.05 m (the path mode again). TLC has no disturbance rejection and its forced
// |y| reaches about 1.6 m, outside the runner's 1 m band (its Table 2 ITAE is 3251 against
// 86 for FDO-TLC), so the band and a 0.02 rad bound on the tail |w_e| are required only of the
// observer-based controllers.
TYPED_TEST(ControllerContract, ConvergesFromSeededRandomStarts) {
  SCOPED_TRACE(trackline::test::seed_note());
  constexpr bool rejects_disturbance = TypeParam::estimates_disturbance;
  const RunSummary forced = run_from<TypeParam>(TestFixture::scenario(3));
  std::printf("%s case 3 forced response: tail max |w_e| = %.3g rad, tail max |y| = %.3g m\n",
              std::string(trackline::display_name(TestFixture::type)).c_str(), forced.tail_max_we,
              forced.result.metrics.tail_max_abs_y);
  if (rejects_disturbance) {
    EXPECT_EQ(forced.result.status, trackline::RunStatus::converged);
    EXPECT_LT(forced.tail_max_we, 0.02);
  }
  auto rng = trackline::test::engine(100 + static_cast<std::uint64_t>(TestFixture::type.index()));
  std::uniform_real_distribution<double> y0(-500.0, 500.0), psi0(-1.0, 1.0), r0(-0.2, 0.2);
  double worst_we_1 = 0.0, worst_y_1 = 0.0, worst_dwe_3 = 0.0, worst_dy_3 = 0.0;
  for (int n = 0; n < trackline::test::cases(); ++n) {
    const trackline::VesselState start{0.0, y0(rng), psi0(rng), r0(rng)};
    SCOPED_TRACE(::testing::Message() << "y0 = " << start.y << ", psi0 = " << start.psi << ", r0 = " << start.r);
    trackline::Scenario sc1 = TestFixture::scenario(1);
    sc1.initial = start;
    const RunSummary a = run_from<TypeParam>(sc1);
    EXPECT_TRUE(a.all_finite);
    ASSERT_NE(a.result.status, trackline::RunStatus::non_finite) << "case 1, at step " << a.result.failed_step;
    EXPECT_EQ(a.result.status, trackline::RunStatus::converged) << "case 1";
    EXPECT_LT(std::abs(a.end_y), 0.05) << "case 1";
    EXPECT_LT(std::abs(a.end_we), 1e-6) << "case 1";
    worst_we_1 = std::max(worst_we_1, std::abs(a.end_we));
    worst_y_1 = std::max(worst_y_1, std::abs(a.end_y));

    trackline::Scenario sc3 = TestFixture::scenario(3);
    sc3.initial = start;
    const RunSummary b = run_from<TypeParam>(sc3);
    EXPECT_TRUE(b.all_finite);
    ASSERT_NE(b.result.status, trackline::RunStatus::non_finite) << "case 3, at step " << b.result.failed_step;
    EXPECT_LT(std::abs(b.end_we - forced.end_we), 1e-2 * forced.tail_max_we) << "case 3";
    EXPECT_LT(std::abs(b.end_y - forced.end_y), 0.05) << "case 3";
    if (rejects_disturbance) {
      EXPECT_EQ(b.result.status, trackline::RunStatus::converged) << "case 3";
      EXPECT_LT(b.tail_max_we, 0.02) << "case 3";
    }
    worst_dwe_3 = std::max(worst_dwe_3, std::abs(b.end_we - forced.end_we));
    worst_dy_3 = std::max(worst_dy_3, std::abs(b.end_y - forced.end_y));
  }
  std::printf(
      "%s over %d starts: case 1 max |y(T_c)| = %.3g m, max |w_e(T_c)| = %.3g rad; case 3 max distance to the "
      "forced response: w_e %.3g rad, y %.3g m\n",
      std::string(trackline::display_name(TestFixture::type)).c_str(), trackline::test::cases(), worst_y_1, worst_we_1,
      worst_dwe_3, worst_dy_3);
}

}  // namespace test_controller_contract
