// libFuzzer target: the scenario parser (trackline::io::parse_scenario) on arbitrary bytes.
//
// Oracle (fuzz/README.md): every input either
//   - parses into a scenario that validates, and then a short simulation of it (at most 200
//     steps) ends without a crash; with the invariant harness on (it aborts on a broken
//     invariant or a non_finite end) when the scenario is inside the "moderate" domain below;
//   - or throws trackline::io::ScenarioError (the parser's documented error), whose message
//     names the file it was given and is not empty, or trackline::ParameterError.
// Anything else — another exception, a crash, an ASan/UBSan report, a hang (-timeout) or
// more than 2 GB (-rss_limit_mb) — is a finding.
//
// Finding F1 (docs/reliability.md, fuzz/README.md), fixed: yaml-cpp 0.7.0's YAML::LoadAll
// never returns, allocating without bound, when a document starts with a ',' (yaml-cpp issue
// 1040). src/io/scenario_file.cpp no longer calls it; the reproducer
// corpus/scenario_parser/finding-F1-leading-comma-loadall-hang.yaml is replayed on every
// `make test`.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>


#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

constexpr const char* kFileName = "fuzz.yaml";
constexpr std::int64_t kMaxSteps = 200;

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_parser fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

/// Inside this domain a run must stay finite and keep every invariant: the paper's vessel
/// class of initial states and disturbances (|y0| <= 1e5 m, |psi0| <= 4 rad, |r0| <= 1 rad/s,
/// |c| + sum |A_i| <= 1 rad/s^2), a step at most half the RK4 bound (model.md section 5.1)
/// and design model = vessel. Outside it a scenario may legitimately end non_finite
/// (docs/reliability.md), so only "no crash, no UB" is required.
bool moderate(const trackline::Scenario& s) {
  if (!s.controller_model_from_vessel) return false;
  if (std::abs(s.initial.y) > 1e5 || std::abs(s.initial.psi) > 4.0 || std::abs(s.initial.r) > 1.0) return false;
  double eta = std::abs(s.disturbance.constant);
  for (const auto& sine : s.disturbance.sine) eta += std::abs(sine.amplitude);
  if (!(eta <= 1.0)) return false;
  const double bound = trackline::SimulationParams::max_step(s.vessel, s.resolved_controller());
  return s.simulation.step <= 0.5 * bound;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  trackline::Scenario scenario;
  try {
    scenario = trackline::io::parse_scenario(text, kFileName).scenario;
  } catch (const trackline::io::ScenarioError& e) {
    if (e.file() != kFileName) finding("ScenarioError names another file", e.what());
    if (std::string_view(e.what()).empty()) finding("ScenarioError without a message", "");
    return 0;
  } catch (const trackline::ParameterError&) {
    return 0;
  } catch (const std::exception& e) {
    finding("unexpected exception from parse_scenario", e.what());
  } catch (...) {
    finding("unexpected non-std exception from parse_scenario", "");
  }

  // A scenario parse_scenario accepted must pass validate() as it is.
  try {
    scenario.validate();
  } catch (const std::exception& e) {
    finding("parsed scenario fails validate()", e.what());
  }

  // A short run: the same step, at most kMaxSteps of it (a whole number of steps, so the
  // capped scenario is still valid).
  scenario.simulation.duration = std::min(scenario.simulation.duration,
                                          static_cast<double>(kMaxSteps) * scenario.simulation.step);
  const bool check = moderate(scenario);
  trackline::set_invariant_checks(check);
  try {
    const trackline::RunResult result = trackline::simulate(scenario);
    if (result.steps < 0 || result.steps > kMaxSteps) finding("step count out of range", std::to_string(result.steps));
  } catch (const std::exception& e) {
    finding("simulate() threw on a validated scenario", e.what());
  }
  trackline::set_invariant_checks(false);
  return 0;
}
