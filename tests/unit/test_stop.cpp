// A stop asked from outside (sim/stop.hpp, issue 21 item 3): the runner polls it every
// stop_poll_steps steps, without allocating, and a stopped run surfaces as RunStopped from
// simulate(const Scenario&). Python's Ctrl-C is built on it (python/src/module.cpp).
#include <gtest/gtest.h>

#include <atomic>

#include "support/line_plant.hpp"
#include "support/allocation_counter.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_stop {

using trackline::ControllerType;

std::atomic<int> polls{0};
std::atomic<int> stop_at{0};  ///< the poll that asks to stop (0: never)

bool counting_check() noexcept {
  const int n = polls.fetch_add(1) + 1;
  return stop_at.load() != 0 && n >= stop_at.load();
}

/// Installs counting_check for one test, and removes it.
struct InstalledCheck {
  explicit InstalledCheck(int stop) {
    polls = 0;
    stop_at = stop;
    previous = trackline::set_stop_check(&counting_check);
  }
  ~InstalledCheck() { trackline::set_stop_check(previous); }
  trackline::StopCheck previous;
};

trackline::Scenario long_scenario() {
  trackline::Scenario sc = trackline::paper::case_scenario(3, ControllerType::tlc);
  sc.simulation.duration = 10.0 * static_cast<double>(trackline::stop_poll_steps) * sc.simulation.step;
  return sc;
}

TEST(Stop, ACheckThatNeverStopsIsPolledAndChangesNothing) {
  const trackline::Scenario sc = long_scenario();
  const trackline::RunResult plain = trackline::simulate(sc);
  const InstalledCheck check(0);
  const trackline::RunResult polled = trackline::simulate(sc);
  EXPECT_EQ(polls.load(), 9);  // at steps 2^16, ..., 9 x 2^16: step 10 x 2^16 is the end, not polled
  EXPECT_FALSE(polled.stopped);
  EXPECT_EQ(polled.steps, plain.steps);
  EXPECT_EQ(polled.metrics.itae_we, plain.metrics.itae_we);
}

TEST(Stop, AStopEndsTheRunAtThePollAndThrowsRunStopped) {
  const trackline::Scenario sc = long_scenario();
  {
    const InstalledCheck check(3);
    // The templated runner reports it; the scenario's simulate() throws.
    const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
    const trackline::RunResult r = trackline::simulate(
        plant, trackline::make_controller_of<trackline::Tlc>(sc.controller), sc.initial, sc.simulation);
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.steps, 3 * trackline::stop_poll_steps);
  }
  const InstalledCheck check(1);
  EXPECT_THROW((void)trackline::simulate(sc), trackline::RunStopped);
}

TEST(Stop, PollingAllocatesNothing) {
  const trackline::Scenario sc = long_scenario();
  const trackline::test::LinePlant plant = trackline::test::line_plant(sc);
  const auto controller = trackline::make_controller_of<trackline::Tlc>(sc.controller);
  const InstalledCheck check(0);
  const long before = trackline::test::allocations();
  const trackline::RunResult r = trackline::simulate(plant, controller, sc.initial, sc.simulation);
  EXPECT_EQ(trackline::test::allocations() - before, 0);
  EXPECT_GT(polls.load(), 0);
  EXPECT_FALSE(r.stopped);
}

}  // namespace test_stop
