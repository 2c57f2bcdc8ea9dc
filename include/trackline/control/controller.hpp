#pragma once
/// @file
/// The set of controllers: a concept for compile-time use and a variant for run-time choice.

#include <concepts>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/ndo_tlc.hpp"
#include "trackline/control/tlc.hpp"

namespace trackline {

/// What the simulator needs of a controller: a fixed-size state integrated with the plant,
/// an evaluation on (measurement, state), rates given the rudder applied, and a projection.
template <class C>
concept ContinuousController = requires(const C c, const Measurement m, typename C::State s, double rudder) {
  { C::state_size } -> std::convertible_to<std::size_t>;
  { c.initial_state(m) } noexcept -> std::same_as<typename C::State>;
  { c.evaluate(m, s) } noexcept -> std::same_as<typename C::Evaluation>;
  { c.derivative(m, s, c.evaluate(m, s), rudder) } noexcept -> std::same_as<typename C::State>;
  { c.constrain(s) } noexcept;
};

/// What a real-time loop needs of a controller; `update(m, dt, applied_rudder)` takes the
/// rudder the steering machine actually applied.
template <class C>
concept SampledController = requires(C c, const Measurement m, double dt) {
  { c.reset() } noexcept;
  { c.update(m, dt) } noexcept -> std::same_as<ControlOutput>;
  { c.update(m, dt, dt) } noexcept -> std::same_as<ControlOutput>;
};

/// The controllers of the paper's comparison.
enum class ControllerType { tlc, ndo_tlc, fdo_tlc };

/// "tlc", "ndo-tlc", "fdo-tlc" (the scenario file's spelling).
[[nodiscard]] constexpr std::string_view to_string(ControllerType type) noexcept {
  switch (type) {
    case ControllerType::tlc: return "tlc";
    case ControllerType::ndo_tlc: return "ndo-tlc";
    case ControllerType::fdo_tlc: return "fdo-tlc";
  }
  return "unknown";
}

/// Display name used in tables and plots: "TLC", "NDO-TLC", "FDO-TLC".
[[nodiscard]] std::string_view display_name(ControllerType type) noexcept;

/// Parses the scenario spelling; nullopt if unknown.
[[nodiscard]] std::optional<ControllerType> parse_controller_type(std::string_view name) noexcept;

/// All parameters of every controller; `type` picks which are used.
struct ControllerParams {
  ControllerType type = ControllerType::fdo_tlc;
  TlcParams tlc;
  NdoParams ndo;
  FdoParams fdo;
  /// Validates every controller's parameters (not only those `type` uses).
  void validate(const char* where = "controller") const;
};

using Controller = std::variant<Tlc, NdoTlc, FdoTlc>;

/// The ControllerType of controller class C.
template <class C>
inline constexpr ControllerType controller_type_of = std::is_same_v<C, Tlc>      ? ControllerType::tlc
                                                     : std::is_same_v<C, NdoTlc> ? ControllerType::ndo_tlc
                                                                                 : ControllerType::fdo_tlc;

/// A controller of class C from the parameters it uses (for code that picks C at compile
/// time; make_controller picks at run time).
/// @throws ParameterError if those parameters are invalid.
template <class C>
[[nodiscard]] C make_controller_of(const ControllerParams& params) {
  if constexpr (std::is_same_v<C, Tlc>) return Tlc(params.tlc);
  else if constexpr (std::is_same_v<C, NdoTlc>) return NdoTlc(NdoTlcParams{params.tlc, params.ndo});
  else return FdoTlc(FdoTlcParams{params.tlc, params.fdo});
}

/// @throws ParameterError if the parameters for `params.type` are invalid.
[[nodiscard]] Controller make_controller(const ControllerParams& params);

}  // namespace trackline
