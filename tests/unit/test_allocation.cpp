// The per-step path allocates nothing after setup (STYLE.md "Validate once, then run without
// checks"): the binary's allocation counter (allocation_counter.hpp) read around
// trackline::simulate (with a plant built beforehand) and around the sampled update() of
// every controller.
#include <gtest/gtest.h>

#include <cmath>

#include "support/allocation_counter.hpp"
#include "support/line_plant.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/external_controller.hpp"

namespace test_allocation {

using trackline::ControllerType;

template <class C>
long allocations_in_simulate(const trackline::Scenario& sc, const C& controller) {
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);  // setup: copies the sine list
  const long before = trackline::test::allocations();
  const trackline::RunResult r = trackline::simulate(plant, controller, sc.initial, sc.simulation);
  const long after = trackline::test::allocations();
  EXPECT_NE(r.status, trackline::RunStatus::non_finite);
  return after - before;
}

TEST(Allocation, SimulationLoopAllocatesNothing) {
  // The counter must see allocations at all, or a zero below proves nothing.
  const long before = trackline::test::allocations();
  // (An escaping pointer, so the compiler may not elide the new/delete pair.)
  int* volatile probe = new int(1);
  delete probe;
  ASSERT_EQ(trackline::test::allocations() - before, 1);

  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  sc.simulation.duration = 520.0;  // a whole paper run
  trackline::for_each_controller([&]<class C>(std::type_identity<C>) {
    EXPECT_EQ(allocations_in_simulate(sc, trackline::make_controller_of<C>(sc.controller)), 0) << C::name;
  });
}

template <class C>
long allocations_in_updates(trackline::Sampled<C> controller) {
  controller.reset();
  const long before = trackline::test::allocations();
  double sink = 0.0;
  for (int n = 0; n < 100000; ++n)
    sink += controller.update(trackline::Measurement{300.0 - 0.1 * n, 0.01 * n, 0.001}, 0.01).rudder;
  const long after = trackline::test::allocations();
  EXPECT_TRUE(std::isfinite(sink));
  return after - before;
}

TEST(Allocation, SampledUpdateAllocatesNothing) {
  const trackline::Scenario sc = trackline::paper::case_scenario(2, ControllerType::fdo_tlc);
  trackline::for_each_controller([&]<class C>(std::type_identity<C>) {
    EXPECT_EQ(allocations_in_updates(trackline::Sampled<C>(trackline::make_controller_of<C>(sc.controller))), 0)
        << C::name;
  });
}

}  // namespace test_allocation

namespace test_allocation {

// The digital controller's delay line is allocated at setup inside simulate(), and the sea's
// processes are copied there: the count is then the same for a short run and a long one, so
// the steps themselves allocate nothing (with every sea element on).
TEST(Allocation, DigitalControlInARoughSeaAllocatesOnlyAtSetup) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  sc.controller.connection.sample_time = 0.05;
  sc.controller.connection.delay = 2.0;
  sc.environment.current = {.speed = 0.3, .direction = 1.0, .speed_sigma = 0.05, .direction_sigma = 0.1, .seed = 1.0};
  sc.environment.waves = {.significant_height = 1.0, .heading_gain = 0.01, .seed = 2.0};
  sc.sensors.noise = {.position = 0.2, .heading = 0.002, .yaw_rate = 0.001, .seed = 3.0};
  trackline::for_each_controller([&]<class C>(std::type_identity<C>) {
    const C controller = trackline::make_controller_of<C>(sc.controller);
    sc.simulation.duration = 10.0;
    const long short_run = allocations_in_simulate(sc, controller);
    sc.simulation.duration = 520.0;
    const long long_run = allocations_in_simulate(sc, controller);
    EXPECT_EQ(long_run, short_run) << C::name;
    EXPECT_LE(short_run, 1) << C::name;  // the delay line
  });
}

}  // namespace test_allocation

namespace test_allocation {

/// A sampled PD law outside the registry (sim/external_controller.hpp).
class ExternalPd final : public trackline::ExternalController {
 public:
  double update(const trackline::ControllerInput& m) override {
    return -1.2 * (m.heading_error + std::atan(m.cross_track / 60.0)) - 0.9 * m.yaw_rate;
  }
};

// An external controller runs through the same digital hook: its delay line allocated at
// setup, nothing per step (the controller's own calls aside; this one allocates nothing).
TEST(Allocation, ExternalControllerAllocatesOnlyAtSetup) {
  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::fdo_tlc);
  sc.controller.connection.sample_time = 0.05;
  sc.controller.connection.delay = 2.0;
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  const auto count = [&](double duration) {
    trackline::SimulationParams sim = sc.simulation;
    sim.duration = duration;
    ExternalPd pd;
    const long before = trackline::test::allocations();
    const trackline::RunResult r = trackline::simulate(plant, pd, sc.initial, sim);
    const long after = trackline::test::allocations();
    EXPECT_NE(r.status, trackline::RunStatus::non_finite);
    return after - before;
  };
  const long short_run = count(10.0);
  EXPECT_EQ(count(520.0), short_run);
  EXPECT_LE(short_run, 1);  // the delay line
}

}  // namespace test_allocation
