// The design rule on a scenario (sim/gain_design.hpp): the yaw input's limits from the vessel
// model and the scenario's rudder, and the record of the gains it derived.
#include "trackline/sim/gain_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "trackline/core/error.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/plant/vessel_type.hpp"

namespace trackline {

namespace {

/// A yaw moment [N m] beyond any allocation's: the Otter's delivered moment for it is its
/// allocation's largest.
constexpr double gain_design_probe_moment = 1e9;

std::size_t gain_index(std::string_view key) noexcept {
  for (std::size_t i = 0; i < gain_keys.size(); ++i)
    if (gain_keys[i] == key) return i;
  return gain_keys.size();
}

}  // namespace

YawInputLimits yaw_input_limits(const Scenario& scenario) {
  // From the vessel's parameters, without building (and so checking) the vessel again: a
  // ship's servo is in its Params; only a thrust-steered model is built, for its allocation.
  return scenario.vessel.visit_type([&]<class V>(std::type_identity<V>) -> YawInputLimits {
    YawInputLimits limits{scenario.rudder.max_angle, scenario.rudder.max_rate};
    const typename V::Params& params = scenario.vessel.template of<V>();
    if constexpr (requires { params.servo.max_rudder; }) {
      limits.max_input = std::min(limits.max_input, params.servo.max_rudder);
      limits.max_rate = std::min(limits.max_rate, params.servo.max_rudder_rate);
    }
    if constexpr (requires(const V v) {
                    { v.delivered_yaw_input(1.0) }
                    noexcept->std::same_as<double>;
                  }) {
      const V vessel(params);
      limits.max_input = std::min(std::abs(vessel.delivered_yaw_input(gain_design_probe_moment)),
                                  std::abs(vessel.delivered_yaw_input(-gain_design_probe_moment)));
    }
    return limits;
  });
}

bool gain_derived(const Scenario& scenario, std::string_view key) noexcept {
  const std::size_t i = gain_index(key);
  return i < gain_keys.size() && ((scenario.controller_gains_derived >> i) & 1u) != 0;
}

GainDesign scenario_gain_design(const Scenario& scenario) {
  return design_gains(scenario.controller, scenario.resolved_controller().tlc.model, yaw_input_limits(scenario),
                      [&](std::string_view key) { return !gain_derived(scenario, key); });
}

bool derive_scenario_gains(Scenario& scenario, const std::function<bool(std::string_view key)>& given) {
  scenario.controller_gains_derived = 0;
  if (scenario.controller.gains == GainSource::given) return true;
  if (scenario.controller_model_from_vessel && !scenario.vessel.design_model()) return false;
  const NomotoParams model = scenario.resolved_controller().tlc.model;
  YawInputLimits limits;
  try {
    model.validate();
    limits = yaw_input_limits(scenario);
  } catch (const ParameterError&) {
    return false;  // Scenario::validate names the key
  }
  if (!(limits.max_input > 0.0) || !(limits.max_rate > 0.0)) return false;  // rudder's own range check
  const GainDesign design = design_gains(scenario.controller, model, limits, given);
  scenario.controller = design.controller;
  for (std::size_t i = 0; i < design.gains.size(); ++i)
    if (design.gains[i].derived) scenario.controller_gains_derived |= static_cast<std::uint16_t>(1u << i);
  return true;
}

}  // namespace trackline
