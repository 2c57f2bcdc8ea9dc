#pragma once
/// @file
/// What a vessel's yaw input is called and measured in (docs/vessels.md, "The yaw input"):
/// the one description every output derives its names and units from. The controllers
/// command "the yaw input" (ControlOutput::rudder, Sample::rudder): a rudder angle [rad] for
/// a rudder-steered vessel, a yaw moment tau_N [N m] for a thrust-steered one (the Otter).
/// Every registered vessel declares its own as `V::steered_by` (plant/vessel_type.hpp,
/// RegisteredVessel). In core/, standard library only: plant/, metrics/ and output/ all use it.

#include <numbers>
#include <string>
#include <string_view>

namespace trackline {

/// The names and units of one kind of yaw input. The file names it yields (columns, keys,
/// MAT fields) are the rudder's for a rudder-steered vessel byte for byte as before.
struct YawInput {
  std::string_view name;          ///< in prose: "rudder angle", "yaw moment"
  std::string_view title;         ///< a figure's panel title: "Rudder angle", "Yaw moment"
  std::string_view short_name;    ///< a metric's label: "rudder", "yaw moment"
  std::string_view symbol;        ///< as the figures set it (gnuplot enhanced text): "δ", "τ_N"
  std::string_view plain_symbol;  ///< in ASCII, as the metrics' docs write it: "delta", "tau_N"
  std::string_view stem;          ///< the column and key stem: "rudder", "yaw_moment"
  std::string_view actual_stem;   ///< the stem of the vessel's actual input: "rudder_angle", "yaw_moment_actual"
  std::string_view unit;          ///< its SI unit as the outputs print it: "rad", "N m"
  std::string_view unit_suffix;   ///< that unit in a column name: "rad", "n_m"
  std::string_view display_unit;  ///< the unit the figures and the summary show: "deg", "N m"
  double display_scale = 1.0;     ///< display value = SI value x display_scale (180/π for an angle)
  bool is_angle = false;          ///< an angle: the rudder section's limits apply to it as written
  /// The manoeuvre trials' default amplitudes in its SI unit (`trackline manoeuvre`,
  /// `identify`): IMO's 35° turning circle and 10° zig-zag for a rudder; for a yaw moment the
  /// one the Otter's turning circle of docs/vessels.md uses, 20 N m.
  double turning_circle_amplitude = 0.0;
  double zigzag_amplitude = 0.0;

  /// A column or MAT field: `stem_unit` (rudder_rad, yaw_moment_n_m), the input applied.
  [[nodiscard]] std::string applied_column() const { return std::string(stem) + "_" + std::string(unit_suffix); }
  /// The controller's command: rudder_command_rad, yaw_moment_command_n_m.
  [[nodiscard]] std::string command_column() const {
    return std::string(stem) + "_command_" + std::string(unit_suffix);
  }
  /// The vessel's actual input (a servo's angle, the propellers' moment at their shaft
  /// speeds): rudder_angle_rad, yaw_moment_actual_n_m.
  [[nodiscard]] std::string actual_column() const {
    return std::string(actual_stem) + "_" + std::string(unit_suffix);
  }
  /// A metric key with "rudder" in it, for this input: "max_abs_rudder" -> "max_abs_yaw_moment".
  [[nodiscard]] std::string key(std::string_view rudder_key) const {
    const std::size_t at = rudder_key.find("rudder");
    if (at == std::string_view::npos) return std::string(rudder_key);
    return std::string(rudder_key.substr(0, at)) + std::string(stem) + std::string(rudder_key.substr(at + 6));
  }
  /// The gnuplot scale appended to a column ("*deg" for an angle, nothing for a moment).
  [[nodiscard]] std::string_view gnuplot_scale() const noexcept { return is_angle ? "*deg" : ""; }
  /// The axis label "δ [deg]", "τ_N [N m]".
  [[nodiscard]] std::string axis_label() const {
    return std::string(symbol) + " [" + std::string(display_unit) + "]";
  }
  /// A value [SI unit] in the display unit: an angle divided by π/180 (as every output has
  /// converted degrees, so that the text stays the same), a moment as it is.
  [[nodiscard]] double display_value(double value) const noexcept {
    return is_angle ? value / (std::numbers::pi / 180.0) : value;
  }
  /// The display unit after a number: "°" for an angle, " N m" for a moment.
  [[nodiscard]] std::string display_suffix() const {
    return is_angle ? std::string("°") : " " + std::string(display_unit);
  }
  friend constexpr bool operator==(const YawInput& a, const YawInput& b) noexcept { return a.stem == b.stem; }
};

/// A rudder-steered vessel's yaw input: the rudder angle delta [rad], shown in degrees.
inline constexpr YawInput rudder_angle_input{.name = "rudder angle",
                                             .title = "Rudder angle",
                                             .short_name = "rudder",
                                             .symbol = "δ",
                                             .plain_symbol = "delta",
                                             .stem = "rudder",
                                             .actual_stem = "rudder_angle",
                                             .unit = "rad",
                                             .unit_suffix = "rad",
                                             .display_unit = "deg",
                                             .display_scale = 180.0 / std::numbers::pi,
                                             .is_angle = true,
                                             .turning_circle_amplitude = 0.6108652381980153,  // 35°
                                             .zigzag_amplitude = 0.17453292519943295};        // 10°

/// A thrust-steered vessel's yaw input: the yaw moment tau_N [N m] its propellers are to
/// produce (docs/vessels.md M53), shown as it is.
inline constexpr YawInput yaw_moment_input{.name = "yaw moment",
                                           .title = "Yaw moment",
                                           .short_name = "yaw moment",
                                           .symbol = "τ_N",
                                           .plain_symbol = "tau_N",
                                           .stem = "yaw_moment",
                                           .actual_stem = "yaw_moment_actual",
                                           .unit = "N m",
                                           .unit_suffix = "n_m",
                                           .display_unit = "N m",
                                           .display_scale = 1.0,
                                           .is_angle = false,
                                           .turning_circle_amplitude = 20.0,
                                           .zigzag_amplitude = 20.0};

}  // namespace trackline
