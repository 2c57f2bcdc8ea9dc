// libFuzzer target: the sweep spec parser (trackline::io::parse_sweep_spec) on arbitrary
// bytes, with a fixed base scenario given as text (no file is read).
//
// Oracle (fuzz/README.md): every input either parses into a spec whose every key path and
// first case resolve (case_scenario(0) for its first controller), or throws
// trackline::io::ScenarioError naming a file (the spec, its base or a set entry), with a message, or
// trackline::ParameterError. Anything else (another exception, a crash, a sanitizer report,
// a hang or more than -rss_limit_mb) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "trackline/core/error.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/study/sweep.hpp"

namespace {

constexpr const char* kFileName = "fuzz-sweep.yaml";

// A short case of the paper's vessel with two sines: every key the seeds vary exists.
constexpr std::string_view kBase =
    "name: fuzz base\n"
    "vessel: {K: 0.707, T: 0.332, alpha: 0.001, speed: 5}\n"
    "initial: {y: 30, psi: 0, r: 0}\n"
    "disturbance:\n"
    "  constant: 0\n"
    "  sine:\n"
    "    - {amplitude: 0.2, frequency: 0.1, phase: 0}\n"
    "    - {amplitude: 0.3, frequency: 0.3, phase: 0}\n"
    "controller: {type: tlc, k: 0.005, zeta: 0.7}\n"
    "simulation: {step: 0.01, duration: 1}\n";

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "sweep_spec fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const trackline::io::SweepSpec spec = trackline::io::parse_sweep_spec(text, kFileName, ".", kBase);
    if (spec.controllers.empty()) finding("a spec without controllers", "");
    (void)spec.case_scenario(0, spec.controllers.front());
  } catch (const trackline::io::ScenarioError& e) {
    if (std::string_view(e.what()).empty()) finding("ScenarioError without a message", "");
    if (e.file().empty()) finding("ScenarioError names no file", e.what());
  } catch (const trackline::ParameterError&) {
  } catch (const std::exception& e) {
    finding("unexpected exception", e.what());
  } catch (...) {
    finding("unexpected non-std exception", "");
  }
  return 0;
}
