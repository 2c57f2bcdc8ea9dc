/// @file
/// The identification of `trackline identify` and trackline.identify (study/identify_run.hpp).

#include "trackline/study/identify_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "trackline/core/error.hpp"
#include "trackline/study/manoeuvre_summary.hpp"

namespace trackline::io {
namespace {

constexpr double radians_per_degree = std::numbers::pi / 180.0;

/// The record the fit sees: the vessel's actual rudder (its servo's) and its yaw rate and
/// heading, every `every` steps from the execute on.
ManoeuvreRecord record_of(const ManoeuvreResult& trial, std::int64_t execute, std::int64_t every, double sample_time) {
  ManoeuvreRecord record;
  record.sample_time = sample_time;
  for (std::size_t k = static_cast<std::size_t>(execute); k < trial.samples.size();
       k += static_cast<std::size_t>(every)) {
    record.rudder.push_back(trial.samples[k].rudder_angle);
    record.yaw_rate.push_back(trial.samples[k].yaw_rate);
    record.heading.push_back(trial.samples[k].heading);
  }
  return record;
}

Json parameter_json(const FitParameter& p) {
  return {{"value", p.value},
          {"standard_error", p.standard_error},
          {"ci95_low", p.ci95_low},
          {"ci95_high", p.ci95_high},
          {"fitted", p.fitted}};
}

}  // namespace

IdentifyTrial identify_trial(const Scenario& scenario, std::string_view manoeuvre, std::optional<double> sample_time,
                             double duration) {
  if (manoeuvre != "zigzag-10" && manoeuvre != "zigzag-20")
    throw OptionError("--manoeuvre", "'" + std::string(manoeuvre) + "' is not zigzag-10 or zigzag-20");
  const double h = scenario.simulation.step;
  IdentifyTrial trial;
  trial.manoeuvre = std::string(manoeuvre);
  trial.sample_time = sample_time ? *sample_time : h;
  const double ratio = trial.sample_time / h;
  if (!(trial.sample_time > 0.0 && std::isfinite(ratio) && ratio >= 1.0 &&
        std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio))
    throw OptionError("--sample-time", format_number(trial.sample_time) +
                                           " s must be a whole multiple >= 1 of simulation.step = " + format_number(h) +
                                           " s");
  trial.every = std::llround(ratio);
  const YawInput& input = scenario.vessel.yaw_input();
  const double heading_change = (manoeuvre == "zigzag-20" ? 20.0 : 10.0) * radians_per_degree;
  trial.params.type = ManoeuvreType::zigzag;
  trial.params.rudder = input.is_angle ? heading_change : input.zigzag_amplitude;
  trial.params.heading_change = heading_change;
  trial.params.duration = duration;
  return trial;
}

RunCost identify_cost(const Scenario& scenario, const IdentifyTrial& trial) {
  // The zig-zag, every step's sample kept, and the fit over every sample_time of them.
  Scenario timed = scenario;
  timed.simulation.duration = trial.params.duration;
  RunCost cost = estimate_run(timed, {false, double(sizeof(ManoeuvreSample)), false, true}, true);
  cost.seconds += std::max(0.0, trial.params.duration / trial.sample_time) * identify_fit_ns_per_sample * 1e-9;
  return cost;
}

Identification identify_nomoto(const Scenario& scenario, const IdentifyTrial& trial, std::string_view scenario_file) {
  const ManoeuvreResult result = run_manoeuvre(scenario, trial.params);
  const std::int64_t execute = std::llround(trial.params.execute_time / scenario.simulation.step);
  Identification out;
  out.steps_after_execute = result.samples.size() - static_cast<std::size_t>(execute);
  out.fit = fit_nomoto(record_of(result, execute, trial.every, trial.sample_time), NomotoFitOptions{});
  out.speed = result.samples[static_cast<std::size_t>(execute)].speed;
  const std::string comment = "trackline identify " + std::string(scenario_file) + " --manoeuvre " + trial.manoeuvre +
                              " (" + std::string(to_string(scenario.vessel.type)) + " vessel, " + out.fit.formulation +
                              ")";
  try {
    out.yaml = nomoto_model_yaml(out.fit, out.speed, comment, scenario.vessel.yaw_input());
  } catch (const ParameterError& e) {
    out.yaml.clear();
    out.invalid_model = e.what();
  }
  return out;
}

Json identification_json(const Identification& identification, const IdentifyTrial& trial) {
  const NomotoFit& fit = identification.fit;
  return {{"manoeuvre", trial.manoeuvre},
          {"K", parameter_json(fit.K)},
          {"T", parameter_json(fit.T)},
          {"alpha", parameter_json(fit.alpha)},
          {"rudder_offset", parameter_json(fit.rudder_offset)},
          {"speed_m_s", identification.speed},
          {"residual_rms_rad_s", fit.residual_rms},
          {"r_squared", fit.r_squared},
          {"converged", fit.converged},
          {"iterations", fit.iterations},
          {"formulation", fit.formulation},
          {"warning", fit.warning},
          {"sample_time_s", trial.sample_time},
          {"duration_s", trial.params.duration},
          {"steps_after_execute", identification.steps_after_execute},
          {"invalid_model", identification.yaml.empty() ? Json(identification.invalid_model) : Json(nullptr)}};
}

}  // namespace trackline::io
