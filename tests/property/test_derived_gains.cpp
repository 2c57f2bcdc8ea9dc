// The battery of issue 24, requirement 2 (docs/tuning.md, "The battery"): with the gains the
// design rule derives (control/design.hpp, D1-D17), every built-in controller converges and
// does not chatter on Nomoto vessels spanning |K/T| 0.01-3 1/s^2 and U 1-10 m/s (the issue's
// K = 0.25 1/s, T = 4 s, U = 2.5 m/s, 35 deg among them), on the Mariner and the container with
// `identify`'s design models, on a straight line and a filleted lawn-mower route, in calm water
// and in the paper's case-3 sea carried to the vessel. Until the runner reports a limit cycle
// itself, the chatter criterion is this file's, on the recorded samples (last 30 % of the run):
// at most 5 % of the time at the rudder's angle limit, and at most 3 + 1.5 (60 omega_max/pi)
// sign changes of the command per minute (omega_max the sea's fastest component; a sine makes
// 60 omega/pi a minute). A positive control checks that the criterion flags the paper's gains
// where they do limit-cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "trackline/control/design.hpp"
#include "trackline/plant/container.hpp"
#include "trackline/plant/mariner.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/gain_design.hpp"

namespace test_derived_gains {

using namespace trackline;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double none = std::numeric_limits<double>::infinity();

enum class Hull { nomoto, mariner, container };

struct BatteryVessel {
  const char* name;
  Hull hull;
  NomotoParams model;  ///< the vessel (Nomoto) or its design model (`identify`'s, docs/vessels.md)
  double max_angle;    ///< [rad] the scenario's rudder limit (Nomoto), the servo's (ships)
  double max_rate;     ///< [rad/s]
};

// |K/T| from 0.01 to 3 1/s^2, U from 1 to 10 m/s; the ships' design models are `trackline
// identify`'s on their 10/10 zig-zags (the Mariner's as in scenarios/ship-mariner-sea.yaml).
const BatteryVessel vessels[] = {
    {"usv_K025_T4_U25", Hull::nomoto, {0.25, 4.0, 0.0, 2.5}, 35 * deg, none},
    {"b001_U1", Hull::nomoto, {0.1, 10.0, 0.0, 1.0}, 35 * deg, 10 * deg},
    {"b001_U10", Hull::nomoto, {0.2, 20.0, 0.0, 10.0}, 35 * deg, 5 * deg},
    {"b3_U10", Hull::nomoto, {1.5, 0.5, 0.0, 10.0}, 35 * deg, 20 * deg},
    {"b3_U1", Hull::nomoto, {0.9, 0.3, 0.0, 1.0}, 35 * deg, none},
    {"b03_U5_cubic", Hull::nomoto, {0.6, 2.0, 0.5, 5.0}, 25 * deg, 10 * deg},
    {"paper_vessel_35deg", Hull::nomoto, {0.707, 0.332, 0.001, 5.0}, 35 * deg, 20 * deg},
    {"mariner", Hull::mariner, {0.05532, 28.38, 0.0, 7.7175}, 40 * deg, 5 * deg},
    {"container",
     Hull::container,
     {0.04696540068351871, 27.588516505589574, 0.0, 7.329588345848819},
     10 * deg,
     5 * deg},
};

enum class Route { line, fillets };

struct Case {
  const BatteryVessel* vessel;
  Route route;
  bool sea;
};

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.vessel->name << (c.route == Route::line ? " line" : " fillets") << (c.sea ? " sea" : " calm");
}

/// The scenario of `c` with the gains derived, and the sea's fastest frequency [rad/s].
struct Built {
  Scenario scenario;
  double fastest_sea = 0.0;
};

Built build(const Case& c, ControllerType type) {
  const BatteryVessel& v = *c.vessel;
  Built out;
  Scenario& s = out.scenario;
  s.name = v.name;
  switch (v.hull) {
    case Hull::nomoto:
      s.vessel.of<Nomoto>() = v.model;
      s.rudder = {v.max_angle, v.max_rate};
      s.simulation.step = 0.01;
      break;
    case Hull::mariner:
      s.vessel.type = vessel_type_of<Mariner>;
      s.controller_model_from_vessel = false;
      s.controller.tlc.model = v.model;
      s.simulation.step = 0.05;
      break;
    case Hull::container:
      s.vessel.type = vessel_type_of<Container>;
      s.controller_model_from_vessel = false;
      s.controller.tlc.model = v.model;
      s.simulation.step = 0.05;
      break;
  }
  s.controller.type = type;
  s.controller.gains = GainSource::derived;
  EXPECT_TRUE(derive_scenario_gains(s, [](std::string_view) { return false; })) << v.name;
  const double U = v.model.speed;
  const double path_pole = s.controller.tlc.k * U;  // k U [1/s] (D6)
  // Lengths in the vessel's own scale: 40 s of its run (the paper's 200 m at 5 m/s).
  const double scale = 40.0 * U;
  const double turn_radius = 2.0 * U / (std::abs(v.model.K) * v.max_angle);
  double duration = 25.0 / path_pole;
  if (c.route == Route::fillets) {
    const double spacing = std::max(scale, 2.5 * turn_radius);
    const double leg = 3.0 * spacing;
    s.path.type = path_type_of<WaypointRoute>;
    auto& route = s.path.of<WaypointRoute>();
    route.points = {{0, 0}, {leg, 0}, {leg, spacing}, {0, spacing}, {0, 2 * spacing}, {leg, 2 * spacing}};
    route.turn_radius = turn_radius;
    duration += (3.0 * leg + 2.0 * spacing) / U;
  }
  s.initial = {0.0, 0.5 * scale, 0.0, 0.0};
  s.simulation.duration = std::max(600.0, 10.0 * std::ceil(duration / 10.0));
  if (c.sea) {
    // Paper case 3 (eq. 66) carried to the vessel: the same share of the rudder's authority
    // |K/T| delta_max as on the paper's vessel with a 35-degree rudder, at frequencies scaled
    // by the closed loop's speed s = omega_n/omega_p.
    const double paper_authority = 0.707 / 0.332 * 35 * deg;
    const double amplitude = std::abs(v.model.K / v.model.T) * v.max_angle / paper_authority;
    const double s_scale = design_rules::time_scale(s.controller.tlc.omega_n);
    s.disturbance.sine = {{0.2 * amplitude, 0.1 * s_scale, 0.0}, {0.3 * amplitude, 0.3 * s_scale, 0.0}};
    out.fastest_sea = 0.3 * s_scale;
  }
  return out;
}

struct Verdict {
  RunStatus status;
  double tail_max_y = 0.0;    ///< max |y| over the last 10 % [m]
  double limit_share = 0.0;   ///< share of the last 30 % with |delta| >= 0.99 delta_max
  double sign_changes = 0.0;  ///< sign changes of the command per minute, last 30 %
};

Verdict run(const Scenario& s, double max_angle) {
  std::vector<Sample> samples;
  const RunResult result = simulate(
      s, [&](const Sample& x) { samples.push_back(x); }, 10);
  Verdict v{result.status};
  const std::size_t n = samples.size();
  const std::size_t tail30 = n * 7 / 10, tail10 = n * 9 / 10;
  for (std::size_t i = tail10; i < n; ++i)
    v.tail_max_y = std::max(v.tail_max_y, std::abs(samples[i].measurement.cross_track));
  std::size_t at_limit = 0;
  int changes = 0, previous = 0;
  for (std::size_t i = tail30; i < n; ++i) {
    if (std::abs(samples[i].rudder_angle) >= 0.99 * max_angle) ++at_limit;
    const double c = samples[i].control.rudder;
    const int sign = c > 1e-9 ? 1 : c < -1e-9 ? -1 : 0;
    if (sign != 0 && previous != 0 && sign != previous) ++changes;
    if (sign != 0) previous = sign;
  }
  v.limit_share = static_cast<double>(at_limit) / static_cast<double>(n - tail30);
  const double minutes = (samples.back().time - samples[tail30].time) / 60.0;
  v.sign_changes = changes / minutes;
  return v;
}

double allowed_sign_changes(double fastest_sea) { return 3.0 + 1.5 * 60.0 * fastest_sea / std::numbers::pi; }

class DerivedGains : public ::testing::TestWithParam<Case> {};

TEST_P(DerivedGains, EveryControllerConvergesWithoutALimitCycle) {
  const Case& c = GetParam();
  for (const ControllerType type : all_controller_types) {
    const Built b = build(c, type);
    const Scenario& s = b.scenario;
    const double lookahead = 1.0 / s.controller.tlc.k;  // Delta = 1/k [m] (D13)
    // Calm: within 1 m or 1 % of Delta; in the sea (which TLC and the LOS laws do not reject,
    // no more than on the paper's own vessel: 1.6 m and 3.8 m in paper case 3), within 10 % of Delta.
    const double band = c.sea ? 0.1 * lookahead : std::max(1.0, 0.01 * lookahead);
    const Verdict v = run(s, c.vessel->max_angle);
    const std::string what = std::string(c.vessel->name) + (c.route == Route::line ? " line" : " fillets") +
                             (c.sea ? " sea " : " calm ") + std::string(to_string(type));
    // The battery's numbers (docs/tuning.md, "The battery").
    std::printf(
        "battery %s: tail max |y| %.3g m (band %.3g), at the limit %.3f, %.2f sign changes/min (allowed %.2f)\n",
        what.c_str(), v.tail_max_y, band, v.limit_share, v.sign_changes, allowed_sign_changes(b.fastest_sea));
    EXPECT_NE(v.status, RunStatus::non_finite) << what;
    // The runner's own limit-cycle test (model.md M80-M81) as well as this file's criterion.
    EXPECT_NE(v.status, RunStatus::limit_cycle) << what;
    EXPECT_LE(v.tail_max_y, band) << what;
    EXPECT_LE(v.limit_share, 0.05) << what;
    EXPECT_LE(v.sign_changes, allowed_sign_changes(b.fastest_sea)) << what;
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const BatteryVessel& v : vessels)
    for (const Route route : {Route::line, Route::fillets})
      for (const bool sea : {false, true}) cases.push_back({&v, route, sea});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.vessel->name) + (info.param.route == Route::line ? "_line" : "_fillets") +
         (info.param.sea ? "_sea" : "_calm");
}

INSTANTIATE_TEST_SUITE_P(Battery, DerivedGains, ::testing::ValuesIn(all_cases()), case_name);

// The criterion is not vacuous: with the paper's gains (`given`) the vessel of |K/T| = 0.01
// 1/s^2 and a 10 deg/s rudder rate sits at its 35-degree limit most of the time on the line.
TEST(DerivedGains, TheChatterCriterionFlagsThePapersGainsOnASlowVessel) {
  Built b = build({&vessels[1], Route::line, false}, ControllerType::fdo_tlc);
  const Scenario derived = b.scenario;
  b.scenario.controller = ControllerParams{};
  b.scenario.controller.gains = GainSource::given;
  const Verdict given = run(b.scenario, vessels[1].max_angle);
  EXPECT_GT(given.limit_share, 0.5);
  EXPECT_EQ(given.status, RunStatus::limit_cycle) << "the runner flags it too (M81)";
  const Verdict with_rule = run(derived, vessels[1].max_angle);
  EXPECT_LE(with_rule.limit_share, 0.05);
  EXPECT_NE(with_rule.status, RunStatus::limit_cycle);
}

}  // namespace test_derived_gains
