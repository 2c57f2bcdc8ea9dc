#pragma once
/// @file
/// The vessel registry `Vessels` (docs/architecture.md, "Adding a vessel") and the scenario's
/// `vessel` section that follows from it: which vessel model is the true vessel, and the
/// parameters of each (docs/vessels.md). A vessel whose `section` has no key has its keys at
/// the section's top level (the Nomoto model's `vessel.K`, as since the paper's
/// reproduction); the others have their own subsection (`vessel.mariner.speed`). Nothing
/// outside a vessel's own files names a concrete vessel except the registry line below.

#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "trackline/core/fields.hpp"
#include "trackline/core/part_section.hpp"
#include "trackline/core/registry.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/plant/container.hpp"
#include "trackline/plant/mariner.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/otter.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/core/yaw_input.hpp"

// A test build (tests/parts) appends test-only parts to the registry line below.
#include "trackline/core/test_parts_hook.hpp"

namespace trackline {

/// What the registry needs of a vessel class V: the Vessel concept (plant/vessel.hpp), its
/// scenario name, where its Params sit in the `vessel` section (`V::section`: key, doc and
/// source; an empty key puts its keys at the top level), the Params with their field table,
/// the RK4 step bound of its own modes (model.md section 5.1), its speed at the start [m/s]
/// (for the position-resolution rule) and its measured cost of a step without a controller
/// [ns] (the cost estimate, output/cost.hpp), and what its yaw input is (`V::steered_by`, a
/// YawInput of core/yaw_input.hpp: the rudder angle or the yaw moment, whose names and units
/// every output and the manoeuvre trials use). It is built from its Params checked once:
/// `V(Validated<V::Params>)` checks nothing (a validated scenario's run), `V(params)` checks
/// them (hand-built use). Its optional hooks are plant/vessel.hpp's (initial_state,
/// rudder_limits, rudder_angle, position, design_model).
template <class V>
concept RegisteredVessel = Vessel<V> && Described<typename V::Params> &&
                           requires(const typename V::Params params, const Validated<typename V::Params> checked,
                                    const char* where) {
                             { V::name } -> std::convertible_to<std::string_view>;
                             { V::section } -> std::convertible_to<FieldDoc>;
                             { V::step_cost_ns } -> std::convertible_to<double>;
                             { V::steered_by } -> std::convertible_to<YawInput>;
                             { V::step_bound(params) } noexcept -> std::same_as<StepBound>;
                             { V::start_speed(params) } -> std::same_as<double>;
                             params.validate(where);
                             V(params);
                             V(checked);
                           };

/// A list of vessel classes (the registry's type).
template <RegisteredVessel... V>
using VesselList = PartList<V...>;

// ---- the registry ----------------------------------------------------------------------
// A test build may append its test-only parts (core/test_parts_hook.hpp).
/// Every vessel model a scenario can simulate. Adding a vessel: its header and source (the
/// class with its Params and fields, name, section, step_bound, start_speed, step_cost_ns,
/// steered_by),
/// this line, and its rows in docs/scenario-format.md and docs/vessels.md.
using Vessels = VesselList<Nomoto, Mariner, Container, Otter TRACKLINE_TEST_VESSELS>;

/// Which registered vessel model: `vessel.type`.
using VesselType = PartIndex<Vessels>;

/// The VesselType of vessel class V.
template <class V>
inline constexpr VesselType vessel_type_of = VesselType::of<V>();

/// Every VesselType, in registry order.
inline constexpr const auto& all_vessel_types = all_parts<Vessels>;

/// Every vessel model a scenario can name, as the runner dispatches on them.
using AnyVessel = Vessels::Variant;

/// The `vessel` section: the type, and the parameters of every registered model
/// (core/part_section.hpp: `of<V>()`, `visit_type`).
struct VesselParams : PartSection<VesselParams, Vessels> {
  VesselType type = vessel_type_of<Nomoto>;
  Vessels::ParamsTuple parameters;  ///< V::Params of each registered V, in registry order

  /// Throws `ParameterError` naming `where`.key unless `type` is known and every value of
  /// every model is valid (each model's ranges are checked whatever the type, so that a value
  /// out of range is refused even when another model runs).
  void validate(const char* where = "vessel") const;

  /// The RK4 step bound of the vessel model's own fastest mode (model.md section 5.1; each
  /// model's step_bound). The parameters must be valid.
  [[nodiscard]] StepBound step_bound() const noexcept;

  /// The vessel's speed at the start [m/s] (its start_speed). The parameters must be valid.
  [[nodiscard]] double start_speed() const;

  /// The Nomoto model the controllers design with when the scenario gives no
  /// controller.model: the vessel's own, for a model that is one (design_model); nullopt
  /// for a model that has none, which then needs a controller.model.
  [[nodiscard]] std::optional<NomotoParams> design_model() const noexcept;

  /// What that design model is, as the note of an omitted controller.model says it: the
  /// model's `design_model_origin` where it declares one (the Otter's is SIMotter's), else
  /// "the design model equals the vessel" (a Nomoto vessel is its own design model).
  [[nodiscard]] std::string_view design_model_origin() const noexcept;

  /// The yaw input of the vessel model (`V::steered_by`): the names and units its outputs
  /// give the controllers' command and the manoeuvre trials' amplitude.
  [[nodiscard]] const YawInput& yaw_input() const noexcept;
};

/// The yaw input of every registered vessel model, in registry order (readers that accept
/// any vessel's column or key names).
[[nodiscard]] constexpr std::array<YawInput, Vessels::size> registered_yaw_inputs() noexcept {
  std::array<YawInput, Vessels::size> out{};
  std::size_t i = 0;
  Vessels::for_each([&]<class V>(std::type_identity<V>) { out[i++] = V::steered_by; });
  return out;
}

/// VesselParams' fields (core/fields.hpp): `vessel.type`, then each model's Params in
/// registry order (at the top level, or under the model's `section` key).
[[nodiscard]] constexpr auto fields(std::type_identity<VesselParams>) noexcept {
  return part_section_fields<VesselParams>({.key = "type",
                                            .doc = "the vessel model: the paper's Nomoto model, a manoeuvring ship model or the Otter USV",
                                            .source = "paper eq. 2-4: the Nomoto model"});
}

/// The vessel of `vessel.type` (validates). @throws ParameterError if `vessel` is invalid.
[[nodiscard]] AnyVessel make_vessel(const VesselParams& vessel);
/// The vessel of `vessel.type`, built unchecked (V(Validated<V::Params>)).
[[nodiscard]] AnyVessel make_vessel(const Validated<VesselParams>& vessel);

/// Vessel model V of a validated `vessel` section (V's Validated constructor: no check).
template <RegisteredVessel V>
[[nodiscard]] V make_vessel_of(const Validated<VesselParams>& vessel) {
  return V(part_of(vessel, vessel->template of<V>()));
}

}  // namespace trackline
