// The strict scenario parser and the writers (docs/scenario-format.md): each strictness rule,
// overrides, the design-model rule, round trips, the defaults and the shipped paper files.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/scenario/scenario_file.hpp"

namespace trackline::io {
namespace test_scenario_file {

constexpr double inf = std::numeric_limits<double>::infinity();

// ---- a field-by-field comparison, written independently of the parser's tables ----------

/// The paths of every field where `a` and `b` differ; doubles must be bit-identical.
std::vector<std::string> differences(const Scenario& a, const Scenario& b, bool compare_name = true) {
  std::vector<std::string> out;
  const auto num = [&](const std::string& path, double x, double y) {
    if (std::bit_cast<std::uint64_t>(x) != std::bit_cast<std::uint64_t>(y)) out.push_back(path);
  };
  const auto nomoto = [&](const std::string& p, const NomotoParams& x, const NomotoParams& y) {
    num(p + ".K", x.K, y.K);
    num(p + ".T", x.T, y.T);
    num(p + ".alpha", x.alpha, y.alpha);
    num(p + ".speed", x.speed, y.speed);
  };
  if (compare_name && a.name != b.name) out.push_back("name");
  if (a.vessel.type != b.vessel.type) out.push_back("vessel.type");
  nomoto("vessel", a.vessel.of<trackline::Nomoto>(), b.vessel.of<trackline::Nomoto>());
  num("vessel.mariner.speed", a.vessel.of<trackline::Mariner>().speed, b.vessel.of<trackline::Mariner>().speed);
  num("vessel.mariner.max_rudder", a.vessel.of<trackline::Mariner>().servo.max_rudder, b.vessel.of<trackline::Mariner>().servo.max_rudder);
  num("vessel.mariner.max_rudder_rate", a.vessel.of<trackline::Mariner>().servo.max_rudder_rate, b.vessel.of<trackline::Mariner>().servo.max_rudder_rate);
  num("vessel.mariner.rudder_time_constant", a.vessel.of<trackline::Mariner>().servo.rudder_time_constant,
      b.vessel.of<trackline::Mariner>().servo.rudder_time_constant);
  num("vessel.container.shaft_speed", a.vessel.of<trackline::Container>().shaft_speed, b.vessel.of<trackline::Container>().shaft_speed);
  num("vessel.container.max_rudder", a.vessel.of<trackline::Container>().servo.max_rudder, b.vessel.of<trackline::Container>().servo.max_rudder);
  num("vessel.container.max_rudder_rate", a.vessel.of<trackline::Container>().servo.max_rudder_rate, b.vessel.of<trackline::Container>().servo.max_rudder_rate);
  num("vessel.container.rudder_time_constant", a.vessel.of<trackline::Container>().servo.rudder_time_constant,
      b.vessel.of<trackline::Container>().servo.rudder_time_constant);
  num("vessel.container.start_speed", a.vessel.of<trackline::Container>().start_speed, b.vessel.of<trackline::Container>().start_speed);
  num("initial.x", a.initial.x, b.initial.x);
  num("initial.y", a.initial.y, b.initial.y);
  num("initial.psi", a.initial.psi, b.initial.psi);
  num("initial.r", a.initial.r, b.initial.r);
  num("disturbance.constant", a.disturbance.constant, b.disturbance.constant);
  if (a.disturbance.sine.size() != b.disturbance.sine.size()) {
    out.push_back("disturbance.sine.size");
  } else {
    for (std::size_t i = 0; i < a.disturbance.sine.size(); ++i) {
      const std::string p = "disturbance.sine[" + std::to_string(i) + "]";
      num(p + ".amplitude", a.disturbance.sine[i].amplitude, b.disturbance.sine[i].amplitude);
      num(p + ".frequency", a.disturbance.sine[i].frequency, b.disturbance.sine[i].frequency);
      num(p + ".phase", a.disturbance.sine[i].phase, b.disturbance.sine[i].phase);
    }
  }
  const CurrentParams& ea = a.environment.current;
  const CurrentParams& eb = b.environment.current;
  num("environment.current.speed", ea.speed, eb.speed);
  num("environment.current.direction", ea.direction, eb.direction);
  num("environment.current.speed_sigma", ea.speed_sigma, eb.speed_sigma);
  num("environment.current.direction_sigma", ea.direction_sigma, eb.direction_sigma);
  num("environment.current.time_constant", ea.time_constant, eb.time_constant);
  num("environment.current.seed", ea.seed, eb.seed);
  const WaveParams& wa = a.environment.waves;
  const WaveParams& wb = b.environment.waves;
  num("environment.waves.significant_height", wa.significant_height, wb.significant_height);
  num("environment.waves.peak_frequency", wa.peak_frequency, wb.peak_frequency);
  num("environment.waves.damping", wa.damping, wb.damping);
  num("environment.waves.yaw_gain", wa.yaw_gain, wb.yaw_gain);
  num("environment.waves.heading_gain", wa.heading_gain, wb.heading_gain);
  num("environment.waves.seed", wa.seed, wb.seed);
  const SensorNoiseParams& na = a.sensors.noise;
  const SensorNoiseParams& nb = b.sensors.noise;
  num("sensors.noise.position", na.position, nb.position);
  num("sensors.noise.heading", na.heading, nb.heading);
  num("sensors.noise.yaw_rate", na.yaw_rate, nb.yaw_rate);
  num("sensors.noise.seed", na.seed, nb.seed);
  num("path.x0", a.path.of<trackline::StraightLine>().x0, b.path.of<trackline::StraightLine>().x0);
  num("path.y0", a.path.of<trackline::StraightLine>().y0, b.path.of<trackline::StraightLine>().y0);
  num("path.course", a.path.of<trackline::StraightLine>().course, b.path.of<trackline::StraightLine>().course);
  if (a.path.geo.frame != b.path.geo.frame) out.push_back("path.frame");
  num("path.origin[0]", a.path.geo.origin[0], b.path.geo.origin[0]);
  num("path.origin[1]", a.path.geo.origin[1], b.path.geo.origin[1]);
  if (a.output.epoch != b.output.epoch) out.push_back("output.epoch");
  num("rudder.max_angle", a.rudder.max_angle, b.rudder.max_angle);
  num("rudder.max_rate", a.rudder.max_rate, b.rudder.max_rate);
  const ControllerParams& ca = a.controller;
  const ControllerParams& cb = b.controller;
  if (ca.type != cb.type) out.push_back("controller.type");
  if (ca.gains != cb.gains) out.push_back("controller.gains");
  nomoto("controller.model", ca.tlc.model, cb.tlc.model);
  num("controller.k", ca.tlc.k, cb.tlc.k);
  num("controller.zeta", ca.tlc.zeta, cb.tlc.zeta);
  num("controller.omega_n", ca.tlc.omega_n, cb.tlc.omega_n);
  num("controller.sold_time_constant", ca.tlc.sold.time_constant, cb.tlc.sold.time_constant);
  if (ca.tlc.sold_start != cb.tlc.sold_start) out.push_back("controller.sold_start");
  if (ca.tlc.sold_switch != cb.tlc.sold_switch) out.push_back("controller.sold_switch");
  num("controller.command_we", ca.tlc.command_we, cb.tlc.command_we);
  if (ca.connection.output != cb.connection.output) out.push_back("controller.output");
  num("controller.sample_time", ca.connection.sample_time, cb.connection.sample_time);
  num("controller.delay", ca.connection.delay, cb.connection.delay);
  num("controller.ndo.gain", ca.ndo.gain, cb.ndo.gain);
  num("controller.fdo.epsilon", ca.fdo.epsilon, cb.fdo.epsilon);
  num("controller.fdo.beta", ca.fdo.beta, cb.fdo.beta);
  num("controller.fdo.theta_bound", ca.fdo.theta_bound, cb.fdo.theta_bound);
  num("controller.fdo.lyapunov_weight", ca.fdo.lyapunov_weight, cb.fdo.lyapunov_weight);
  num("controller.fdo.membership_width", ca.fdo.fuzzy.membership_width, cb.fdo.fuzzy.membership_width);
  num("controller.fdo.membership_spacing", ca.fdo.fuzzy.membership_spacing, cb.fdo.fuzzy.membership_spacing);
  if (a.controller_model_from_vessel != b.controller_model_from_vessel) out.push_back("controller_model_from_vessel");
  num("simulation.duration", a.simulation.duration, b.simulation.duration);
  num("simulation.step", a.simulation.step, b.simulation.step);
  num("simulation.converged_cross_track", a.simulation.converged_cross_track, b.simulation.converged_cross_track);
  num("simulation.stop_margin", a.simulation.stop_margin, b.simulation.stop_margin);
  num("output.interval", a.output.interval, b.output.interval);
  num("metrics.k", a.metrics.k, b.metrics.k);
  num("metrics.settling_time", a.metrics.settling_time, b.metrics.settling_time);
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + ' ';
  return s;
}

/// A valid scenario in which every field differs from the default, with awkward doubles.
Scenario everything_changed() {
  Scenario s;
  s.name = "odd: \"name\" # not a comment \\ tab\tnewline\nend";
  s.vessel.of<trackline::Nomoto>() = {-0.9, 0.4, 0.002, 6.5};
  s.vessel.of<trackline::Mariner>() = {7.0 + 1.0 / 3.0, 0.5, 0.1, 1.5};
  s.vessel.of<trackline::Container>() = {80.5, 0.2, 0.05, 2.0 / 3.0, 6.5};
  s.initial = {-12.25, 0.1 + 0.2, -1.0 / 3.0, 1e-300};
  s.disturbance.constant = -0.05;
  s.disturbance.sine = {{0.2, 0.1, 0.0}, {0.3, 0.3, -0.0}, {1e-7, 2.5, std::numbers::pi}};
  s.environment.current = {0.5, -2.0 / 3.0, 0.05, 0.1, 120.0, 7.0};
  s.environment.waves = {2.5, 0.8, 0.07, -0.5, 0.01 + 0.02, 9007199254740992.0};
  s.sensors.noise = {0.3, 0.002, 1e-4, 11.0};
  s.path.of<trackline::StraightLine>() = {10.0, -20.5, 0.7853981633974483};
  s.path.geo.frame = trackline::CoordinateFrame::ned;
  s.path.geo.origin = {63.4480 + 1.0 / 3e4, -10.41};
  s.rudder = {0.6108652381980153, 0.17453292519943295};  // infinity: see the round-trip cases
  s.controller.type = ControllerType::ndo_tlc;
  s.controller.gains = GainSource::given;
  s.controller.tlc.model = {0.65, 0.35, 0.0, 5.5};
  s.controller.tlc.k = 0.0071;
  s.controller.tlc.zeta = 0.9;
  s.controller.tlc.omega_n = 2.0;
  s.controller.tlc.sold.time_constant = 1.0 / 7.0;
  s.controller.tlc.sold_start = SoldStart::command;
  s.controller.tlc.sold_switch = trackline::SoldSwitch::restart;
  s.controller.tlc.command_we = 0.01;
  s.controller.connection = {trackline::HeadingSource::course, 0.04, 2.0};
  s.controller.ndo.gain = 1.5;
  s.controller.fdo = {4.0, 2500.0, 3.0, 2.0, {0.5, 0.2}};
  s.controller_model_from_vessel = false;
  s.simulation = {100.0, 0.02, 0.5};
  s.simulation.stop_margin = 12.5;  // stop stays duration: the scenario's path is a line, which never ends
  s.output.interval = 0.0;
  s.output.epoch = "2026-12-24T23:59:59Z";
  s.metrics.k = 0.0125;
  s.metrics.settling_time = 42.5;
  return s;
}

/// The ScenarioError that `text` (with `overrides`) raises; fails the test if none.
ScenarioError error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    (void)parse_scenario(text, "s.yaml", overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return ScenarioError("", 0, 0, "", "");
}

Scenario parsed(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return parse_scenario(text, "s.yaml", overrides).scenario;
}

std::filesystem::path source_dir() { return TRACKLINE_SOURCE_DIR; }

/// The line of `yaml` that starts with `prefix` (the first one).
std::string line_starting(const std::string& yaml, const std::string& prefix) {
  const std::size_t at = yaml.find("\n" + prefix);
  if (at == std::string::npos) return "(no line starts with '" + prefix + "')";
  return yaml.substr(at + 1, yaml.find('\n', at + 1) - at - 1);
}

// ---- defaults, empty and top level --------------------------------------------------------

TEST(ScenarioFile, OmittedKeysKeepTheLibraryDefaults) {
  const LoadedScenario loaded = parse_scenario("name: only-a-name\n", "s.yaml");
  EXPECT_EQ(loaded.scenario.name, "only-a-name");
  EXPECT_EQ(joined(differences(loaded.scenario, Scenario{}, false)), "");
  EXPECT_TRUE(loaded.warnings.empty());
}

TEST(ScenarioFile, EmptyFileIsAnError) {
  for (const std::string text : {"", "\n\n", "# only a comment\n", "~\n", "---\n"}) {
    const ScenarioError e = error_of(text);
    EXPECT_EQ(e.problem(), "empty scenario") << text;
    EXPECT_STREQ(e.what(), "s.yaml: empty scenario");
  }
}

TEST(ScenarioFile, TopLevelMustBeAMapping) {
  const ScenarioError list = error_of("- vessel\n- initial\n");
  EXPECT_NE(std::string(list.what()).find("top level must be a mapping, got a list"), std::string::npos) << list.what();
  EXPECT_EQ(list.line(), 1);
  const ScenarioError scalar = error_of("just text\n");
  EXPECT_NE(std::string(scalar.what()).find("top level must be a mapping"), std::string::npos) << scalar.what();
}

TEST(ScenarioFile, MoreThanOneDocumentIsAnError) {
  const ScenarioError e = error_of("name: a\n---\nname: b\n");
  EXPECT_EQ(e.line(), 2);  // the "---" that starts the second document
  EXPECT_NE(e.problem().find("more than one YAML document"), std::string::npos);
}

// ---- YAML syntax ------------------------------------------------------------------------------

TEST(ScenarioFile, SyntaxErrorsCarryOneBasedPositions) {
  // yaml-cpp reports the unterminated flow map at 0-based (2, 0): the start of line 3.
  const ScenarioError e = error_of("name: x\nvessel: {K: 1\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.key_path(), "");
  EXPECT_STREQ(e.what(), "s.yaml:3:1: end of map flow not found");
  // 0-based (0, 4) "illegal map value" -> 1:5.
  const ScenarioError value = error_of("a: b: c\n");
  EXPECT_EQ(value.line(), 1);
  EXPECT_EQ(value.column(), 5);
}

// ---- unknown keys ---------------------------------------------------------------------------

TEST(ScenarioFile, UnknownKeyWithHint) {
  const ScenarioError e = error_of("controller:\n  omgea_n: 3\n");
  EXPECT_STREQ(e.what(), "s.yaml:2:3: controller.omgea_n: unknown key (did you mean 'omega_n'?)");
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(e.key_path(), "controller.omgea_n");
}

TEST(ScenarioFile, UnknownKeyHintsAtEveryLevel) {
  struct Case {
    const char* text;
    const char* key_path;
    const char* hint;
  };
  for (const Case& c : {Case{"vesel: {K: 1}\n", "vesel", "vessel"},
                        Case{"vessel: {k: 1}\n", "vessel.k", "K"},  // case differs only
                        Case{"controller: {fdo: {epsilom: 1}}\n", "controller.fdo.epsilom", "epsilon"},
                        Case{"disturbance: {sine: [{amplitud: 1}]}\n", "disturbance.sine[0].amplitud", "amplitude"},
                        Case{"simulation: {stpe: 0.01}\n", "simulation.stpe", "step"}}) {
    const ScenarioError e = error_of(c.text);
    EXPECT_EQ(e.key_path(), c.key_path) << c.text;
    EXPECT_NE(e.problem().find(std::string("did you mean '") + c.hint + "'?"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, UnknownKeyWithoutHintListsTheValidKeys) {
  const ScenarioError e = error_of("vessel:\n  banana: 1\n");
  EXPECT_EQ(e.problem(), "unknown key (valid keys here: type, K, T, alpha, speed, mariner, container, otter)");
  EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos);
  // A one-letter key is not "close" to another one-letter key.
  EXPECT_EQ(std::string(error_of("initial: {q: 1}\n").what()).find("did you mean"), std::string::npos);
}

TEST(ScenarioFile, KeysMustBeNames) {
  const ScenarioError e = error_of("vessel:\n  ? [K, T]\n  : 1\n");
  EXPECT_NE(e.problem().find("a key must be a plain name"), std::string::npos) << e.what();
  EXPECT_EQ(e.key_path(), "vessel");
}

// ---- duplicates ------------------------------------------------------------------------------

TEST(ScenarioFile, DuplicateKeyNamesTheSecondOccurrence) {
  const ScenarioError e = error_of("vessel:\n  K: 1\n  T: 0.3\n  K: 2\n");
  EXPECT_STREQ(e.what(), "s.yaml:4:3: vessel.K: duplicate key (first given at line 2, column 3)");
  const ScenarioError top = error_of("vessel: {K: 1}\nname: a\nvessel: {T: 1}\n");
  EXPECT_EQ(top.line(), 3);
  EXPECT_EQ(top.column(), 1);
  EXPECT_EQ(top.key_path(), "vessel");
  const ScenarioError in_list = error_of("disturbance:\n  sine:\n    - {amplitude: 1, amplitude: 2}\n");
  EXPECT_EQ(in_list.key_path(), "disturbance.sine[0].amplitude");
  EXPECT_EQ(in_list.line(), 3);
}

// ---- types ------------------------------------------------------------------------------------

TEST(ScenarioFile, WrongTypesNameTheExpectedType) {
  struct Case {
    const char* text;
    const char* key_path;
    const char* expected;
    int line, column;
  };
  for (const Case& c : {
           Case{"vessel:\n  K: fast\n", "vessel.K", "expected a number, got 'fast'", 2, 6},
           Case{"vessel:\n  K: \"0.7\"\n", "vessel.K", "expected a number, got the quoted string \"0.7\"", 2, 6},
           Case{"vessel:\n  K: [1]\n", "vessel.K", "expected a number, got a list", 2, 6},
           Case{"vessel:\n  K: {a: 1}\n", "vessel.K", "expected a number, got a mapping", 2, 6},
           Case{"vessel:\n  K:\n", "vessel.K", "expected a number, got null", 2, 3},  // reported at the key
           Case{"vessel: !!str 5\n", "", "tags (!!str) are not supported", 1, 9},
           Case{"vessel: 5\n", "vessel", "expected a mapping, got '5'", 1, 9},
           Case{"vessel:\n", "vessel", "expected a mapping, got null", 1, 1},
           Case{"vessel: [1, 2]\n", "vessel", "expected a mapping, got a list", 1, 9},
           Case{"name: {a: 1}\n", "name", "expected a string, got a mapping", 1, 7},
           Case{"name: [a]\n", "name", "expected a string, got a list", 1, 7},
           Case{"controller: {type: [tlc]}\n", "controller.type", "expected a string, got a list", 1, 20},
           Case{"disturbance: {sine: 5}\n", "disturbance.sine", "expected a list, got '5'", 1, 21},
           Case{"disturbance: {sine: {amplitude: 1}}\n", "disturbance.sine", "expected a list, got a mapping", 1, 21},
           Case{"disturbance: {sine: [0.2]}\n", "disturbance.sine[0]", "expected a mapping, got '0.2'", 1, 22},
           Case{"vessel: {K: !!str 1}\n", "", "tags (!!str) are not supported", 1, 13},
       }) {
    const ScenarioError e = error_of(c.text);
    EXPECT_EQ(e.key_path(), c.key_path) << c.text;
    EXPECT_NE(e.problem().find(c.expected), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
  }
}

// One dialect in every reader (docs/reliability.md, section 11): a tag is refused, even one
// that agrees with the value, so that !!int 0.707 cannot mean 0.707 in one reader and an
// error in another.
TEST(ScenarioFile, ExplicitTagsAreRefused) {
  const ScenarioError e = error_of("vessel: {K: !!float 0.5, T: !!int 1}\n");
  EXPECT_EQ(e.problem(), "tags (!!float) are not supported; write the value without one");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 13);
}

TEST(ScenarioFile, AnyScalarIsAName) {
  EXPECT_EQ(parsed("name: 42\n").name, "42");
  EXPECT_EQ(parsed("name: 'quoted: yes'\n").name, "quoted: yes");
}

// ---- numbers ---------------------------------------------------------------------------------

TEST(ScenarioFile, YamlNumberSpellings) {
  const Scenario s = parsed("initial: {x: +1.5, y: -2e2, psi: .5, r: 1E-3}\nrudder: {max_angle: .inf, max_rate: .Inf}\n");
  EXPECT_EQ(s.initial.x, 1.5);
  EXPECT_EQ(s.initial.y, -200.0);
  EXPECT_EQ(s.initial.psi, 0.5);
  EXPECT_EQ(s.initial.r, 1e-3);
  EXPECT_EQ(s.rudder.max_angle, inf);
  EXPECT_EQ(s.rudder.max_rate, inf);
  // Correctly rounded: the same double as the C++ literal.
  EXPECT_EQ(parsed("controller: {k: 0.30000000000000004}\n").controller.tlc.k, 0.1 + 0.2);
}

TEST(ScenarioFile, NonYamlNumbersAreRefused) {
  for (const char* bad : {"inf", "nan", "0x10", "1_000", "1e", "--1", "1.2.3", "+.nan"}) {
    const ScenarioError e = error_of(std::string("vessel: {K: ") + bad + "}\n");
    EXPECT_EQ(e.key_path(), "vessel.K") << bad;
    EXPECT_NE(e.problem().find("expected a number"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of("vessel: {K: inf}\n").problem().find("YAML writes infinity as .inf"), std::string::npos);
  EXPECT_NE(error_of("vessel: {K: 1e400}\n").problem().find("out of range"), std::string::npos);
}

TEST(ScenarioFile, NonFiniteValuesParseAndAreThenRejectedWhereTheRuleSaysFinite) {
  const ScenarioError nan = error_of("name: x\nvessel:\n  K: .nan\n");
  EXPECT_EQ(nan.key_path(), "vessel.K");
  EXPECT_EQ(nan.line(), 3);
  EXPECT_EQ(nan.column(), 3);
  EXPECT_NE(nan.problem().find("must be finite"), std::string::npos) << nan.what();
  EXPECT_EQ(error_of("initial: {psi: -.inf}\n").key_path(), "initial.psi");
  EXPECT_EQ(error_of("rudder: {max_angle: -.inf}\n").key_path(), "rudder.max_angle");
  EXPECT_EQ(error_of("rudder: {max_rate: .nan}\n").key_path(), "rudder.max_rate");
}

// ---- validation ------------------------------------------------------------------------------

TEST(ScenarioFile, OutOfRangeValuesNameTheKeyPositionValueAndRule) {
  const ScenarioError e = error_of("controller:\n  fdo:\n    epsilon: -1\n");
  EXPECT_STREQ(e.what(), "s.yaml:3:5: controller.fdo.epsilon: -1 must be finite and > 0");
  EXPECT_EQ(e.key_path(), "controller.fdo.epsilon");

  const ScenarioError sine = error_of(
      "disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1}\n    - amplitude: .nan\n      frequency: 0.3\n");
  EXPECT_EQ(sine.key_path(), "disturbance.sine[1].amplitude");
  EXPECT_EQ(sine.line(), 4);
  EXPECT_EQ(sine.column(), 7);

  const ScenarioError step = error_of("simulation:\n  step: 0.5\n");
  EXPECT_EQ(step.key_path(), "simulation.step");
  EXPECT_EQ(step.line(), 2);
  EXPECT_NE(step.problem().find("0.5 must be <= "), std::string::npos) << step.what();
  EXPECT_NE(step.problem().find("RK4 stability bound"), std::string::npos) << step.what();
}

TEST(ScenarioFile, ValidationOfAKeyNotGivenPointsAtTheNearestGivenAncestor) {
  // simulation.step keeps its default 0.01 s, which a fast vessel makes too large: the
  // vessel's T, given in the file, is blamed at its line, not the step's default
  // (docs/reliability.md section 14; before, the "simulation:" key on line 2 was).
  const ScenarioError step = error_of("vessel: {T: 0.003}\nsimulation:\n  duration: 10\n");
  EXPECT_EQ(step.key_path(), "vessel.T");  // given in the file, over the default step
  EXPECT_EQ(step.line(), 1);
  const ScenarioError nowhere = error_of("name: x\n", {"output.interval=0.015"});
  EXPECT_EQ(nowhere.key_path(), "output.interval");
}

TEST(ScenarioFile, ObserversThatTheControllerTypeDoesNotUseAreValidatedToo) {
  // Scenario::validate only checks the observer that controller.type uses; the file must
  // stay valid under --set controller.type=...
  EXPECT_EQ(error_of("controller: {type: tlc, fdo: {epsilon: -1}}\n").key_path(), "controller.fdo.epsilon");
  EXPECT_EQ(error_of("controller: {type: fdo-tlc, ndo: {gain: 0}}\n").key_path(), "controller.ndo.gain");
}

// ---- controller type and SOLD start ---------------------------------------------------

TEST(ScenarioFile, ControllerTypes) {
  EXPECT_EQ(parsed("controller: {type: tlc}\n").controller.type, ControllerType::tlc);
  EXPECT_EQ(parsed("controller: {type: ndo-tlc}\n").controller.type, ControllerType::ndo_tlc);
  EXPECT_EQ(parsed("controller: {type: fdo-tlc}\n").controller.type, ControllerType::fdo_tlc);
  const ScenarioError e = error_of("controller:\n  type: pid\n");
  EXPECT_STREQ(e.what(), "s.yaml:2:9: controller.type: 'pid' is not one of tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid, alos-pid");
  EXPECT_NE(error_of("controller: {type: FDO_TLC}\n").problem().find("did you mean 'fdo-tlc'?"), std::string::npos);
}

TEST(ScenarioFile, SoldStart) {
  EXPECT_EQ(parsed("controller: {sold_start: command}\n").controller.tlc.sold_start, SoldStart::command);
  EXPECT_EQ(parsed("controller: {sold_start: output}\n").controller.tlc.sold_start, SoldStart::output);
  EXPECT_EQ(error_of("controller: {sold_start: zero}\n").problem(), "'zero' is not one of output, command");
}

// ---- warnings --------------------------------------------------------------------------------

// ---- units (core/quantity.hpp, docs/scenario-format.md "Units") ------------------------------

TEST(ScenarioFile, AnglesTakeDegreesInEverySpelling) {
  const double expected = 35.0 * (std::numbers::pi / 180.0);
  ASSERT_EQ(expected, 0.6108652381980153);  // math.radians(35): the spec's number, bit for bit
  for (const std::string value : {"35 deg", "35deg", "35°", "35 °", "35  \t deg", "\"35 deg\"", "'35°'", "+35 deg",
                                  "3.5e1 deg", "0.6108652381980153 rad", "0.6108652381980153rad"}) {
    const Scenario s = parsed("rudder:\n  max_angle: " + value + "\n");
    EXPECT_EQ(s.rudder.max_angle, expected) << value;
  }
  EXPECT_EQ(parsed("initial: {psi: -90 deg}\n").initial.psi, -std::numbers::pi / 2.0);
  EXPECT_EQ(parsed("path: {course: -45°}\n").path.of<trackline::StraightLine>().course,
            -45.0 * (std::numbers::pi / 180.0));
  // An angle rate takes deg/s, and a bare number stays in rad/s.
  EXPECT_EQ(parsed("rudder: {max_rate: 5 deg/s}\n").rudder.max_rate, 5.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(parsed("rudder: {max_rate: 5 °/s}\n").rudder.max_rate, 5.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(parsed("rudder: {max_rate: 0.1}\n").rudder.max_rate, 0.1);
  // Through --set, the same reads as a file.
  EXPECT_EQ(parsed("{}\n", {"rudder.max_angle=35 deg"}).rudder.max_angle, expected);
  EXPECT_EQ(parsed("{}\n", {"disturbance.sine=[{amplitude: 0.1, frequency: 0.1, phase: 180 deg}]"})
                .disturbance.sine.at(0)
                .phase,
            std::numbers::pi);
}

TEST(ScenarioFile, ValuesThatCannotBeRadiansAreRefusedWithTheDegrees) {
  const ScenarioError rudder = error_of("rudder:\n  max_angle: 35\n");
  EXPECT_EQ(rudder.key_path(), "rudder.max_angle");
  EXPECT_EQ(rudder.line(), 2);
  EXPECT_EQ(rudder.problem(),
            "35 cannot be radians: it must be finite and > 0 and <= π/2 rad or inf for no limit (a rudder turned "
            "beyond 90° steers the other way); write `35 deg` for degrees");
  // Each angle's bound is its table's range: a heading, a course, a phase within a full turn.
  struct Case {
    std::string text, key, suggestion;
  };
  for (const Case& c :
       {Case{"initial:\n  psi: 90\n", "initial.psi", "write `90 deg` for degrees"},
        Case{"path: {course: -45}\n", "path.course", "write `-45 deg` for degrees"},
        Case{"disturbance: {sine: [{amplitude: 0.1, frequency: 0.1, phase: 180}]}\n", "disturbance.sine[0].phase",
             "write `180 deg` for degrees"},
        Case{"environment: {current: {direction: 270}}\n", "environment.current.direction",
             "write `270 deg` for degrees"},
        Case{"sensors: {noise: {heading: 10}}\n", "sensors.noise.heading", "write `10 deg` for degrees"}}) {
    const ScenarioError e = error_of(c.text);
    EXPECT_EQ(e.key_path(), c.key) << c.text;
    EXPECT_NE(e.problem().find("cannot be radians: it must be finite"), std::string::npos) << e.what();
    EXPECT_TRUE(e.problem().ends_with(c.suggestion)) << e.what();
  }
  // Beyond what degrees could mean too: the plain range refusal, no suggestion.
  const ScenarioError huge = error_of("initial: {psi: 1e6}\n");
  EXPECT_EQ(huge.problem(), "1e+06 must be finite and >= -2π and <= 2π rad (more than a full turn)");
  // Given in degrees and still out of range: the range refusal, no second suggestion.
  EXPECT_EQ(error_of("rudder: {max_angle: 100 deg}\n").problem().find("write `"), std::string::npos);
  // From --set, placed at the override.
  const ScenarioError set = error_of("{}\n", {"rudder.max_angle=35"});
  EXPECT_EQ(set.file(), "--set rudder.max_angle=35");
  EXPECT_NE(set.problem().find("write `35 deg` for degrees"), std::string::npos);
  // An override that corrects the file's value is what counts.
  EXPECT_EQ(parsed("rudder: {max_angle: 35}\n", {"rudder.max_angle=35 deg"}).rudder.max_angle, 0.6108652381980153);
}

TEST(ScenarioFile, AUnitThatDoesNotFitIsRefused) {
  EXPECT_EQ(
      error_of("rudder: {max_angle: 35 m}\n").problem(),
      "'35 m': the unit m does not fit this key, whose unit is rad (write deg, ° or rad, or a bare number in rad)");
  EXPECT_EQ(error_of("rudder: {max_rate: 5 deg}\n").problem(),
            "'5 deg': the unit deg does not fit this key, whose unit is rad/s (write deg/s, °/s or rad/s, or a bare "
            "number in rad/s)");
  EXPECT_EQ(error_of("vessel: {speed: 3 deg}\n").problem(),
            "'3 deg': the unit deg does not fit this key, whose unit is m/s (write a bare number in m/s)");
  EXPECT_EQ(error_of("controller: {zeta: 1 deg}\n").problem(),
            "'1 deg': the unit deg does not fit this key, which has no unit (write a bare number)");
  const ScenarioError located = error_of("name: x\ninitial:\n  psi: 3 m\n");
  EXPECT_EQ(located.line(), 3);
  EXPECT_EQ(located.column(), 8);  // the value
  EXPECT_EQ(error_of("initial: {psi: nan deg}\n").problem(), "'nan deg': a number with a unit must be finite");
  EXPECT_EQ(error_of("initial: {psi: .inf deg}\n").problem(), "'.inf deg': a number with a unit must be finite");
  EXPECT_EQ(error_of("initial: {psi: 1e999 deg}\n").problem(), "'1e999' is out of range for a double");
  // A quoted bare number stays refused; a word is no number.
  EXPECT_NE(error_of("initial: {psi: \"35\"}\n").problem().find("write numbers without quotes"), std::string::npos);
  EXPECT_NE(error_of("initial: {psi: deg}\n").problem().find("expected a number"), std::string::npos);
  EXPECT_NE(error_of("initial: {psi: 35 deg deg}\n").problem().find("the unit deg deg does not fit"),
            std::string::npos);
}

TEST(ScenarioFile, TheWriterKeepsTheUnitAsGiven) {
  const std::string text =
      "initial: {psi: 30 deg}\npath: {course: -0.5}\nrudder: {max_angle: 35°, max_rate: 2.5 deg/s}\n"
      "disturbance: {sine: [{amplitude: 0.1, frequency: 0.1, phase: 0.1 deg}]}\n";
  const LoadedScenario loaded = parse_scenario(text, "s.yaml");
  for (const bool comments : {true, false}) {
    const std::string yaml = to_yaml(loaded.scenario, comments);
    EXPECT_NE(yaml.find("  psi: 30 deg"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("  course: -0.5"), std::string::npos) << yaml;  // bare stays bare
    EXPECT_NE(yaml.find("  max_angle: 35°"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("  max_rate: 2.5 deg/s"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("phase: 0.1 deg"), std::string::npos) << yaml;
    // Read back: the same doubles and the same spellings.
    const LoadedScenario back = parse_scenario(yaml, "resolved.yaml");
    EXPECT_EQ(joined(differences(back.scenario, loaded.scenario)), "") << yaml;
    EXPECT_EQ(back.scenario.given_units, loaded.scenario.given_units);
    EXPECT_EQ(to_yaml(back.scenario, comments), yaml);  // a fixed point
  }
  // A value changed after reading (or by a bare override) is written bare, in rad.
  Scenario changed = loaded.scenario;
  changed.rudder.max_angle = 0.5;
  EXPECT_NE(to_yaml(changed, false).find("  max_angle: 0.5\n"), std::string::npos);
  const LoadedScenario bare = parse_scenario(text, "s.yaml", {"initial.psi=0.25"});
  EXPECT_NE(to_yaml(bare.scenario, false).find("  psi: 0.25\n"), std::string::npos);
  EXPECT_FALSE(bare.scenario.given_units.contains("initial.psi"));
  // A replaced list item forgets its old item's units.
  const LoadedScenario item = parse_scenario(text, "s.yaml", {"disturbance.sine[0]={amplitude: 0.5, frequency: 0.2}"});
  EXPECT_FALSE(item.scenario.given_units.contains("disturbance.sine[0].phase"));
}

TEST(ScenarioFile, TheInitialHeadingWrapsWithinAFullTurn) {
  // |psi| in (pi, 2 pi]: the same heading, wrapped with a warning (docs/reliability.md 14).
  const LoadedScenario wrapped = parse_scenario("initial: {psi: 4}\n", "s.yaml");
  EXPECT_EQ(wrapped.scenario.initial.psi, std::remainder(4.0, 2.0 * std::numbers::pi));
  ASSERT_EQ(wrapped.warnings.size(), 1u);
  EXPECT_EQ(
      wrapped.warnings[0],
      "s.yaml:1:11: initial.psi: 4 rad is outside [-pi, pi]: wrapped to -2.2831853071795862 rad, the same heading "
      "(otherwise the vessel turns a full circle)");
  const LoadedScenario degrees = parse_scenario("initial: {psi: 270 deg}\n", "s.yaml");
  EXPECT_EQ(degrees.scenario.initial.psi, std::remainder(270.0 * (std::numbers::pi / 180.0), 2.0 * std::numbers::pi));
  EXPECT_EQ(degrees.warnings.size(), 1u);
  EXPECT_TRUE(parse_scenario("initial: {psi: 3.14, y: 900}\nrudder: {max_angle: .inf, max_rate: 10}\n", "s.yaml")
                  .warnings.empty());
}

// ---- overrides -------------------------------------------------------------------------------

TEST(ScenarioFile, OverridesApplyAfterTheFile) {
  const Scenario s = parsed("vessel: {K: 0.5}\ncontroller: {type: tlc}\n",
                            {"vessel.K=0.8", "controller.type=ndo-tlc", "name=from the command line",
                             "simulation={duration: 100}", " output.interval = 0.5"});
  EXPECT_EQ(s.vessel.of<trackline::Nomoto>().K, 0.8);
  EXPECT_EQ(s.controller.type, ControllerType::ndo_tlc);
  EXPECT_EQ(s.name, "from the command line");
  EXPECT_EQ(s.simulation.duration, 100.0);
  EXPECT_EQ(s.simulation.step, SimulationParams{}.step);  // a mapping value merges
  EXPECT_EQ(s.output.interval, 0.5);
}

TEST(ScenarioFile, AListOverrideReplacesTheList) {
  const Scenario s = parsed("disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1}\n    - {amplitude: 0.3, frequency: 0.3}\n",
                            {"disturbance.sine=[{amplitude: 0.4, frequency: 0.2, phase: 0}]"});
  ASSERT_EQ(s.disturbance.sine.size(), 1u);
  EXPECT_EQ(s.disturbance.sine[0].amplitude, 0.4);
  EXPECT_EQ(s.disturbance.sine[0].frequency, 0.2);
  EXPECT_TRUE(parsed("disturbance: {sine: [{amplitude: 1}]}\n", {"disturbance.sine=[]"}).disturbance.sine.empty());
}

TEST(ScenarioFile, AnIndexedOverrideChangesOneListItem) {
  const std::string file = "disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1}\n    - {amplitude: 0.3, frequency: 0.3, phase: 1}\n";
  const Scenario s = parsed(file, {"disturbance.sine[1].amplitude=0.5"});
  ASSERT_EQ(s.disturbance.sine.size(), 2u);
  EXPECT_EQ(s.disturbance.sine[0].amplitude, 0.2);
  EXPECT_EQ(s.disturbance.sine[1].amplitude, 0.5);
  EXPECT_EQ(s.disturbance.sine[1].frequency, 0.3);
  EXPECT_EQ(s.disturbance.sine[1].phase, 1.0);
  const Scenario whole = parsed(file, {"disturbance.sine[0]={amplitude: 0.9, frequency: 0.4}"});
  EXPECT_EQ(whole.disturbance.sine[0].amplitude, 0.9);
  EXPECT_EQ(whole.disturbance.sine[0].phase, 0.0);  // an item value replaces the item
  // ... so an item without its frequency is refused (docs/reliability.md section 14).
  EXPECT_EQ(error_of(file, {"disturbance.sine[0]={amplitude: 0.9}"}).key_path(), "disturbance.sine[0].frequency");

  EXPECT_STREQ(error_of(file, {"disturbance.sine[2].amplitude=1"}).what(),
               "--set disturbance.sine[2].amplitude=1: disturbance.sine[2]: index out of range: the list has 2 item(s)");
  EXPECT_EQ(error_of(file, {"disturbance.sine[0].amplitdue=1"}).problem(), "unknown key (did you mean 'amplitude'?)");
  EXPECT_EQ(error_of(file, {"vessel[0].K=1"}).problem(), "is not a list, so it takes no [index]");
  EXPECT_EQ(error_of(file, {"disturbanse.sine[0].amplitude=1"}).problem(), "unknown key (did you mean 'disturbance'?)");
  EXPECT_NE(error_of(file, {"disturbance.sine[x].amplitude=1"}).problem().find("not key[index]"), std::string::npos);
  EXPECT_EQ(error_of(file, {"disturbance.sine[1].frequency=-1"}).key_path(), "disturbance.sine[1].frequency");
}

// An indexed override reads the value onto item i alone (Reader::indexed), through the same
// reads as a file: a key below the item keeps the item's other keys and what is known of them
// (their positions, their warnings); the item given whole replaces it and forgets them.
TEST(ScenarioFile, AnIndexedOverrideReadsOntoTheItemAlone) {
  const std::string file =
      "disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1, phase: 200 deg}\n"
      "    - {amplitude: 0.3, frequency: 0.3}\n";
  // A key of the item: the neighbour keeps its value and the unit it was given in.
  const LoadedScenario key = parse_scenario(file, "s.yaml", {"disturbance.sine[1].phase=0.5"});
  EXPECT_EQ(key.scenario.disturbance.sine[0].phase, 200.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(key.scenario.disturbance.sine[1].phase, 0.5);
  EXPECT_EQ(key.scenario.disturbance.sine[1].amplitude, 0.3);
  EXPECT_TRUE(key.scenario.given_units.contains("disturbance.sine[0].phase"));
  // The whole item: its old phase (and its unit) is gone.
  const LoadedScenario whole =
      parse_scenario(file, "s.yaml", {"disturbance.sine[0]={amplitude: 0.5, frequency: 0.2}"});
  EXPECT_EQ(whole.scenario.disturbance.sine[0].phase, 0.0);
  EXPECT_EQ(whole.scenario.disturbance.sine[1].amplitude, 0.3);
  EXPECT_TRUE(whole.scenario.given_units.empty());
  // ... and what the replacing item leaves out is missing, blamed on the override.
  EXPECT_STREQ(error_of(file, {"disturbance.sine[0]={amplitude: 0.5}"}).what(),
               "--set disturbance.sine[0]={amplitude: 0.5}: disturbance.sine[0].frequency: is missing: without it "
               "the item is the constant amplitude * sin(phase), not a sine wave (give it, or remove the item)");
  // A key given to one item does not complete another that the file left incomplete.
  const ScenarioError incomplete = error_of("disturbance: {sine: [{amplitude: 1}, {amplitude: 1, frequency: 1}]}\n",
                                            {"disturbance.sine[1].amplitude=2"});
  EXPECT_EQ(incomplete.key_path(), "disturbance.sine[0].frequency");
  EXPECT_EQ(incomplete.file(), "s.yaml");
  // Later overrides see the item as the earlier ones left it.
  const Scenario patched =
      parsed(file, {"disturbance.sine[0]={amplitude: 1, frequency: 2}", "disturbance.sine[0].phase=0.25"});
  EXPECT_EQ(patched.disturbance.sine[0].amplitude, 1.0);
  EXPECT_EQ(patched.disturbance.sine[0].frequency, 2.0);
  EXPECT_EQ(patched.disturbance.sine[0].phase, 0.25);
}

TEST(ScenarioFile, AnIndexedOverrideSetsOnePointOrOneCoordinate) {
  const std::string route = "path:\n  type: waypoints\n  points: [[0, 0], [400, 0], [400, 100]]\n";
  const Scenario s = parsed(route, {"path.points[1]=[600, -5]"});
  const std::vector<std::array<double, 2>> expected{{0.0, 0.0}, {600.0, -5.0}, {400.0, 100.0}};
  EXPECT_EQ(s.path.of<trackline::WaypointRoute>().points, expected);
  const std::string circle = "path: {type: circle, center: [0, 400], radius: 400}\n";
  const std::array<double, 2> moved{0.0, -7.0};
  EXPECT_EQ(parsed(circle, {"path.center[1]=-7"}).path.of<trackline::CirclePath>().center, moved);

  EXPECT_STREQ(error_of(route, {"path.points[3]=[1, 2]"}).what(),
               "--set path.points[3]=[1, 2]: path.points[3]: index out of range: the list has 3 item(s)");
  EXPECT_STREQ(error_of(route, {"path.points[1]=600"}).what(),
               "--set path.points[1]=600: path.points[1]: expected a point [x, y], got '600'");
  EXPECT_STREQ(error_of(route, {"path.points[1]=[a, 0]"}).what(),
               "--set path.points[1]=[a, 0]: path.points[1][0]: expected a number, got 'a'");
  EXPECT_STREQ(error_of(route, {"path.points[1].x=3"}).what(),
               "--set path.points[1].x=3: path.points[1]: expected a point [x, y], got a mapping");
  EXPECT_STREQ(error_of(circle, {"path.center[2]=5"}).what(),
               "--set path.center[2]=5: path.center[2]: index out of range: the list has 2 item(s)");
  EXPECT_STREQ(error_of(circle, {"path.center[0]=.inf"}).what(),
               "--set path.center[0]=.inf: path.center[0]: inf must be finite");
}

TEST(ScenarioFile, AnIndexedOverrideNamesTheKeyThatCannotTakeIt) {
  const std::string file = "disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: 0.1}\n";
  const auto what = [&](const std::string& override_text) { return std::string(error_of(file, {override_text}).what()); };
  EXPECT_EQ(what("disturbance.sin[0].amplitude=1"),
            "--set disturbance.sin[0].amplitude=1: disturbance.sin: unknown key (did you mean 'sine'?)");
  EXPECT_EQ(what("controller.fdo.foo[0]=1"),
            "--set controller.fdo.foo[0]=1: controller.fdo.foo: unknown key (valid keys here: epsilon, beta, "
            "theta_bound, lyapunov_weight, membership_width, membership_spacing)");
  EXPECT_EQ(what("vessel.K.x[0]=1"), "--set vessel.K.x[0]=1: vessel.K: is not a mapping, so it has no key 'x'");
  EXPECT_EQ(what("disturbance.sine.amplitude[0]=1"),
            "--set disturbance.sine.amplitude[0]=1: disturbance.sine: is not a mapping, so it has no key 'amplitude'");
  EXPECT_EQ(what("controller.fdo.beta[0].x=1"),
            "--set controller.fdo.beta[0].x=1: controller.fdo.beta: is not a list, so it takes no [index]");
  EXPECT_EQ(what("disturbance[0]=1"), "--set disturbance[0]=1: disturbance: is not a list, so it takes no [index]");
  EXPECT_EQ(what("disturbance.sine[0]=3"), "--set disturbance.sine[0]=3: disturbance.sine[0]: expected a mapping, got '3'");
  EXPECT_EQ(what("disturbance.sine[0].amplitude.x=1"),
            "--set disturbance.sine[0].amplitude.x=1: disturbance.sine[0].amplitude: expected a number, got a mapping");
  EXPECT_EQ(std::string(error_of("name: x\n", {"disturbance.sine[0].amplitude=1"}).what()),
            "--set disturbance.sine[0].amplitude=1: disturbance.sine[0]: index out of range: the list has 0 item(s)");
}

TEST(ScenarioFile, OverrideErrorsAreAsPreciseAsFileErrors) {
  const ScenarioError unknown = error_of("name: x\n", {"controller.omgea_n=3"});
  EXPECT_STREQ(unknown.what(), "--set controller.omgea_n=3: controller.omgea_n: unknown key (did you mean 'omega_n'?)");
  EXPECT_EQ(unknown.file(), "--set controller.omgea_n=3");
  EXPECT_EQ(unknown.line(), 0);

  EXPECT_STREQ(error_of("name: x\n", {"vessel.K"}).what(), "--set vessel.K: expected key.path=value");
  EXPECT_STREQ(error_of("name: x\n", {"=3"}).what(), "--set =3: expected key.path=value, got no key path");
  EXPECT_EQ(error_of("name: x\n", {"vessel..K=1"}).problem(), "empty key in the key path");
  EXPECT_NE(error_of("name: x\n", {"vessel.K=[1,"}).problem().find("the value is not valid YAML"), std::string::npos);
  EXPECT_STREQ(error_of("name: x\n", {"vessel.T=-1"}).what(), "--set vessel.T=-1: vessel.T: -1 must be finite and > 0 and <= 10000 s (T < 0 is a course-unstable vessel and not supported: its yaw mode grows as exp(-t/T) whenever the rudder saturates)");
  EXPECT_EQ(error_of("name: x\n", {"vessel.K=abc"}).problem(), "expected a number, got 'abc'");
  EXPECT_EQ(error_of("name: x\n", {"vessel.K="}).problem(), "expected a number, got null (an empty value)");
  EXPECT_EQ(error_of("name: x\n", {"vessel=3"}).problem(), "expected a mapping, got '3'");
  EXPECT_NE(error_of("name: x\n", {"controller.type=pid"}).problem().find("tlc, ndo-tlc, fdo-tlc"), std::string::npos);
}

TEST(ScenarioFile, AValueTheOverrideReplacedIsNoLongerBlamed) {
  // The file's bad epsilon is replaced by a good one: no error.
  EXPECT_EQ(parsed("controller: {fdo: {epsilon: -1}}\n", {"controller.fdo.epsilon=2"}).controller.fdo.epsilon, 2.0);
  // The override's bad value is blamed on the override, not on the file's line.
  EXPECT_EQ(error_of("controller: {fdo: {epsilon: 2}}\n", {"controller.fdo.epsilon=-1"}).file(),
            "--set controller.fdo.epsilon=-1");
}

// ---- the design model ------------------------------------------------------------------------

TEST(ScenarioFile, OmittedDesignModelEqualsTheVesselAfterOverrides) {
  const LoadedScenario loaded = parse_scenario("vessel: {K: 0.5}\n", "s.yaml", {"vessel.K=0.8", "vessel.speed=4"});
  const Scenario& s = loaded.scenario;
  EXPECT_TRUE(s.controller_model_from_vessel);
  EXPECT_EQ(s.controller.tlc.model.K, 0.8);
  EXPECT_EQ(s.controller.tlc.model.speed, 4.0);
  EXPECT_EQ(s.controller.tlc.model.T, s.vessel.of<trackline::Nomoto>().T);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_EQ(loaded.notes[0],
            "controller.model omitted: the design model equals the vessel (K=0.8, T=0.332, alpha=0.001, speed=4)");
}

// A vessel whose design model is not itself says where it comes from (the Otter: SIMotter's).
TEST(ScenarioFile, OmittedDesignModelOfTheOtterIsSimOttersModel) {
  const LoadedScenario loaded = parse_scenario("vessel: {type: otter}\n", "s.yaml", {});
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_EQ(loaded.notes[0].rfind("controller.model omitted: the design model is SIMotter's for the Otter (T = 1 s, "
                                  "K = 1/M66 with the payload at the origin) (K=0.024695169007562898, T=1, alpha=0, ",
                                  0),
            0u)
      << loaded.notes[0];
  EXPECT_TRUE(loaded.scenario.controller_model_from_vessel);
}

TEST(ScenarioFile, PartlyGivenDesignModelTakesTheRestFromTheVessel) {
  const LoadedScenario loaded =
      parse_scenario("vessel: {K: 0.9, T: 0.4}\ncontroller:\n  model: {K: 0.65, speed: 4.5}\n", "s.yaml");
  const NomotoParams& m = loaded.scenario.controller.tlc.model;
  EXPECT_FALSE(loaded.scenario.controller_model_from_vessel);
  EXPECT_EQ(m.K, 0.65);
  EXPECT_EQ(m.T, 0.4);
  EXPECT_EQ(m.alpha, 0.001);
  EXPECT_EQ(m.speed, 4.5);
  ASSERT_EQ(loaded.notes.size(), 1u);
  EXPECT_EQ(loaded.notes[0], "controller.model.T, controller.model.alpha omitted: taken from the vessel (T=0.4, alpha=0.001)");
}

TEST(ScenarioFile, FullyGivenDesignModelIsKept) {
  const LoadedScenario loaded = parse_scenario(
      "controller:\n  model: {K: 0.65, T: 0.3, alpha: 0, speed: 5}\n", "s.yaml", {"vessel.K=0.8"});
  EXPECT_FALSE(loaded.scenario.controller_model_from_vessel);
  EXPECT_EQ(loaded.scenario.controller.tlc.model.K, 0.65);
  EXPECT_EQ(loaded.scenario.controller.tlc.model.alpha, 0.0);
  EXPECT_TRUE(loaded.notes.empty());
  // An override can give the model, too.
  EXPECT_FALSE(parsed("name: x\n", {"controller.model.K=0.6"}).controller_model_from_vessel);
  // An invalid design model is reported at its own key.
  EXPECT_EQ(error_of("controller:\n  model: {T: -1}\n").key_path(), "controller.model.T");
}

// ---- load_scenario --------------------------------------------------------------------------

TEST(ScenarioFile, MissingOrUnreadableFiles) {
  const std::filesystem::path missing = std::filesystem::temp_directory_path() / "trackline-no-such-scenario.yaml";
  try {
    (void)load_scenario(missing);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read scenario '" + missing.string() + "': No such file or directory");
  }
  const std::filesystem::path directory = std::filesystem::temp_directory_path();
  try {
    (void)load_scenario(directory);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read scenario '" + directory.string() + "': Is a directory");
  }
}

TEST(ScenarioFile, LoadUsesThePathInMessages) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "trackline-test-bad-scenario.yaml";
  {
    std::ofstream out(file);
    out << "name: x\nvessel:\n  K: 1\n  speed: -5\n";
  }
  try {
    (void)load_scenario(file, {"vessel.K=2"});
    FAIL() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":4:3: vessel.speed: -5 must be finite and >= 0.001 m/s (1 mm/s, below "
                                     "any vessel's steerage way: the path kinematics scale with the speed, so a slower "
                                     "vessel does not move and a run from the line reads as converged)");
  }
  std::filesystem::remove(file);
}

// ---- writers ----------------------------------------------------------------------------------

TEST(ScenarioFile, TheComparisonHelperSeesEveryField) {
  // Guards the round-trip tests below: every compared field is changed in everything_changed().
  const std::vector<std::string> changed = differences(everything_changed(), Scenario{});
  EXPECT_EQ(changed.size(), 76u) << joined(changed);  // 75 fields + the sine list's length
}

TEST(ScenarioFile, ToYamlRoundTripsExactly) {
  Scenario from_vessel = everything_changed();
  from_vessel.controller.tlc.model = from_vessel.vessel.of<trackline::Nomoto>();
  from_vessel.controller_model_from_vessel = true;
  for (const Scenario& original : {everything_changed(), from_vessel, Scenario{}, paper::case_scenario(3, ControllerType::tlc)}) {
    for (const bool comments : {true, false}) {
      const std::string yaml = to_yaml(original, comments);
      const LoadedScenario back = parse_scenario(yaml, "resolved.yaml");
      EXPECT_EQ(joined(differences(back.scenario, original)), "") << yaml;
      EXPECT_EQ(to_yaml(back.scenario, comments), yaml);  // a fixed point
    }
  }
}

TEST(ScenarioFile, ToYamlCommentsEveryKey) {
  const std::string yaml = to_yaml(everything_changed(), true);
  std::istringstream lines(yaml);
  int keys = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line.front() == '#') continue;
    ++keys;
    EXPECT_NE(line.find(" # "), std::string::npos) << "uncommented: " << line;
  }
  EXPECT_EQ(keys, 145);  // the name, 11 sections, 13 subsections, the sine list and 119 values
  // The design model is written out, and a changed value names its default.
  EXPECT_EQ(line_starting(yaml, "    K: 0.65").substr(36), "# [1/s] rudder gain K (default 0.707: paper section 5)");
  EXPECT_EQ(line_starting(yaml, "    - amplitude: 0.2").substr(36), "# [rad/s²] amplitude A");
  EXPECT_EQ(line_starting(yaml, "  k: 0.0071").substr(36),
            "# [1/m] guidance gain k of w_e = ψ + atan(k y), M5 (default 0.005: paper section 5)");
}

TEST(ScenarioFile, ToYamlWithoutCommentsHasNone) {
  Scenario s;
  s.name = "plain";
  EXPECT_EQ(to_yaml(s, false).find('#'), std::string::npos);
  EXPECT_EQ(to_yaml(s, false).rfind("name: \"plain\"\nvessel:\n  type: nomoto\n  K: 0.707\n", 0), 0u) << to_yaml(s, false);
}

TEST(ScenarioFile, DefaultsParseBackToTheLibraryDefaults) {
  for (const ControllerType type : {ControllerType::tlc, ControllerType::ndo_tlc, ControllerType::fdo_tlc}) {
    const std::string yaml = defaults_yaml(type);
    const LoadedScenario loaded = parse_scenario(yaml, "defaults.yaml");
    Scenario expected;
    expected.controller.type = type;
    EXPECT_EQ(joined(differences(loaded.scenario, expected)), "") << yaml;
    EXPECT_TRUE(loaded.warnings.empty());
    EXPECT_NE(yaml.find("  type: " + std::string(to_string(type)) + " "), std::string::npos);
  }
}

TEST(ScenarioFile, DefaultsCiteTheirSources) {
  const std::string yaml = defaults_yaml(ControllerType::fdo_tlc);
  const auto line_of = [&](const std::string& prefix) { return line_starting(yaml, prefix); };
  EXPECT_NE(line_of("  K: 0.707").find("(paper section 5)"), std::string::npos);
  EXPECT_NE(line_of("  speed: 5").find("(paper Table 1)"), std::string::npos);
  EXPECT_NE(line_of("  y: 300").find("(paper Table 1)"), std::string::npos);
  EXPECT_NE(line_of("  sold_time_constant: 2.3885").find("(calibrated to Table 2: 3 atan(1.5) T_s² = 16.82)"), std::string::npos);
  EXPECT_NE(line_of("  duration: 520").find("(calibrated to Table 2)"), std::string::npos);
  EXPECT_NE(line_of("  omega_n: 3").find("for NDO-TLC calibrated to Table 2"), std::string::npos);
  EXPECT_NE(line_of("    epsilon: 1.6").find("calibrated to Table 2"), std::string::npos);
  EXPECT_NE(line_of("    theta_bound: 10").find("not in the paper; never acts in the paper's cases"), std::string::npos);
  EXPECT_NE(line_of("    beta: 1000").find("(paper section 5)"), std::string::npos);
  // The design model is shown, commented out, because it is taken from the vessel.
  EXPECT_NE(yaml.find("  # model:"), std::string::npos);
  EXPECT_NE(yaml.find("  #   K: 0.707"), std::string::npos);
  EXPECT_EQ(yaml.rfind("# trackline scenario", 0), 0u);
}

/// Every key path below `node`, list items as "[i]" (from their first item).
void collect_key_paths(const YAML::Node& node, const std::string& path, std::vector<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = path.empty() ? entry.first.Scalar() : path + "." + entry.first.Scalar();
      out.push_back(key);
      collect_key_paths(entry.second, key, out);
    }
  } else if (node.IsSequence() && node.size() > 0) {
    collect_key_paths(node[0], path + "[i]", out);
  }
}

TEST(ScenarioFile, EveryKeyIsDocumented) {
  std::ifstream in(source_dir() / "docs" / "scenario-format.md");
  ASSERT_TRUE(in) << "docs/scenario-format.md";
  const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::vector<std::string> paths;
  collect_key_paths(YAML::Load(to_yaml(everything_changed(), false)), "", paths);
  EXPECT_EQ(paths.size(), 139u);  // every key path of the written file (the Otter's section: 9, the spline's points: 1,
                                  // the speed controller's: 4, the reference's at_max_rate: 1, the metrics'
                                  // oscillation: 3, controller.gains: 1, simulation.stop and stop_margin: 2,
                                  // path.frame, origin and file: 3, output.epoch: 1)
  for (const std::string& path : paths) EXPECT_NE(doc.find("`" + path + "`"), std::string::npos) << path;
}

// ---- the shipped paper scenarios --------------------------------------------------------------

TEST(ScenarioFile, ShippedPaperCasesEqualTheLibraryCases) {
  for (int paper_case = 1; paper_case <= paper::case_count; ++paper_case) {
    const std::filesystem::path file = source_dir() / "scenarios" / ("paper-case" + std::to_string(paper_case) + ".yaml");
    EXPECT_EQ(load_scenario(file).scenario.controller.type, ControllerType::fdo_tlc) << file;
    for (const ControllerType type : paper::table2_controllers) {
      const LoadedScenario loaded = load_scenario(file, {"controller.type=" + std::string(to_string(type))});
      EXPECT_TRUE(loaded.warnings.empty()) << file;
      EXPECT_EQ(loaded.scenario.name, "paper-case" + std::to_string(paper_case));
      EXPECT_EQ(joined(differences(loaded.scenario, paper::case_scenario(paper_case, type), false)), "")
          << file << " with " << to_string(type);
    }
  }
}

TEST(ScenarioFile, ShippedPrintedCase3EqualsTheLibraryPrintedCase) {
  const std::filesystem::path file = source_dir() / "scenarios" / "paper-printed-case3.yaml";
  for (const ControllerType type : paper::table2_controllers) {
    std::vector<std::string> overrides{"controller.type=" + std::string(to_string(type))};
    if (type == ControllerType::ndo_tlc) overrides.emplace_back("controller.omega_n=2");  // as the file says
    const Scenario s = load_scenario(file, overrides).scenario;
    EXPECT_EQ(s.controller.fdo.epsilon, 4.0);
    EXPECT_EQ(joined(differences(s, paper::case_scenario(3, type, paper::ParameterSet::printed), false)), "")
        << "with " << to_string(type);
  }
}

// ---- the route's size limit (docs/scenario-format.md, issue 21 item 6) -------------------------

/// The smallest route file with `n` points: 7 values besides the 3 of each point.
std::string route_of(std::size_t n) {
  std::string text = "path:\n  type: waypoints\n  points: [";
  for (std::size_t i = 0; i < n; ++i) text += (i == 0 ? "[" : ", [") + std::to_string(i) + ", 0]";
  return text + "]\n";
}

TEST(ScenarioFile, ARouteHoldsAtMostTheDocumentedPoints) {
  // floor((scenario_max_values - 7) / 3) = 33,331, as docs/scenario-format.md states.
  constexpr std::size_t documented = 33'331;
  static_assert((scenario_max_values - 7) / 3 == documented);
  EXPECT_EQ(parse_scenario(route_of(documented), "route.yaml").scenario.path.of<trackline::WaypointRoute>().points.size(), documented);
  const ScenarioError e = error_of(route_of(documented + 1));
  EXPECT_NE(std::string(e.what()).find("more than 100000 values"), std::string::npos) << e.what();
}

// ---- every independent error at once (reader_error.hpp, scenario_max_errors) ----------------

/// "line:col key.path" of each error, for comparing a whole list at once.
std::vector<std::string> positions_of(const ScenarioError& e) {
  std::vector<std::string> out;
  for (const ScenarioProblem& p : e.errors())
    out.push_back(std::to_string(p.line) + ':' + std::to_string(p.column) + ' ' + p.key_path);
  return out;
}

TEST(ScenarioErrors, IndependentMistakesInDifferentSectionsAreReportedTogether) {
  // An out-of-range value, an unknown key with a typo, a bare angle out of range (degrees
  // meant) and a wrong type: the out-of-range ones are found after the others (the range
  // pass), yet listed in line order.
  const ScenarioError e = error_of(
      "vessel:\n  T: -1\n"
      "controller:\n  omgea_n: 3\n"
      "initial:\n  psi: 35\n"
      "simulation:\n  duration: [1, 2]\n");
  EXPECT_EQ(positions_of(e), (std::vector<std::string>{"2:3 vessel.T", "4:3 controller.omgea_n", "6:3 initial.psi",
                                                       "8:13 simulation.duration"}));
  EXPECT_EQ(e.error_count(), 4u);
  ASSERT_EQ(e.errors().size(), 4u);
  EXPECT_NE(e.errors()[0].problem.find("-1 must be finite and > 0"), std::string::npos) << e.errors()[0].problem;
  EXPECT_EQ(e.errors()[1].problem, "unknown key (did you mean 'omega_n'?)");
  EXPECT_NE(e.errors()[2].problem.find("write `35 deg` for degrees"), std::string::npos) << e.errors()[2].problem;
  EXPECT_EQ(e.errors()[3].problem, "expected a number, got a list");
  // The accessors and what() are the first error's; report() has every line and the count.
  EXPECT_EQ(e.key_path(), "vessel.T");
  EXPECT_EQ(e.line(), 2);
  const std::string first = e.what();
  EXPECT_TRUE(first.starts_with("s.yaml:2:3: vessel.T: -1 must be")) << first;
  EXPECT_EQ(first.find('\n'), std::string::npos);
  const std::string report = e.report();
  EXPECT_TRUE(report.starts_with(first + "\ns.yaml:4:3: controller.omgea_n: unknown key")) << report;
  EXPECT_TRUE(report.ends_with("\ns.yaml:8:13: simulation.duration: expected a number, got a list\n4 errors"))
      << report;
}

TEST(ScenarioErrors, OnlyValuesOutOfRangeAreReportedTogetherBeforeTheRules) {
  // No error of the reader itself: resolve() finds both, before any rule across keys.
  const ScenarioError e = error_of("vessel:\n  T: -1\n  K: 0\nsimulation:\n  step: -0.1\n");
  EXPECT_EQ(positions_of(e), (std::vector<std::string>{"2:3 vessel.T", "3:3 vessel.K", "5:3 simulation.step"}));
  // One such value reads exactly as the rules word it (what() unchanged by the range pass).
  const ScenarioError one = error_of("vessel:\n  T: -1\n");
  EXPECT_EQ(one.errors().size(), 1u);
  EXPECT_EQ(one.report(), std::string(one.what()));
}

TEST(ScenarioErrors, AValueOutOfRangeThatALaterSetReplacesIsNotAnError) {
  // The range pass judges the values the rules would: a sweep's template may hold a value
  // its cases replace.
  ScenarioTemplate base("vessel:\n  T: -1\n", "s.yaml");
  EXPECT_THROW((void)base.resolve(), ScenarioError);
  EXPECT_EQ(base.set(base.key("vessel.T"), 0.4).resolve().scenario.vessel.of<trackline::Nomoto>().T, 0.4);
}

TEST(ScenarioErrors, TwentyFiveMistakesShowTheFirstTwentyAndTheCount) {
  std::string text;
  for (int i = 0; i < 25; ++i) text += "nmae" + std::to_string(i) + ": x\n";
  const ScenarioError e = error_of(text);
  EXPECT_EQ(e.error_count(), 25u);
  ASSERT_EQ(e.errors().size(), scenario_max_errors);
  for (std::size_t i = 0; i < e.errors().size(); ++i) {
    EXPECT_EQ(e.errors()[i].line, static_cast<int>(i) + 1);
    EXPECT_EQ(e.errors()[i].key_path, "nmae" + std::to_string(i));
  }
  const std::string report = e.report();
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), 20);
  EXPECT_TRUE(report.ends_with("\nfirst 20 of 25 errors shown")) << report;
}

TEST(ScenarioErrors, AnErrorListIsCutToTheLimitAndCountsAll) {
  std::vector<ScenarioProblem> problems;
  for (int i = 1; i <= 25; ++i) problems.push_back({"f.yaml", i, 1, "k" + std::to_string(i), "bad"});
  const ScenarioError e(problems, 0);  // `found` below the list's size: the list counts
  EXPECT_EQ(e.errors().size(), scenario_max_errors);
  EXPECT_EQ(e.error_count(), 25u);
  EXPECT_STREQ(e.what(), "f.yaml:1:1: k1: bad");
  EXPECT_TRUE(e.report().ends_with("f.yaml:20:1: k20: bad\nfirst 20 of 25 errors shown")) << e.report();
}

TEST(ScenarioErrors, ASyntaxErrorIsTheOneError) {
  // The unknown key before it is not reported: nothing of a file that is not YAML is read.
  const ScenarioError e = error_of("vessel:\n  Tt: 1\nname: x\nvessel: {K: 1\n");
  EXPECT_EQ(e.errors().size(), 1u);
  EXPECT_EQ(e.error_count(), 1u);
  EXPECT_STREQ(e.what(), "s.yaml:5:1: end of map flow not found");
}

TEST(ScenarioErrors, ABadTypeIsItsSectionsOneError) {
  // vessel.type decides what the section's other keys mean: they are not read after a bad
  // one, so neither the range of K nor the unknown key below it is reported against the
  // wrong part; other sections still are.
  const ScenarioError e = error_of("vessel:\n  K: -1\n  type: nomotto\n  bogus: 2\ninitial:\n  psii: 0\n");
  EXPECT_EQ(positions_of(e), (std::vector<std::string>{"3:9 vessel.type", "6:3 initial.psii"}));
  EXPECT_EQ(e.errors()[0].problem,
            "'nomotto' is not one of nomoto, mariner, container, otter (did you mean 'nomoto'?)");
  // Alone, it is the one error, whatever its section holds besides.
  const ScenarioError alone = error_of("path:\n  type: line2\n  heading: 400\n  bogus: 1\n  points: 3\n");
  EXPECT_EQ(positions_of(alone), (std::vector<std::string>{"2:9 path.type"}));
  EXPECT_EQ(alone.error_count(), 1u);
  EXPECT_EQ(alone.report(), std::string(alone.what()));
}

TEST(ScenarioErrors, EachListItemAndEachOverrideIsReadOnItsOwn) {
  const ScenarioError e = error_of(
      "disturbance:\n  sine:\n    - {amplitude: 1, frequncy: 2}\n    - 3\n    - {amplitude: x, frequency: 1}\n",
      {"vessel.Tx=1", "vessel", "controller.k=abc"});
  EXPECT_EQ(positions_of(e), (std::vector<std::string>{"3:22 disturbance.sine[0].frequncy", "4:7 disturbance.sine[1]",
                                                       "5:19 disturbance.sine[2].amplitude", "0:0 vessel.Tx", "0:0 ",
                                                       "0:0 controller.k"}));
  // The overrides after the file's errors, in the order given.
  EXPECT_EQ(e.errors()[3].file, "--set vessel.Tx=1");
  EXPECT_EQ(e.errors()[4].file, "--set vessel");
  EXPECT_EQ(e.errors()[5].file, "--set controller.k=abc");
}

}  // namespace test_scenario_file
}  // namespace trackline::io
