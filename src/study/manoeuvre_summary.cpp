/// @file
/// A manoeuvring trial's parameters from the command's options and its summary
/// (study/manoeuvre_summary.hpp): `trackline manoeuvre` and trackline.manoeuvre share them.

#include "trackline/study/manoeuvre_summary.hpp"

#include <algorithm>
#include <numbers>

#include "trackline/plant/vessel_type.hpp"
#include "trackline/sim/assembly.hpp"

namespace trackline::io {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

/// A number or JSON null for NaN (an index the trial never reached).
Json index_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// One --step T:DEG: from T [s] on, the commanded heading DEG [deg] (an OptionError otherwise).
HeadingStep parse_step(const std::string& text) {
  const std::size_t colon = text.find(':');
  const auto number = [&](const std::string& part, double& value) {
    std::size_t used = 0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    return used == part.size() && used > 0 && std::isfinite(value);
  };
  double time = 0.0, heading = 0.0;
  if (colon == std::string::npos || !number(text.substr(0, colon), time) || !number(text.substr(colon + 1), heading))
    throw OptionError("--step", "'" + text + "' is not T:DEG (a time [s] and a heading [deg], e.g. 100:0)");
  return {time, heading * degree};
}

/// The heading steps from the command line: each --step in order, or without one a single step
/// of --heading (10°) to starboard from the initial heading at --execute-at; 600 s unless
/// --duration. --rudder and --yaw-moment are refused: the autopilot sets the command.
ManoeuvreParams heading_steps_params(const ManoeuvreOptions& o, double initial_heading) {
  ManoeuvreParams p;
  p.type = ManoeuvreType::heading_steps;
  if (!std::isnan(o.rudder_deg) || !std::isnan(o.yaw_moment))
    throw OptionError(!std::isnan(o.rudder_deg) ? "--rudder" : "--yaw-moment",
                      "is an open-loop trial's amplitude; in heading-steps the autopilot sets the command: "
                      "give --step T:DEG");
  for (const std::string& step : o.steps) p.steps.push_back(parse_step(step));
  if (p.steps.empty())
    p.steps.push_back({o.execute_time, initial_heading + (std::isnan(o.heading_deg) ? 10.0 : o.heading_deg) * degree});
  else if (!std::isnan(o.heading_deg))
    throw OptionError("--heading", "is the single step's size without --step; with --step give each heading");
  p.execute_time = p.steps.front().time;
  p.duration = std::isnan(o.duration) ? 600.0 : o.duration;
  return p;
}

}  // namespace

/// The defaults: 35° for the turning circle, 10/10 for the zig-zag; 1200 s and 600 s. A vessel
/// steered by a yaw moment (`input` no angle: the Otter) takes --yaw-moment [N m], default
/// 20 N m (its turning circle of docs/vessels.md), and a zig-zag reversed at 10° unless
/// --heading; --rudder is refused for it, as --yaw-moment is for a rudder-steered one.
ManoeuvreParams manoeuvre_params(const ManoeuvreOptions& o, const YawInput& input, VesselType vessel,
                                 double initial_heading) {
  if (o.type == ManoeuvreType::heading_steps) return heading_steps_params(o, initial_heading);
  if (!o.steps.empty())
    throw OptionError("--step", "is a heading-steps trial's; " + std::string(to_string(o.type)) + " has none");
  ManoeuvreParams p;
  p.type = o.type;
  const bool zigzag = p.type == ManoeuvreType::zigzag;
  const std::string steered = "vessel.type " + std::string(to_string(vessel)) + " is steered by its " +
                              std::string(input.name) + " [" + std::string(input.unit) + "]";
  if (input.is_angle) {
    if (!std::isnan(o.yaw_moment))
      throw OptionError("--yaw-moment", "is the amplitude of a thrust-steered vessel's yaw moment [N m]; " + steered +
                                            ": give --rudder DEG");
    p.rudder = (std::isnan(o.rudder_deg) ? (zigzag ? 10.0 : 35.0) : o.rudder_deg) * degree;
    p.heading_change = (std::isnan(o.heading_deg) ? std::abs(p.rudder) / degree : o.heading_deg) * degree;
  } else {
    if (!std::isnan(o.rudder_deg))
      throw OptionError("--rudder",
                        "is a rudder angle [deg], and " + steered + ": give --yaw-moment NM (default " +
                            format_number(zigzag ? input.zigzag_amplitude : input.turning_circle_amplitude) + " N m)");
    p.rudder =
        std::isnan(o.yaw_moment) ? (zigzag ? input.zigzag_amplitude : input.turning_circle_amplitude) : o.yaw_moment;
    p.heading_change = (std::isnan(o.heading_deg) ? 10.0 : o.heading_deg) * degree;
  }
  p.execute_time = o.execute_time;
  p.duration = std::isnan(o.duration) ? (zigzag ? 600.0 : 1200.0) : o.duration;
  return p;
}

RudderClamp rudder_clamp(const Scenario& scenario) {
  RudderClamp clamp{scenario.rudder.max_angle, "rudder.max_angle"};
  const auto tighten = [&](double limit, const char* key) {
    if (limit < clamp.limit) clamp = {limit, key};
  };
  // A vessel with a steering machine of its own (rudder_limits, plant/vessel.hpp) bounds the
  // trial by its servo's angle bound, the key its max_rudder_key names.
  std::visit(
      [&]<class V>(const V& vessel) {
        if constexpr (requires { V::max_rudder_key; }) {
          const std::string key =
              "vessel." + std::string(FieldDoc(V::section).key) + "." + std::string(V::max_rudder_key);
          tighten(rudder_limits_of(vessel, RudderLimits{}).max_angle, key.c_str());
        }
      },
      make_vessel(scenario.vessel));
  return clamp;
}

/// The rows of one heading step (its number `n` from 1 in the labels, not in the keys: the
/// JSON lists the steps in order).
std::vector<ManoeuvreRow> heading_step_rows(const HeadingStepIndices& s, const YawInput& input) {
  return {
      {"time_s", "step at", "s", s.time},
      {"from_deg", "from heading", "°", s.from_heading / degree},
      {"to_deg", "to heading ψ_ref", "°", s.to_heading / degree},
      {"rise_time_s", "rise time, 10 % to 90 % of the change", "s", s.rise_time},
      {"time_to_90_percent_s", "time to 90 % of the change", "s", s.time_to_90_percent},
      {"overshoot_deg", "overshoot past ψ_ref", "°", s.overshoot / degree},
      {"settling_time_s", "settling time (within ±1° of ψ_ref)", "s", s.settling_time},
      {"max_tracking_error_deg", "max |ψ − ψ_d|", "°", s.max_tracking_error / degree},
      {input.is_angle ? "max_rudder_deg" : "max_yaw_moment_n_m", input.is_angle ? "max |rudder|" : "max |yaw moment|",
       input.is_angle ? "°" : "N m", input.display_value(s.max_yaw_input)}};
}

std::vector<ManoeuvreRow> manoeuvre_rows(const ManoeuvreResult& r) {
  if (r.params.type == ManoeuvreType::heading_steps) return {};  // per step: step_rows
  if (r.params.type == ManoeuvreType::turning_circle) {
    const TurningCircleIndices& t = r.turning_circle;
    return {{"advance_m", "advance at 90°", "m", t.advance},
            {"transfer_m", "transfer at 90°", "m", t.transfer},
            {"tactical_diameter_m", "tactical diameter (transfer at 180°)", "m", t.tactical_diameter},
            {"steady_turning_radius_m", "steady turning radius U/|r|", "m", t.steady_turning_radius},
            {"steady_yaw_rate_deg_s", "steady yaw rate |r|", "°/s", t.steady_yaw_rate / degree},
            {"steady_speed_m_s", "steady speed", "m/s", t.steady_speed},
            {"time_to_90_s", "time to 90°", "s", t.time_to_90},
            {"time_to_180_s", "time to 180°", "s", t.time_to_180},
            {"max_advance_m", "maximum advance", "m", t.max_advance},
            {"max_transfer_m", "maximum transfer", "m", t.max_transfer}};
  }
  const ZigzagIndices& z = r.zigzag;
  return {{"first_overshoot_deg", "first overshoot angle", "°", z.first_overshoot / degree},
          {"second_overshoot_deg", "second overshoot angle", "°", z.second_overshoot / degree},
          {"initial_turning_time_s", "initial turning time (to the first reversal)", "s", z.initial_turning_time},
          {"first_overshoot_time_s", "time of the first overshoot", "s", z.first_overshoot_time},
          {"second_reversal_time_s", "time of the second reversal", "s", z.second_reversal_time},
          {"second_overshoot_time_s", "time of the second overshoot", "s", z.second_overshoot_time}};
}

Json manoeuvre_summary(const Scenario& scenario, const ManoeuvreParams& params, const ManoeuvreResult& result) {
  const YawInput& input = scenario.vessel.yaw_input();
  const bool heading_steps = params.type == ManoeuvreType::heading_steps;
  Json indices = Json::object();
  for (const ManoeuvreRow& row : manoeuvre_rows(result)) indices[row.key] = index_or_null(row.value);
  if (heading_steps) {
    Json steps = Json::array();
    for (const HeadingStepIndices& step : result.heading_steps) {
      Json one = Json::object();
      for (const ManoeuvreRow& row : heading_step_rows(step, input)) one[row.key] = index_or_null(row.value);
      steps.push_back(one);
    }
    indices["steps"] = steps;
    const ManoeuvreSample& last = result.samples.back();
    indices["final_x_m"] = last.x;
    indices["final_y_m"] = last.y;
    indices["final_heading_deg"] = last.heading / degree;
    indices["final_speed_m_s"] = last.speed;
  }
  Json json = Json::object();
  json["scenario"] = scenario.name;
  json["vessel"] = std::string(to_string(scenario.vessel.type));
  json["manoeuvre"] = std::string(to_string(params.type));
  // The amplitude in the display unit: rudder_deg, or yaw_moment_n_m for the Otter; the heading
  // steps' commanded headings instead.
  if (heading_steps) {
    Json steps = Json::array();
    for (const HeadingStep& step : params.steps)
      steps.push_back({{"time_s", step.time}, {"heading_deg", step.heading / degree}});
    json["steps"] = steps;
  } else if (input.is_angle) {
    json["rudder_deg"] = params.rudder / degree;
  } else {
    json[input.applied_column()] = params.rudder;
  }
  // A command beyond the rudder's limit runs clamped (the servo's own or rudder.max_angle):
  // the trial is then one at the angle reached, recorded and warned about.
  const RudderClamp clamp = rudder_clamp(scenario);
  if (!heading_steps && std::abs(params.rudder) > clamp.limit) {
    double reached = 0.0;
    for (const ManoeuvreSample& sample : result.samples) reached = std::max(reached, std::abs(sample.rudder_angle));
    json["rudder_reached_deg"] = std::copysign(reached, params.rudder) / degree;
  }
  if (params.type == ManoeuvreType::zigzag) json["heading_change_deg"] = params.heading_change / degree;
  if (!heading_steps) json["execute_time_s"] = params.execute_time;
  json["duration_s"] = params.duration;
  json["step_s"] = scenario.simulation.step;
  json["definitions"] =
      heading_steps
          ? "each step's change from the heading at the step to psi_ref; rise time 10 % to 90 % of it, crossings "
            "interpolated; settling within 1 degree; the PID autopilot and its reference model at the step h "
            "(docs/vessels.md, \"Heading steps\")"
          : "IMO MSC.137(76): distances from the position at the rudder execute along and across the heading at t = "
            "0, heading changes from it; crossings interpolated (docs/vessels.md)";
  json["indices"] = indices;

  return json;
}

}  // namespace trackline::io
