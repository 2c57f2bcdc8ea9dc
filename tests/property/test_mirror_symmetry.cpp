// Metamorphic test: the closed loop is odd-symmetric about the track line. Mirroring a
// scenario across it (y -> -y, psi -> -psi, r -> -r, eta -> -eta) must flip the sign of y, psi,
// r, the rudder and w_e at every instant and leave the ITAE unchanged, to round-off, for
// every controller (the plant, h(w_e, y), the SOLD, the NDO's p and l and the fuzzy sets,
// centred on 0, are all odd or even in the right way; docs/model.md).
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace test_mirror_symmetry {

using namespace trackline;

Scenario mirrored(Scenario s) {
  s.initial.y = -s.initial.y;
  s.initial.psi = -s.initial.psi;
  s.initial.r = -s.initial.r;
  s.disturbance.constant = -s.disturbance.constant;
  for (SineComponent& sine : s.disturbance.sine) sine.amplitude = -sine.amplitude;
  return s;
}

std::vector<Sample> record(const Scenario& s, RunResult& result) {
  std::vector<Sample> samples;
  result = simulate(s, [&](const Sample& x) { samples.push_back(x); }, 10);
  return samples;
}

class MirrorSymmetry : public ::testing::TestWithParam<ControllerType> {};

TEST_P(MirrorSymmetry, MirroredScenarioFlipsSignsAndKeepsItae) {
  for (int paper_case = 1; paper_case <= paper::case_count; ++paper_case) {
    Scenario base = paper::case_scenario(paper_case, GetParam());
    base.initial = VesselState{0.0, 120.0, 0.4, -0.05};  // off-axis start: every state moves
    base.disturbance.constant = 0.05;
    base.simulation.duration = 200.0;
    RunResult a, b;
    const std::vector<Sample> original = record(base, a);
    const std::vector<Sample> mirror = record(mirrored(base), b);
    ASSERT_EQ(original.size(), mirror.size());
    SCOPED_TRACE(testing::Message() << "case " << paper_case);
    for (std::size_t i = 0; i < original.size(); ++i) {
      const Sample& p = original[i];
      const Sample& q = mirror[i];
      ASSERT_EQ(p.time, q.time);
      EXPECT_NEAR(q.vessel.x, p.vessel.x, 1e-9 * std::max(1.0, std::abs(p.vessel.x)));
      EXPECT_NEAR(q.vessel.y, -p.vessel.y, 1e-9 * std::max(1.0, std::abs(p.vessel.y))) << "t = " << p.time;
      EXPECT_NEAR(q.vessel.psi, -p.vessel.psi, 1e-11) << "t = " << p.time;
      EXPECT_NEAR(q.vessel.r, -p.vessel.r, 1e-11) << "t = " << p.time;
      EXPECT_NEAR(q.rudder, -p.rudder, 1e-11) << "t = " << p.time;
      EXPECT_NEAR(q.control.output_we, -p.control.output_we, 1e-11) << "t = " << p.time;
      EXPECT_NEAR(q.control.disturbance_estimate, -p.control.disturbance_estimate, 1e-10) << "t = " << p.time;
    }
    EXPECT_NEAR(b.metrics.itae_we, a.metrics.itae_we, 1e-10 * a.metrics.itae_we);
    EXPECT_NEAR(b.metrics.iae_y, a.metrics.iae_y, 1e-10 * a.metrics.iae_y);
    EXPECT_NEAR(b.metrics.max_abs_rudder, a.metrics.max_abs_rudder, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllControllers, MirrorSymmetry, ::testing::ValuesIn(trackline::all_controller_types),
                         [](const ::testing::TestParamInfo<ControllerType>& param) {
                           std::string name(trackline::to_string(param.param));
                           std::replace(name.begin(), name.end(), '-', '_');  // gtest names: [A-Za-z0-9_]
                           return name;
                         });

}  // namespace test_mirror_symmetry
