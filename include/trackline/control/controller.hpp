#pragma once
/// @file
/// The one list of controllers (docs/architecture.md, "Adding a controller"): the concepts a
/// controller models, the registry `Controllers`, and what follows from it: ControllerType,
/// the names, the run-time variant, construction and the step bound. Nothing outside a
/// controller's own header names a concrete controller except the registry line below.

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "trackline/control/connection.hpp"
#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/gain_source.hpp"
#include "trackline/control/los_pid.hpp"
#include "trackline/control/ndo_tlc.hpp"
#include "trackline/control/sampled.hpp"
#include "trackline/control/speed.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/registry.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"

// A test build (tests/parts) appends test-only parts to the registry line below.
#include "trackline/core/test_parts_hook.hpp"

namespace trackline {

/// What the simulator needs of a controller: a fixed-size state integrated with the plant,
/// an evaluation on (measurement, state), rates given the rudder applied, and a projection.
template <class C>
concept ContinuousController = requires(const C c, const Measurement m, typename C::State s, double rudder) {
  { c.initial_state(m) } noexcept -> std::same_as<typename C::State>;
  { c.evaluate(m, s) } noexcept -> std::same_as<typename C::Evaluation>;
  { c.derivative(m, s, c.evaluate(m, s), rudder) } noexcept -> std::same_as<typename C::State>;
  { c.constrain(s) } noexcept;
  // Rebases the state when the path switches segment, measurement `before` -> `after` at the
  // same vessel state (model.md M31).
  { c.on_path_switch(s, m, m) } noexcept;
};

/// What a real-time loop needs of a controller (Sampled<C> of control/sampled.hpp for every
/// registered C); `update(m, dt, applied_rudder)` takes the rudder the steering machine
/// actually applied.
template <class C>
concept SampledController = requires(C c, const Measurement m, double dt) {
  { c.reset() } noexcept;
  { c.update(m, dt) } noexcept -> std::same_as<ControlOutput>;
  { c.update(m, dt, dt) } noexcept -> std::same_as<ControlOutput>;
};

/// What the registry needs of a controller class: both interfaces, its names, its Params and
/// the RK4 step bound of its own modes (model.md section 5.1).
template <class C>
concept RegisteredController = ContinuousController<C> && SampledController<Sampled<C>> && requires(const typename C::Params p) {
  { C::name } -> std::convertible_to<std::string_view>;          // scenario spelling, e.g. "ndo-tlc"
  { C::display_name } -> std::convertible_to<std::string_view>;  // tables and plots, e.g. "NDO-TLC"
  { C::step_bound(p) } noexcept -> std::same_as<StepBound>;
  { C::step_cost_ns } -> std::convertible_to<double>;  // ns a step adds to a vessel's (output/cost.hpp)
  C(p);
};

/// Whether the runner inlines stages 2-4 of a controller's RK4 step into its loop
/// (sim/runner.hpp). The default: inlined, the stage derivatives stay in registers (TLC 12 %
/// faster, docs/performance.md). A controller whose stage code is large declares
/// `static constexpr bool inline_rk4_stages = false;` and the loop calls one stage function
/// three times instead: four inlined copies of FDO-TLC's stage made a 66 KB loop, twice the
/// 32 KB level-1 instruction cache, whose time then rose and fell by 5 % with where the
/// linker happened to place it (docs/performance.md, "Code placement").
template <class C>
inline constexpr bool inlines_rk4_stages = [] {
  if constexpr (requires { C::inline_rk4_stages; })
    return static_cast<bool>(C::inline_rk4_stages);
  else
    return true;
}();

/// A list of controller classes (the registry's type).
template <RegisteredController... C>
using ControllerList = PartList<C...>;

// ---- the registry ----------------------------------------------------------------------
/// Every controller trackline runs: the paper's three in the order of its Table 2, then the
/// baselines (control/los_pid.hpp). Adding a controller:
/// its header (law, Params with their fields, name, display_name, step_bound), this line, and
/// how its Params are assembled from the scenario's sections (params_for below).
// A test build may append its test-only parts (core/test_parts_hook.hpp).
using Controllers = ControllerList<Tlc, NdoTlc, FdoTlc, LosPid, IlosPid, AlosPid TRACKLINE_TEST_CONTROLLERS>;

/// Which registered controller: an index into `Controllers`. Scoped, never an int.
class ControllerType {
 public:
  /// Controller `index` of the registry; validate() refuses an index past its end.
  constexpr explicit ControllerType(std::size_t index = 0) noexcept : index_(static_cast<std::uint8_t>(index)) {}
  [[nodiscard]] constexpr std::size_t index() const noexcept { return index_; }
  friend constexpr bool operator==(ControllerType, ControllerType) noexcept = default;

  // The paper's three, by name (derived from the registry, so they cannot disagree with it).
  static const ControllerType tlc, ndo_tlc, fdo_tlc;
  // The baselines.
  static const ControllerType los_pid, ilos_pid;

 private:
  std::uint8_t index_;
};

/// The ControllerType of controller class C.
template <class C>
inline constexpr ControllerType controller_type_of{Controllers::index_of<C>()};

inline constexpr ControllerType ControllerType::tlc = controller_type_of<Tlc>;
inline constexpr ControllerType ControllerType::ndo_tlc = controller_type_of<NdoTlc>;
inline constexpr ControllerType ControllerType::fdo_tlc = controller_type_of<FdoTlc>;
inline constexpr ControllerType ControllerType::los_pid = controller_type_of<LosPid>;
inline constexpr ControllerType ControllerType::ilos_pid = controller_type_of<IlosPid>;

/// Every registered type, in registry order.
inline constexpr auto all_controller_types = []<std::size_t... I>(std::index_sequence<I...>) {
  return std::array<ControllerType, sizeof...(I)>{ControllerType{I}...};
}(std::make_index_sequence<Controllers::size>{});

/// Calls `f(std::type_identity<C>{})` with the registered class C of `type` and returns what
/// it returns (the same type for every C); `type` must be valid (index < Controllers::size,
/// ControllerParams::validate): past the end the process aborts (core/registry.hpp).
template <class F>
constexpr decltype(auto) visit_controller_type(ControllerType type, F&& f) {
  return Controllers::visit(type.index(), std::forward<F>(f));
}

/// "tlc", "ndo-tlc", "fdo-tlc", "los-pid", "ilos-pid" (the scenario file's spelling); "unknown" past the registry.
[[nodiscard]] constexpr std::string_view to_string(ControllerType type) noexcept {
  if (type.index() >= Controllers::size) return "unknown";
  return visit_controller_type(type, []<class C>(std::type_identity<C>) { return std::string_view(C::name); });
}

/// Display name used in tables and plots: "TLC", "NDO-TLC", "FDO-TLC", "LOS-PID", "ILOS-PID".
[[nodiscard]] constexpr std::string_view display_name(ControllerType type) noexcept {
  if (type.index() >= Controllers::size) return "unknown";
  return visit_controller_type(type, []<class C>(std::type_identity<C>) { return std::string_view(C::display_name); });
}

/// Parses the scenario spelling; nullopt if no registered controller has that name.
[[nodiscard]] constexpr std::optional<ControllerType> parse_controller_type(std::string_view name) noexcept {
  for (ControllerType t : all_controller_types)
    if (to_string(t) == name) return t;
  return std::nullopt;
}

/// The scenario's controller section: `type` picks the controller, the other members are the
/// parameter sections the registered controllers are assembled from (params_for).
struct ControllerParams {
  ControllerType type = ControllerType::fdo_tlc;
  /// Where the gains come from: the design rule (docs/tuning.md) for each gain key the
  /// scenario does not set, or every gain as written (GainSource). Resolved when the scenario
  /// is read (sim/gain_design.hpp): the sections below then hold the gains that run.
  GainSource gains = GainSource::derived;
  TlcParams tlc;  ///< shared by the TLC family; omega_n, zeta and model also by the PID
  NdoParams ndo;
  FdoParams fdo;
  LosParams los;              ///< LOS and ILOS guidance (los-pid, ilos-pid)
  ReferenceParams reference;  ///< the heading reference model (los-pid, ilos-pid)
  PidParams pid;              ///< the PID heading autopilot (los-pid, ilos-pid)
  /// How every controller is connected: heading or course, continuous or sampled (M68-M70).
  ConnectionParams connection;
  /// The speed controller of a vessel with a surge input (control/speed.hpp, M77-M79): the
  /// same for every path-following controller, which steers while it holds the speed.
  SpeedControlParams speed;
  /// Validates every section (not only those `type` uses: a scenario stays valid when only
  /// the type changes) and each registered controller's assembled Params: validate_sections()
  /// then validate_across_sections().
  void validate(const char* where = "controller") const;
  /// Each section's own rules, the design model's (`tlc.model`) among them, each once.
  void validate_sections(const char* where = "controller") const;
  /// The rules across sections of each registered controller's assembled Params (e.g.
  /// FDO-TLC's finite Lyapunov matrix, the PID gains from the design model): those of its
  /// validate() that no section's own validate() states.
  void validate_across_sections(const char* where = "controller") const;
};

/// ControllerParams' fields (core/fields.hpp): the scenario's `controller` section. The
/// type's names and their order come from the registry.
[[nodiscard]] constexpr auto fields(std::type_identity<ControllerParams>) noexcept {
  return std::tuple{
      choice<all_controller_types, &ControllerParams::type>(
          {.doc = "the controller", .source = "the paper's proposed one"}),
      choice<all_values<GainSource>, &ControllerParams::gains>(
          {.doc = "`derived`: each gain key not set is derived from the design model and the yaw input's limits "
                  "(docs/tuning.md D1-D17; the paper's gains on the paper's vessel); `given`: every gain as written",
           .source = "library: derived"}),
      embed<&ControllerParams::tlc>(),
      embed<&ControllerParams::connection>(),
      section<&ControllerParams::ndo>({.doc = "nonlinear disturbance observer (ndo-tlc)", .source = "model.md M16"}),
      section<&ControllerParams::fdo>({.doc = "fuzzy disturbance observer (fdo-tlc)", .source = "model.md M17-M19"}),
      section<&ControllerParams::los>(
          {.doc = "line-of-sight guidance (los-pid, ilos-pid)", .source = "model.md M32-M33"}),
      section<&ControllerParams::reference>(
          {.doc = "heading reference model (los-pid, ilos-pid)", .source = "model.md M34"}),
      section<&ControllerParams::pid>(
          {.doc = "PID heading autopilot (los-pid, ilos-pid)", .source = "model.md M35-M36"}),
      section<&ControllerParams::speed>(
          {.doc = "speed controller of a vessel with a surge input (the Otter)", .source = "model.md M77-M79"}),
  };
}

/// The Params of controller C assembled from the scenario's sections: its own
/// `C::params_from(sections)` (a controller added through the registry says in its header
/// which sections it uses), or one of the specialisations below.
template <class C>
[[nodiscard]] typename C::Params params_for(const ControllerParams& p) {
  return C::params_from(p);
}
template <>
[[nodiscard]] inline TlcParams params_for<Tlc>(const ControllerParams& p) { return p.tlc; }
template <>
[[nodiscard]] inline NdoTlcParams params_for<NdoTlc>(const ControllerParams& p) { return {p.tlc, p.ndo}; }
template <>
[[nodiscard]] inline FdoTlcParams params_for<FdoTlc>(const ControllerParams& p) { return {p.tlc, p.fdo}; }
template <>
[[nodiscard]] inline LosPidParams params_for<LosPid>(const ControllerParams& p) {
  return {p.tlc, p.los, p.reference, p.pid};
}
template <>
[[nodiscard]] inline LosPidParams params_for<IlosPid>(const ControllerParams& p) {
  return {p.tlc, p.los, p.reference, p.pid};
}

/// One of the registered controllers, chosen at run time.
using Controller = Controllers::Variant;

/// A controller of class C from the parameters it uses (for code that picks C at compile
/// time; make_controller picks at run time).
/// @throws ParameterError if those parameters are invalid.
template <class C>
[[nodiscard]] C make_controller_of(const ControllerParams& params) {
  return C(params_for<C>(params));
}

/// @throws ParameterError if `params.type` is not registered or its parameters are invalid.
[[nodiscard]] Controller make_controller(const ControllerParams& params);
/// The same from parameters already validated (a validated scenario's): no check.
[[nodiscard]] Controller make_controller(const Validated<ControllerParams>& params);

/// The RK4 step bound of the modes of controller `params.type` (its own step_bound), which
/// must be valid.
[[nodiscard]] StepBound controller_step_bound(const ControllerParams& params) noexcept;

/// Calls `f(c)` for each registered controller class with a default-constructed tag
/// std::type_identity<C>, in registry order (for tests, tools and bindings).
template <class F>
constexpr void for_each_controller(F&& f) {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (f(std::type_identity<Controllers::At<I>>{}), ...);
  }(std::make_index_sequence<Controllers::size>{});
}

}  // namespace trackline
