// How every controller is connected (control/connection.hpp, model.md M68-M70): the course
// over ground in place of the heading, and the digital controller sampled with zero-order
// hold and a delay inside the continuous plant simulation.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/registered_controllers.hpp"
#include "trackline/core/error.hpp"
#include "support/recorded_run.hpp"
#include "trackline/sim/runner.hpp"

namespace test_connection {

using trackline::ControllerType;
using trackline::HeadingSource;
using trackline::Scenario;

Scenario paper_line(ControllerType type) {
  Scenario s;
  s.controller.type = type;
  s.disturbance.sine.clear();
  s.simulation.duration = 100.0;
  s.output.interval = 0.0;
  return s;
}

using trackline::test::recorded_run;

std::string refusal(const Scenario& s) {
  try {
    s.validate();
  } catch (const trackline::ParameterError& e) {
    return e.where();
  }
  return "(accepted)";
}

// ---- controller.output: course -------------------------------------------------------------

// Without current or drift the course is the heading, so the course-fed controller runs the
// heading-fed one's loop bit for bit, for every registered controller.
TEST(CourseGuidance, WithoutCurrentTheCourseIsTheHeading) {
  for (const ControllerType type : trackline::all_controller_types) {
    Scenario heading = paper_line(type);
    Scenario course = heading;
    course.controller.connection.output = HeadingSource::course;
    trackline::RunResult a, b;
    const std::vector<trackline::Sample> x = recorded_run(heading, &a);
    const std::vector<trackline::Sample> y = recorded_run(course, &b);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t n = 0; n < x.size(); n += 97) {
      EXPECT_EQ(x[n].vessel.y, y[n].vessel.y) << to_string(type) << " step " << n;
      EXPECT_EQ(x[n].course, x[n].vessel.psi) << to_string(type) << " step " << n;
    }
    EXPECT_EQ(a.metrics.itae_we, b.metrics.itae_we) << to_string(type);
  }
}

// A current across the line: fed the heading, each controller without integral action on the
// path settles where the current's drift balances its own (w_e = 0 with a crab angle leaves
// an offset; the observers do not help, the offset is in the kinematics, not the yaw channel);
// fed the course, the offset goes (requirement 5). ILOS's integral removes most of it either
// way, and so does ALOS's crab-angle estimate (its adaptive loop as slow as ILOS's, model.md
// M72). Measured here, recorded in docs/vessels.md.
TEST(CourseGuidance, CourseRemovesTheOffsetOfACrossCurrent) {
  for (const ControllerType type : trackline::all_controller_types) {
    Scenario heading = paper_line(type);
    heading.simulation.duration = 600.0;
    heading.environment.current = {.speed = 0.5, .direction = 1.5707963267948966};  // towards east
    Scenario course = heading;
    course.controller.connection.output = HeadingSource::course;
    trackline::RunResult a, b;
    (void)recorded_run(heading, &a);
    (void)recorded_run(course, &b);
    if (type == ControllerType::ilos_pid || type == trackline::controller_type_of<trackline::AlosPid>) {
      EXPECT_LT(a.metrics.final_abs_y, 2.0);
      EXPECT_LT(b.metrics.final_abs_y, 2.0);
      continue;
    }
    EXPECT_GT(a.metrics.final_abs_y, 10.0) << to_string(type);
    EXPECT_LT(b.metrics.final_abs_y, 0.01) << to_string(type);
  }
}

// ---- controller.sample_time and controller.delay -------------------------------------------

// Requirement 9: sampled control at dt -> 0 approaches the continuous loop. The zero-order
// hold makes the error first order in T_s, so each tenfold finer period divides it by about
// ten; at T_s = h the sampled loop differs from the continuous one only by the hold over one
// step.
TEST(DigitalControl, SampledApproachesTheContinuousLoop) {
  for (const ControllerType type : {ControllerType::tlc, ControllerType::ndo_tlc, ControllerType::los_pid}) {
    Scenario continuous = paper_line(type);
    continuous.simulation.step = 0.001;
    continuous.simulation.duration = 30.0;
    std::vector<trackline::Sample> reference = recorded_run(continuous);
    std::vector<double> errors;
    for (const double sample_time : {0.1, 0.01, 0.001}) {
      Scenario sampled = continuous;
      sampled.controller.connection.sample_time = sample_time;
      const std::vector<trackline::Sample> run = recorded_run(sampled);
      ASSERT_EQ(run.size(), reference.size());
      double worst = 0.0;
      for (std::size_t n = 0; n < run.size(); ++n) worst = std::max(worst, std::abs(run[n].vessel.y - reference[n].vessel.y));
      errors.push_back(worst);
    }
    EXPECT_LT(errors[1], errors[0] / 5.0) << to_string(type) << ": " << errors[0] << " -> " << errors[1];
    EXPECT_LT(errors[2], errors[1] / 5.0) << to_string(type) << ": " << errors[1] << " -> " << errors[2];
    EXPECT_GT(errors[0], 0.0);
  }
}

// The command is held between samples, and a delay of d samples leaves the rudder at rest for
// the first d periods, then applies what was computed d samples before.
TEST(DigitalControl, CommandHeldBetweenSamplesAndDelayed) {
  Scenario s = paper_line(ControllerType::tlc);
  s.simulation.duration = 20.0;
  s.controller.connection.sample_time = 0.1;  // 10 steps of 0.01 s
  const std::vector<trackline::Sample> undelayed = recorded_run(s);
  for (std::size_t n = 0; n < undelayed.size(); ++n)
    EXPECT_EQ(undelayed[n].control.rudder, undelayed[n - n % 10].control.rudder) << "step " << n;
  EXPECT_NE(undelayed[0].control.rudder, 0.0);
  EXPECT_NE(undelayed[10].control.rudder, undelayed[0].control.rudder);
  s.controller.connection.delay = 3.0;
  const std::vector<trackline::Sample> delayed = recorded_run(s);
  for (std::size_t n = 0; n < 30; ++n) EXPECT_EQ(delayed[n].control.rudder, 0.0) << "step " << n;
  // The first delayed command is the first sample's, computed on the same initial state.
  EXPECT_EQ(delayed[30].control.rudder, undelayed[0].control.rudder);
  EXPECT_NE(delayed.back().vessel.y, undelayed.back().vessel.y);
}

TEST(DigitalControl, TheKeysAreChecked) {
  Scenario s = paper_line(ControllerType::tlc);
  s.controller.connection.sample_time = 0.015;  // not a whole number of 0.01 s steps
  EXPECT_EQ(refusal(s), "controller.sample_time");
  s.controller.connection.sample_time = 0.005;  // shorter than the step
  EXPECT_EQ(refusal(s), "controller.sample_time");
  s.controller.connection.sample_time = 0.0;
  s.controller.connection.delay = 1.0;  // a continuous controller has no samples to delay
  EXPECT_EQ(refusal(s), "controller.delay");
  s.controller.connection.sample_time = 0.1;
  s.controller.connection.delay = 1.5;
  EXPECT_EQ(refusal(s), "controller.delay");
  s.controller.connection.delay = 1001.0;
  EXPECT_EQ(refusal(s), "controller.delay");
  s.controller.connection.delay = 2.0;
  EXPECT_EQ(refusal(s), "(accepted)");
  // FDO-TLC's own bound holds for its period: a period beyond it is refused even though the
  // simulation step is within the vessel's bound.
  s.controller.type = ControllerType::fdo_tlc;
  s.controller.connection.sample_time = 10.0;
  EXPECT_EQ(refusal(s), "controller.sample_time");
}

}  // namespace test_connection
