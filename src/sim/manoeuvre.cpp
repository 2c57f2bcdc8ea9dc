#include "trackline/sim/manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <variant>

#include "trackline/control/los_pid.hpp"
#include "trackline/core/angle.hpp"
#include "trackline/core/error.hpp"
#include "trackline/core/math.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/sim/assembly.hpp"
#include "trackline/sim/stop.hpp"

namespace trackline {

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();

void require_whole_steps(double time, double step, const std::string& key) {
  const double n = time / step;
  if (std::abs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    throw_parameter_error(key, time, "must be a whole number of simulation.step = " + format_number(step) + " s");
}

/// The heading-steps trial's digital autopilot (docs/vessels.md, "Heading steps"), run at the
/// simulation step h as SIMotter.m:150-198 runs its own and as a real-time autopilot does: at
/// each step boundary the reference filter (M34, or the LOS observer M73) takes one forward-
/// Euler step towards that instant's ψ_ref and is constrained (its rate bound), the PID (M35)
/// is evaluated on the new (ψ_d, r_d, a_d), and after the vessel's step its integral takes one
/// Euler step, frozen by M36 when the steering could not deliver the command.
class HeadingAutopilot {
 public:
  HeadingAutopilot(const LosPidParams& params, double initial_heading, double step) noexcept
      : reference_(params.reference), pid_(params.gains()), step_(step), desired_(initial_heading) {}

  /// The yaw command [rad, or N m] at heading ψ and yaw rate r [rad/s] with the commanded
  /// heading ψ_ref [rad]; advances the reference filter to this instant first.
  double command(double reference_heading, double heading, double yaw_rate) noexcept {
    const std::array<double, 3> rates = reference_.rates(reference_heading, desired_, rate_, acceleration_);
    desired_ += step_ * rates[0];
    rate_ += step_ * rates[1];
    acceleration_ += step_ * rates[2];
    reference_.constrain(desired_, rate_, acceleration_);
    error_ = ssa(heading - desired_);
    return pid_.command(error_, yaw_rate, rate_, acceleration_, integral_);
  }

  /// The integral's step after the vessel's, told what the steering delivered of `commanded`.
  void integrate(double commanded, double delivered) noexcept {
    integral_ += step_ * pid_.integral_rate(error_, commanded, delivered);
  }

  /// ψ_d [rad], unwrapped onto `heading`'s turn so that the two can be drawn and subtracted.
  [[nodiscard]] double desired_near(double heading) const noexcept { return heading + ssa(desired_ - heading); }

 private:
  ReferenceModel reference_;
  HeadingPid pid_;
  double step_;
  double desired_, rate_ = 0.0, acceleration_ = 0.0;  // ψ_d [rad], r_d [rad/s], a_d [rad/s²]
  double integral_ = 0.0;                             // z = ∫ e dt [rad s]
  double error_ = 0.0;                                // e = ssa(ψ − ψ_d) at the last command [rad]
};

/// The heading-steps trial's PID and reference filter: the scenario's controller sections with
/// the resolved design model. A vessel without a design model of its own needs controller.model.
LosPidParams autopilot_params(const Scenario& scenario) {
  if (scenario.controller_model_from_vessel && !scenario.vessel.design_model())
    throw ParameterError("controller.model",
                         "controller.model is required by the heading-steps trial when vessel.type is " +
                             std::string(to_string(scenario.vessel.type)) +
                             ": its PID is placed on a design model (`trackline identify` fits one)");
  const ControllerParams controller = scenario.resolved_controller();
  LosPidParams params{controller.tlc, controller.los, controller.reference, controller.pid};
  params.validate("controller");
  return params;
}

/// ψ_ref at step n: the last of `steps` that has begun, or the initial heading before the first.
double reference_at(const std::vector<HeadingStep>& steps, std::int64_t n, double h, double initial_heading) noexcept {
  double reference = initial_heading;
  for (const HeadingStep& step : steps)
    if (n >= std::llround(step.time / h)) reference = step.heading;
  return reference;
}

/// The trial on vessel model V: RK4 on the vessel alone, the command held over each step and
/// limited per stage by the scenario's rudder limits (as the runner does, model.md M20); for
/// heading steps the command is the HeadingAutopilot's at each step boundary.
template <Vessel V>
std::vector<ManoeuvreSample> simulate_trial(const Scenario& scenario, const V& vessel, const ManoeuvreParams& params) {
  const Environment environment = make_environment(scenario);
  const double h = environment.step();  // = simulation.step, the one the environment is built for
  SeaProcess sea = environment.sea();
  const std::int64_t steps = std::llround(params.duration / h);
  const std::int64_t execute = std::llround(params.execute_time / h);
  std::vector<ManoeuvreSample> samples;
  reserve_rows(samples, steps + 1);  // refused: what was too large, not "out of memory"
  typename V::State state = initial_state_of(vessel, scenario.initial);
  const RudderLimits limits = rudder_limits_of(vessel, scenario.rudder);
  double command = 0.0;
  double rudder = 0.0;  // applied at the last step boundary [rad]
  double original_heading = 0.0;  // the approach course: the heading at t = 0 [rad]
  const double side = params.rudder > 0.0 ? 1.0 : -1.0;
  const bool autopilot_steers = params.type == ManoeuvreType::heading_steps;
  std::optional<HeadingAutopilot> autopilot;
  if (autopilot_steers)
    autopilot.emplace(autopilot_params(scenario), vessel.pose(state, EnvironmentSample{}).heading, h);
  for (std::int64_t n = 0;; ++n) {
    // Ctrl-C and Python's signals stop a trial as they stop a run (sim/stop.hpp).
    if (n % stop_poll_steps == 0 && n > 0 && stop_requested()) throw RunStopped();
    const double t = static_cast<double>(n) * h;
    const Environment::StepSamples env = environment.over_step(t, sea);
    const Pose pose = vessel.pose(state, env.start);
    if (n == 0) original_heading = pose.heading;
    double heading_reference = missing;
    if (autopilot_steers) {
      heading_reference = reference_at(params.steps, n, h, original_heading);
      command = autopilot->command(heading_reference, pose.heading, pose.yaw_rate);
    } else if (n == execute) {
      command = params.rudder;
    } else if (n > execute && params.type == ManoeuvreType::zigzag) {
      // Reverse at the first step boundary past each heading change (IMO MSC.137(76)).
      const double change = side * (pose.heading - original_heading);
      if (side * command > 0.0 && change >= params.heading_change) command = -params.rudder;
      else if (side * command < 0.0 && change <= -params.heading_change) command = params.rudder;
    }
    rudder = limits.apply(command, rudder, n == 0 ? std::numeric_limits<double>::infinity() : h);
    samples.push_back(ManoeuvreSample{t, pose.x, pose.y, pose.heading, pose.yaw_rate, pose.speed, pose.course, command,
                                      yaw_input_of(vessel, state, rudder), heading_reference,
                                      autopilot_steers ? autopilot->desired_near(pose.heading) : missing});
    if (n == steps) break;
    const double start_rudder = rudder;
    state = rk4_step(
        [&](double fraction, const typename V::State& s) {
          const EnvironmentSample& e = fraction == 0.0 ? env.start : fraction < 1.0 ? env.middle : env.end;
          const double applied = limits.apply(command, start_rudder, fraction == 0.0 ? 0.0 : fraction * h);
          const double delta = fraction == 0.0 ? start_rudder : applied;
          // A model that takes the pose computes its trigonometry once (VesselTakesPose).
          if constexpr (VesselTakesPose<V>)
            return vessel.derivative(s, vessel.pose(s, e), delta, e, t + fraction * h);
          else
            return vessel.derivative(s, delta, e, t + fraction * h);
        },
        state, h);
    // The PID is told what the steering delivered: the rudder after the limits, or the yaw
    // moment the Otter's allocation achieves (M36, docs/vessels.md M53).
    if (autopilot_steers)
      autopilot->integrate(command, delivered_yaw_input_of(vessel, limits.apply(command, start_rudder, h)));
    sea.advance();
  }
  return samples;
}

/// Linear interpolation of `value` between samples a and b at fraction f.
template <class Get>
double lerp(const ManoeuvreSample& a, const ManoeuvreSample& b, double f, Get get) noexcept {
  return get(a) + f * (get(b) - get(a));
}

/// The extremum of the parabola through (t-1, y-1), (t0, y0), (t+1, y+1) on a uniform grid of
/// spacing h: its value and its time. Falls back to the middle sample when flat.
struct Peak {
  double value, time;
};
Peak parabola_peak(double y_before, double y_middle, double y_after, double t_middle, double h) noexcept {
  const double curvature = y_before - 2.0 * y_middle + y_after;
  if (!(std::abs(curvature) > 0.0)) return {y_middle, t_middle};
  const double offset = 0.5 * (y_before - y_after) / curvature;  // in steps, |offset| <= 1/2 at an extremum
  return {y_middle - 0.25 * (y_before - y_after) * offset, t_middle + offset * h};
}

/// The index of the execute sample: the first at or after `execute_time` [s], else the last.
std::size_t execute_index(const std::vector<ManoeuvreSample>& samples, double execute_time) noexcept {
  std::size_t k0 = 0;
  while (k0 + 1 < samples.size() && samples[k0].time < execute_time) ++k0;
  return k0;
}

}  // namespace

TrialOrigin trial_origin(const std::vector<ManoeuvreSample>& samples, double execute_time) noexcept {
  if (samples.empty()) return {};
  const ManoeuvreSample& e = samples[execute_index(samples, execute_time)];
  return {e.time, e.x, e.y, samples.front().heading, e.rudder_command >= 0.0 ? 1.0 : -1.0};
}

void ManoeuvreParams::validate(double step, const char* where, const YawInput& input) const {
  const std::string prefix(where);
  if (type == ManoeuvreType::heading_steps) {
    if (steps.empty()) throw ParameterError(prefix + ".steps", prefix + ".steps must list at least one heading step");
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const std::string key = prefix + ".steps[" + std::to_string(i) + "]";
      if (!std::isfinite(steps[i].heading)) throw_parameter_error(key + ".heading", steps[i].heading, "must be finite");
      if (!(std::isfinite(steps[i].time) && steps[i].time >= 0.0))
        throw_parameter_error(key + ".time", steps[i].time, "must be finite and >= 0");
      if (i > 0 && !(steps[i].time > steps[i - 1].time))
        throw_parameter_error(key + ".time", steps[i].time, "must be later than the step before it");
      if (!(steps[i].time < duration))
        throw_parameter_error(key + ".time", steps[i].time,
                              "must be before " + prefix + ".duration = " + format_number(duration) + " s");
      require_whole_steps(steps[i].time, step, key + ".time");
    }
  } else {
    // The open-loop trials' amplitude and reversal; in heading steps the autopilot sets the command.
    if (input.is_angle && !(std::isfinite(rudder) && rudder != 0.0 && std::abs(rudder) <= 0.5 * std::numbers::pi))
      throw_parameter_error(prefix + ".rudder", rudder, "must be finite, nonzero and at most π/2 in magnitude");
    if (!input.is_angle && !(std::isfinite(rudder) && rudder != 0.0))
      throw_parameter_error(
          prefix + "." + std::string(input.stem), rudder,
          "must be finite and nonzero (a " + std::string(input.name) + " [" + std::string(input.unit) + "])");
    if (!(std::isfinite(heading_change) && heading_change > 0.0 && heading_change < std::numbers::pi))
      throw_parameter_error(prefix + ".heading_change", heading_change, "must be finite and in (0, π)");
  }
  if (!(std::isfinite(execute_time) && execute_time >= 0.0))
    throw_parameter_error(prefix + ".execute_time", execute_time, "must be finite and >= 0");
  if (!(std::isfinite(duration) && duration > execute_time))
    throw_parameter_error(prefix + ".duration", duration, "must be finite and > the execute time");
  require_whole_steps(execute_time, step, prefix + ".execute_time");
  require_whole_steps(duration, step, prefix + ".duration");
  if (duration / step > 1e8) throw_parameter_error(prefix + ".duration", duration, "gives more than 1e8 steps");
}

TurningCircleIndices turning_circle_indices(const std::vector<ManoeuvreSample>& samples, double execute_time) noexcept {
  TurningCircleIndices out;
  out.advance = out.transfer = out.tactical_diameter = out.advance_at_180 = out.time_to_90 = out.time_to_180 =
      missing;
  const std::size_t k0 = execute_index(samples, execute_time);
  if (samples.size() < 2 || k0 + 1 >= samples.size()) return out;
  // The execute sample's time and position, the original heading and the side it turns to.
  const TrialOrigin o = trial_origin(samples, execute_time);
  const auto [s, c] = math::sincos(o.original_heading);
  const auto along = [&](const ManoeuvreSample& p) { return (p.x - o.x) * c + (p.y - o.y) * s; };
  const auto across = [&](const ManoeuvreSample& p) { return o.side * ((p.y - o.y) * c - (p.x - o.x) * s); };
  const auto change = [&](const ManoeuvreSample& p) { return o.side * (p.heading - o.original_heading); };
  const double quarter = 0.5 * std::numbers::pi;
  for (std::size_t k = k0 + 1; k < samples.size(); ++k) {
    const ManoeuvreSample& a = samples[k - 1];
    const ManoeuvreSample& b = samples[k];
    out.max_advance = std::max(out.max_advance, along(b));
    out.max_transfer = std::max(out.max_transfer, across(b));
    for (const double target : {quarter, 2.0 * quarter}) {
      if (change(a) < target && change(b) >= target) {
        const double f = (target - change(a)) / (change(b) - change(a));
        const double time = lerp(a, b, f, [](const ManoeuvreSample& p) { return p.time; }) - o.time;
        if (target == quarter) {
          out.advance = along(a) + f * (along(b) - along(a));
          out.transfer = across(a) + f * (across(b) - across(a));
          out.time_to_90 = time;
        } else {
          out.tactical_diameter = across(a) + f * (across(b) - across(a));
          out.advance_at_180 = along(a) + f * (along(b) - along(a));
          out.time_to_180 = time;
        }
      }
    }
  }
  const ManoeuvreSample& last = samples.back();
  out.steady_yaw_rate = std::abs(last.yaw_rate);
  out.steady_speed = last.speed;
  out.steady_turning_radius = last.speed / std::abs(last.yaw_rate);
  return out;
}

ZigzagIndices zigzag_indices(const std::vector<ManoeuvreSample>& samples, double execute_time,
                             double heading_change) noexcept {
  ZigzagIndices out{missing, missing, missing, missing, missing, missing, missing};
  const std::size_t k0 = execute_index(samples, execute_time);
  if (samples.size() < 3 || k0 + 2 >= samples.size()) return out;
  const TrialOrigin o = trial_origin(samples, execute_time);
  const auto change = [&](std::size_t k) { return o.side * (samples[k].heading - o.original_heading); };
  const double h = samples[1].time - samples[0].time;
  // The instants the heading change crosses +psi_s (rising) and -psi_s (falling), in turn.
  const auto crossing = [&](std::size_t from, double target, bool rising, std::size_t& at) {
    for (std::size_t k = std::max(from, k0 + 1); k < samples.size(); ++k) {
      const double a = change(k - 1), b = change(k);
      if (rising ? (a < target && b >= target) : (a > target && b <= target)) {
        at = k;
        return samples[k - 1].time + (target - a) / (b - a) * h - o.time;
      }
    }
    at = samples.size();
    return missing;
  };
  std::size_t first = 0, second = 0, third = 0;
  out.first_reversal_time = crossing(k0 + 1, heading_change, true, first);
  out.initial_turning_time = out.first_reversal_time;
  out.second_reversal_time = crossing(first, -heading_change, false, second);
  crossing(second, heading_change, true, third);
  // The extreme heading change between reversals, located by a parabola.
  const auto extreme = [&](std::size_t from, std::size_t to, double sign) -> Peak {
    if (from >= samples.size()) return {missing, missing};
    to = std::min(to, samples.size());
    std::size_t best = from;
    for (std::size_t k = from; k < to; ++k)
      if (sign * change(k) > sign * change(best)) best = k;
    if (best == 0 || best + 1 >= samples.size() || best + 1 >= to) return {missing, missing};  // still rising at the end
    const Peak p = parabola_peak(sign * change(best - 1), sign * change(best), sign * change(best + 1),
                                 samples[best].time, h);
    return {p.value, p.time - o.time};
  };
  const Peak first_peak = extreme(first, second, 1.0);
  const Peak second_peak = extreme(second, third, -1.0);
  out.first_overshoot = first_peak.value - heading_change;
  out.first_overshoot_time = first_peak.time;
  out.second_overshoot = second_peak.value - heading_change;
  out.second_overshoot_time = second_peak.time;
  return out;
}

std::vector<HeadingStepIndices> heading_step_indices(const std::vector<ManoeuvreSample>& samples,
                                                     const std::vector<HeadingStep>& steps) {
  std::vector<HeadingStepIndices> out;
  if (samples.size() < 2) return out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::size_t k0 = execute_index(samples, steps[i].time);
    const double end_time = i + 1 < steps.size() ? steps[i + 1].time : samples.back().time;
    std::size_t k1 = k0;
    while (k1 + 1 < samples.size() && samples[k1 + 1].time < end_time) ++k1;  // the last sample of the interval
    HeadingStepIndices r;
    r.time = samples[k0].time;
    r.from_heading = samples[k0].heading;
    r.to_heading = steps[i].heading;
    const double change = r.to_heading - r.from_heading;
    const double sign = change >= 0.0 ? 1.0 : -1.0;
    // The fraction of the change reached, interpolated to the crossings of 10 % and 90 %.
    const auto fraction = [&](std::size_t k) {
      return change != 0.0 ? (samples[k].heading - r.from_heading) / change : 1.0;
    };
    const auto crossing = [&](double level) {
      for (std::size_t k = k0 + 1; k <= k1; ++k) {
        const double a = fraction(k - 1), b = fraction(k);
        if (a < level && b >= level)
          return samples[k - 1].time + (level - a) / (b - a) * (samples[k].time - samples[k - 1].time);
      }
      return missing;
    };
    const double t10 = crossing(0.1), t90 = crossing(0.9);
    r.time_to_90_percent = t90 - r.time;
    r.rise_time = t90 - t10;
    double past = 0.0, tracking = 0.0, input = 0.0;
    std::size_t last_outside = k0;
    bool outside = false;
    for (std::size_t k = k0; k <= k1; ++k) {
      const ManoeuvreSample& p = samples[k];
      past = std::max(past, sign * (p.heading - r.to_heading));
      tracking = std::max(tracking, std::abs(p.heading - p.desired_heading));
      input = std::max(input, std::abs(p.rudder_angle));
      if (std::abs(p.heading - r.to_heading) > heading_settling_band) {
        last_outside = k;
        outside = true;
      }
    }
    r.overshoot = past;
    // Settled once inside the band for good; NaN when the interval ends outside it.
    r.settling_time = !outside ? 0.0 : last_outside < k1 ? samples[last_outside + 1].time - r.time : missing;
    r.max_tracking_error = tracking;
    r.max_yaw_input = input;
    out.push_back(r);
  }
  return out;
}

void validate_manoeuvre(const Scenario& scenario, const ManoeuvreParams& params) {
  validate_params(scenario.vessel, "vessel");
  validate_params(scenario.initial, "initial");
  validate_params(scenario.disturbance, "disturbance");
  validate_params(scenario.rudder, "rudder");
  scenario.require_rudder_limits_fit_the_vessel();
  scenario.simulation.validate(scenario.vessel, "simulation");
  params.validate(scenario.simulation.step, "manoeuvre", scenario.vessel.yaw_input());
  if (params.type == ManoeuvreType::heading_steps) (void)autopilot_params(scenario);
}

ManoeuvreResult run_manoeuvre(const Scenario& scenario, const ManoeuvreParams& params) {
  validate_manoeuvre(scenario, params);
  ManoeuvreResult result{params, {}, {}, {}, {}, {}};
  result.samples =
      std::visit([&](const auto& vessel) { return simulate_trial(scenario, vessel, params); }, make_vessel(scenario.vessel));
  switch (params.type) {
    case ManoeuvreType::turning_circle:
      result.origin = trial_origin(result.samples, params.execute_time);
      result.turning_circle = turning_circle_indices(result.samples, params.execute_time);
      break;
    case ManoeuvreType::zigzag:
      result.origin = trial_origin(result.samples, params.execute_time);
      result.zigzag = zigzag_indices(result.samples, params.execute_time, params.heading_change);
      break;
    case ManoeuvreType::heading_steps:
      // Measured from the first step; its side is the first step's direction.
      result.origin = trial_origin(result.samples, params.steps.front().time);
      result.origin.side = params.steps.front().heading >= result.origin.original_heading ? 1.0 : -1.0;
      result.heading_steps = heading_step_indices(result.samples, params.steps);
      break;
  }
  return result;
}

}  // namespace trackline
