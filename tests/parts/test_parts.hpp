#pragma once
// Test-only parts, one of each kind, added to the registries by the test build of
// tests/parts/CMakeLists.txt (TRACKLINE_TEST_PARTS names this header; the registry lines in
// plant/vessel_type.hpp, guidance/path_params.hpp and control/controller.hpp append the
// classes below). They show what adding a part takes: this header, tests/parts/test_parts.cpp
// and the registry line; no other library file knows of them (docs/architecture.md).
//
// This header is included by the registries themselves, before the registry lines: it may
// use the concepts' headers only, not the registries.

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/control/tlc.hpp"
#include "trackline/core/fields.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/guidance/path.hpp"
#include "trackline/guidance/path_sketch.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/core/yaw_input.hpp"

namespace trackline {

/// How often the test vessel's and the test path's Params were checked, to count the checks
/// a scenario gets from reading to run (tests/parts/test_added_parts.cpp, "ValidatedOnce").
/// Test code only. Atomic: a comparison or sweep checks on threads.
struct TestPartChecks {
  /// Calls of TestBoatParams::validate: VesselParams::validate checks every model's Params,
  /// whatever vessel.type is; a TestBoat built from a Validated checks nothing.
  inline static std::atomic<long> boat{0};
  /// Calls of EastLineParams::validate: PathParams::validate checks the Params of path.type
  /// whole; an EastLine built from a Validated checks nothing.
  inline static std::atomic<long> east_line{0};
};

// ---- a vessel: a linear first-order yaw model at constant speed ---------------------------

/// Parameters of psi'' = (K delta - r)/T + eta at speed U (a linear Nomoto model by other
/// names, so that a run on it can be compared with one on the registered Nomoto model).
struct TestBoatParams {
  double gain = 0.707;           ///< K [1/s]
  double time_constant = 0.332;  ///< T [s]
  double speed = 5.0;            ///< U [m/s]
  void validate(const char* where) const;
};

[[nodiscard]] constexpr auto fields(std::type_identity<TestBoatParams>) noexcept {
  return std::tuple{
      number<&TestBoatParams::gain>(
          {.unit = "1/s", .range = Range::nonzero(), .doc = "rudder gain K", .source = "test"}),
      number<&TestBoatParams::time_constant>(
          {.unit = "s", .range = Range::positive(), .doc = "yaw time constant T", .source = "test"}),
      number<&TestBoatParams::speed>({.unit = "m/s", .range = Range::positive(), .doc = "speed U", .source = "test"}),
  };
}

inline void TestBoatParams::validate(const char* where) const {
  ++TestPartChecks::boat;
  check_fields(*this, where);
}

class TestBoat {
 public:
  using Params = TestBoatParams;
  using State = std::array<double, 4>;  ///< x, y, psi, r
  static constexpr std::string_view name = "test-boat";
  static constexpr FieldDoc section{.key = "test_boat", .doc = "a test-only vessel", .source = "tests/parts"};
  static constexpr double step_cost_ns = 300.0;
  static constexpr YawInput steered_by = rudder_angle_input;

  explicit TestBoat(const TestBoatParams& params) : TestBoat(Validated<TestBoatParams>(params, "vessel.test_boat")) {}
  /// From parameters already checked (a validated scenario's, the registry's make_vessel_of).
  explicit TestBoat(const Validated<TestBoatParams>& params) noexcept : params_(*params) {}

  [[nodiscard]] static StepBound step_bound(const TestBoatParams& params) noexcept {
    return real_pole_bound(1.0 / params.time_constant, "the test boat's yaw pole 1/T");
  }
  [[nodiscard]] static double start_speed(const TestBoatParams& params) noexcept { return params.speed; }

  [[nodiscard]] Pose pose(const State& s, const EnvironmentSample& environment) const noexcept {
    const double c = std::cos(s[2]), sn = std::sin(s[2]);
    Pose p{s[0], s[1], s[2], s[3], s[2], params_.speed, c, sn, params_.speed * c, params_.speed * sn};
    if (environment.has_current()) set_ground_track(p, p.velocity_north, p.velocity_east, environment);
    return p;
  }
  [[nodiscard]] State derivative(const State& s, double rudder, const EnvironmentSample& environment,
                                 double) const noexcept {
    const Pose p = pose(s, environment);
    return {p.velocity_north, p.velocity_east, s[3],
            (params_.gain * rudder - s[3]) / params_.time_constant + environment.yaw_acceleration};
  }
  /// Its state from the scenario's start (a hook of plant/vessel.hpp).
  [[nodiscard]] State initial_state(const VesselState& start) const noexcept;

 private:
  TestBoatParams params_;
};

// ---- a path: a line due east at a given north offset ----------------------------------------

struct EastLineParams {
  double north_offset = 0.0;  ///< the line x = north_offset [m], followed eastwards
  void validate(const char* where) const;
};

[[nodiscard]] constexpr auto fields(std::type_identity<EastLineParams>) noexcept {
  return std::tuple{number<&EastLineParams::north_offset>(
      {.unit = "m", .range = Range::finite(), .doc = "the line's north position", .source = "test"})};
}

inline void EastLineParams::validate(const char* where) const {
  ++TestPartChecks::east_line;
  check_fields(*this, where);
}

class EastLine {
 public:
  using Params = EastLineParams;
  static constexpr std::string_view name = "east-line";
  using EndClock = NeverEnds<EastLine>;

  explicit EastLine(const EastLineParams& params) : EastLine(Validated<EastLineParams>(params, "path")) {}
  /// From parameters already checked (a validated scenario's, the registry's make_path).
  explicit EastLine(const Validated<EastLineParams>& params) noexcept : params_(*params) {}

  /// Tangent pi/2 (east): y_e = -(x - x0) sin chi + (y - y0) cos chi = x0 - x.
  [[nodiscard]] PathFrame frame(const Pose& pose) const noexcept {
    return PathFrame{params_.north_offset - pose.x, pose.y, std::numbers::pi / 2.0, 0.0, 0.0, 1.0};
  }
  [[nodiscard]] static FarthestCoordinate farthest_coordinate(const EastLineParams& params) {
    FarthestCoordinate farthest;
    farthest.consider("north_offset", params.north_offset);
    return farthest;
  }
  [[nodiscard]] static PathSketch sketch(const EastLineParams& params, const TrackReach& tracks);
  [[nodiscard]] static std::size_t sketch_points(const EastLineParams&) noexcept { return 2; }

 private:
  EastLineParams params_;
};

// ---- a controller: a proportional-derivative steering law on the TLC's parameters ------------

/// How often the test steering's parameters were checked, to count the checks a scenario
/// gets from reading to run (tests/parts/test_added_parts.cpp, "ValidatedOnce"). Test code
/// only: the library has no such counter. Atomic: a comparison or sweep checks on threads.
struct TestSteeringChecks {
  /// Calls of TestSteeringParams::validate_across_sections: one per check of a scenario's
  /// controller rules (ControllerParams::validate_across_sections, which Scenario::validate
  /// and ControllerParams::validate call for every registered controller, whatever the type).
  inline static std::atomic<long> scenario_rules{0};
  /// Calls of TestSteeringParams::validate: the test steering's own parameters checked whole
  /// (its public constructor, Validated<TestSteeringParams>), not as a scenario's part.
  inline static std::atomic<long> whole{0};
};

/// The test steering's parameters: the TLC's section.
struct TestSteeringParams {
  TlcParams tlc;
  void validate(const char* where = "controller") const {
    ++TestSteeringChecks::whole;
    tlc.validate(where);
  }
  /// No rule across sections (it uses one); counts the calls.
  void validate_across_sections(const char*) const { ++TestSteeringChecks::scenario_rules; }
};

/// delta = -k_p (psi_e + atan(k y_e)) - k_d r with k_p = omega_n^2 T / K and k_d = 2 zeta
/// omega_n T / K from the design model (controller.model), stateless.
class TestSteering {
 public:
  using Params = TestSteeringParams;
  using State = std::array<double, 0>;
  struct Evaluation {
    ControlOutput output;
  };
  static constexpr std::string_view name = "test-steering";
  static constexpr std::string_view display_name = "TEST-PD";
  static constexpr double step_cost_ns = 100.0;

  /// How its Params are assembled from the scenario's controller sections (params_for).
  template <class ControllerSections>
  [[nodiscard]] static TestSteeringParams params_from(const ControllerSections& sections) {
    return {sections.tlc};
  }

  /// @throws ParameterError if `params` are invalid.
  explicit TestSteering(const TestSteeringParams& params) : TestSteering(Validated<TestSteeringParams>(params)) {}
  /// From parameters already checked (a validated scenario's, make_controller): no check.
  explicit TestSteering(const Validated<TestSteeringParams>& params);
  [[nodiscard]] static StepBound step_bound(const TestSteeringParams& params) noexcept;

  [[nodiscard]] State initial_state(const Measurement&) const noexcept { return {}; }
  [[nodiscard]] Evaluation evaluate(const Measurement& m, const State&) const noexcept {
    const double we = m.heading + std::atan(guidance_gain_ * m.cross_track);
    return {ControlOutput{-proportional_ * we - derivative_ * m.yaw_rate, we, 0.0, 0.0}};
  }
  [[nodiscard]] State derivative(const Measurement&, const State&, const Evaluation&, double) const noexcept { return {}; }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const Measurement&, const Measurement&) const noexcept {}

 private:
  double guidance_gain_, proportional_, derivative_;
};

}  // namespace trackline

#define TRACKLINE_TEST_VESSELS , TestBoat
#define TRACKLINE_TEST_PATHS , EastLine
#define TRACKLINE_TEST_CONTROLLERS , TestSteering
