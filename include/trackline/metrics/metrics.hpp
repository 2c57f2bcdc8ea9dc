#pragma once
/// @file
/// Performance indices of a run (paper eq. 64, model.md M22-M24). The integrals are carried
/// as extra states of the closed loop, so RK4 integrates them with the same order as the
/// plant; the peak and variation terms are sampled once per step.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/yaw_input.hpp"

namespace trackline {

/// How runs are scored, the same for every controller and tuning so that all are scored
/// alike (model.md M22): the ITAE is of w_e = psi_e + atan(k_m y), computed from the vessel's
/// pose and the path frame, never from what a controller reports.
struct MetricsParams {
  /// k_m of the scored output [1/m]: finite and > 0. The paper's k, 0.005 (paper section 5),
  /// so that a controller with k = k_m is scored exactly as the paper scores it.
  double k = 0.005;
  /// t_s [s]: settled_max_abs_y is max |y_e| over t >= t_s (M38): finite and >= 0. Default
  /// 160 s: four time constants of the path pole 1/(k U) = 40 s at the paper's k = 0.005 1/m
  /// and U = 5 m/s (the 2 % settling time of that first-order mode), so that what a route's
  /// turns and the sea do after an approach from tens of metres is scored apart from it.
  double settling_time = 160.0;
  /// t_u [s]: the speed-tracking indices (SpeedTracking) are over t >= t_u: finite and >= 0.
  /// Default 10 s: the speed loop's critically damped double pole at the default omega_s =
  /// 1 rad/s settles to 2 % of a step in 5.8 s, and the Otter accelerates from rest to its
  /// 1.5 m/s in under 2 s at full thrust (docs/vessels.md, "Speed control").
  double speed_settling_time = 10.0;
};

/// MetricsParams' fields (core/fields.hpp): the scenario's `metrics` section.
[[nodiscard]] constexpr auto fields(std::type_identity<MetricsParams>) noexcept {
  return std::tuple{number<&MetricsParams::k>({.unit = "1/m",
                                               .range = Range::positive(),
                                               .doc = "k_m of the scored output w_e = ψ_e + atan(k_m y)",
                                               .source = "paper section 5: the paper's k"}),
                    number<&MetricsParams::settling_time>(
                        {.unit = "s",
                         .range = Range::nonnegative(),
                         .doc = "t_s: settled_max_abs_y is max |y_e| over t >= t_s (M38)",
                         .source = "library: 4 / (k U), the path pole's 2 % settling time at the paper's k and U"}),
                    number<&MetricsParams::speed_settling_time>(
                        {.unit = "s",
                         .range = Range::nonnegative(),
                         .doc = "t_u: the speed-tracking indices (with controller.speed.type pi) are over t >= t_u",
                         .source = "library: the speed loop's 2 % settling time 5.8/ω_s at ω_s = 1 rad/s, rounded up"})};
}

/// The indices of one run. Angles in rad, distances in m, times in s.
struct Metrics {
  double itae_we = 0.0;      ///< ITAE of w_e (scored with k_m): int_0^Tf t |w_e| dt [rad s^2] (paper eq. 64, M22)
  double iae_y = 0.0;        ///< int_0^Tf |y| dt [m s] (M23)
  double itae_y = 0.0;       ///< int_0^Tf t |y| dt [m s^2] (M23)
  double final_abs_y = 0.0;  ///< |y(Tf)| [m]
  double final_abs_we = 0.0;       ///< |w_e(Tf)| [rad], w_e scored with k_m (MetricsParams)
  double max_abs_rudder = 0.0;     ///< max |delta| over the samples [rad]
  double total_rudder_variation = 0.0;  ///< sum |delta_{n+1} - delta_n| [rad] (M24)
  double tail_max_abs_y = 0.0;     ///< max |y| over the last 10 % of the run [m]
  /// Segment transitions of the path during the run [-] (leg switches and fillet line/arc
  /// transitions; 0 on a line or a circle). A count, held as a double like every index.
  double switches = 0.0;
  /// max |y_e| over the step boundaries at t >= settling_time [m] (M38); NaN when the run
  /// ends before it.
  double settled_max_abs_y = 0.0;
  /// The instant the route ends [s] (M39): a waypoint route when the vessel, on the last
  /// leg, passes the normal through the last waypoint; a circle after one lap about its
  /// centre. NaN on a line (it never ends) and when the run ends first.
  double route_end_time = 0.0;
};

/// How well a speed controller (controller.speed.type pi) held its desired speed u_d:
/// |u - u_d| over the step boundaries at t >= metrics.speed_settling_time. Apart from
/// Metrics (whose every index every output prints): only a run with a speed controller
/// reports these (the run's summary), so that every other summary stays as it was.
struct SpeedTracking {
  bool controlled = false;  ///< a speed controller ran; the indices below are meaningful only then
  double desired = 0.0;     ///< u_d [m/s]
  double settling_time = 0.0;  ///< t_u [s] the indices start at
  std::int64_t samples = 0;    ///< step boundaries at t >= t_u
  double mean_abs_error = std::numeric_limits<double>::quiet_NaN();  ///< mean |u - u_d| [m/s]; NaN without samples
  double max_abs_error = std::numeric_limits<double>::quiet_NaN();   ///< max |u - u_d| [m/s]
  double rms_error = std::numeric_limits<double>::quiet_NaN();       ///< sqrt(mean (u - u_d)^2) [m/s]
};

/// Accumulates SpeedTracking over the step boundaries (the runner's, sim/runner.hpp).
class SpeedTrackingAccumulator {
 public:
  void add(double error) noexcept {
    const double magnitude = std::abs(error);
    sum_abs_ += magnitude;
    sum_squares_ += error * error;
    max_abs_ = std::max(max_abs_, magnitude);
    ++samples_;
  }
  /// The indices of what was added, for u_d `desired` from t_u `settling_time`.
  [[nodiscard]] SpeedTracking result(double desired, double settling_time) const noexcept {
    SpeedTracking t;
    t.controlled = true;
    t.desired = desired;
    t.settling_time = settling_time;
    t.samples = samples_;
    if (samples_ > 0) {
      const double n = static_cast<double>(samples_);
      t.mean_abs_error = sum_abs_ / n;
      t.max_abs_error = max_abs_;
      t.rms_error = std::sqrt(sum_squares_ / n);
    }
    return t;
  }

 private:
  double sum_abs_ = 0.0;
  double sum_squares_ = 0.0;
  double max_abs_ = 0.0;
  std::int64_t samples_ = 0;
};

/// What part of a run an index of Metrics covers: a run that stopped early (non-finite) has
/// no final state and no last 10 %, so those indices do not exist for it.
enum class MetricSpan : std::uint8_t {
  whole_run,   ///< an integral or a sample over every step the run took
  final_step,  ///< the state at T_f
  last_tenth,  ///< the last 10 % of the run
  /// An index that may not exist in a finished run either (NaN, null in JSON): a maximum
  /// after a settling time the run never reached, an instant that never came.
  may_be_missing,
};

/// One index of Metrics: its name, member, unit and doc, the one list of the indices. Every
/// output derives its metrics from it: the run's summary.json and summary text, the sweep's
/// cases.csv, rows.json and summary.json.
struct MetricField {
  std::string_view key;    ///< the name in every output, e.g. "itae_we"
  double Metrics::*member;
  std::string_view unit;   ///< as the outputs print it, e.g. "rad s^2"
  std::string_view label;  ///< the run summary's label, e.g. "ITAE w_e"
  std::string_view doc;    ///< one line: what the index is
  MetricSpan span = MetricSpan::whole_run;
  /// An index of the yaw input (ControlOutput::rudder as applied): key, unit, label and doc
  /// above are a rudder-steered vessel's, and metric_name gives every vessel's.
  bool of_yaw_input = false;
  [[nodiscard]] constexpr double get(const Metrics& m) const noexcept { return m.*member; }
};

/// What an index is called for one vessel's yaw input (core/yaw_input.hpp): the field's own
/// key, unit, label and doc, or, for an index of the yaw input, those with the rudder's
/// names replaced by `input`'s (max_abs_rudder [rad] -> max_abs_yaw_moment [N m] for the
/// Otter). A rudder-steered vessel's are the field's own, byte for byte.
struct MetricName {
  std::string key;
  std::string unit;
  std::string label;
  std::string doc;
};

/// `field`'s names for a vessel steered by `input`.
[[nodiscard]] inline MetricName metric_name(const MetricField& field, const YawInput& input) {
  MetricName out{std::string(field.key), std::string(field.unit), std::string(field.label), std::string(field.doc)};
  if (!field.of_yaw_input) return out;
  const auto replace = [](std::string& text, std::string_view from, std::string_view to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  out.key = input.key(field.key);
  out.unit = std::string(input.unit);
  replace(out.label, "rudder", input.short_name);
  replace(out.doc, "delta", input.plain_symbol);
  return out;
}

/// The indices of Metrics in the order of the outputs' columns (cases.csv, the run summary).
inline constexpr std::array metric_fields{
    MetricField{"itae_we", &Metrics::itae_we, "rad s^2", "ITAE w_e",
                "int_0^Tf t |w_e| dt, w_e scored with k_m (paper eq. 64, M22)"},
    MetricField{"iae_y", &Metrics::iae_y, "m s", "IAE y", "int_0^Tf |y| dt (M23)"},
    MetricField{"itae_y", &Metrics::itae_y, "m s^2", "ITAE y", "int_0^Tf t |y| dt (M23)"},
    MetricField{"final_abs_y", &Metrics::final_abs_y, "m", "final |y|", "|y(T_f)|", MetricSpan::final_step},
    MetricField{"final_abs_we", &Metrics::final_abs_we, "rad", "final |w_e|", "|w_e(T_f)|, w_e scored with k_m",
                MetricSpan::final_step},
    MetricField{"tail_max_abs_y", &Metrics::tail_max_abs_y, "m", "max |y|, last 10 %",
                "max |y| over the last 10 % of the run", MetricSpan::last_tenth},
    MetricField{"max_abs_rudder", &Metrics::max_abs_rudder, "rad", "max |rudder|", "max |delta| over the samples",
                MetricSpan::whole_run, true},
    MetricField{"total_rudder_variation", &Metrics::total_rudder_variation, "rad", "rudder variation",
                "sum |delta_{n+1} - delta_n| (M24)", MetricSpan::whole_run, true},
    MetricField{"switches", &Metrics::switches, "-", "path switches",
                "segment transitions of the path (leg switches, fillet line/arc transitions)"},
    MetricField{"settled_max_abs_y", &Metrics::settled_max_abs_y, "m", "max |y|, settled",
                "max |y_e| over t >= metrics.settling_time (M38)", MetricSpan::may_be_missing},
    MetricField{"route_end_time", &Metrics::route_end_time, "s", "route end time",
                "when the route ends: past the last waypoint's normal, or one lap of a circle (M39)",
                MetricSpan::may_be_missing},
};

static_assert(metric_fields.size() * sizeof(double) == sizeof(Metrics), "every member of Metrics is in metric_fields");

/// Online accumulator of the sampled indices (the integrals are states, see ClosedLoop).
class SampledMetrics {
 public:
  /// Records the rudder applied at a step boundary.
  void add_rudder(double rudder) noexcept {
    if (has_previous_) variation_ += std::abs(rudder - previous_);
    max_abs_ = std::max(max_abs_, std::abs(rudder));
    previous_ = rudder;
    has_previous_ = true;
  }
  [[nodiscard]] double max_abs_rudder() const noexcept { return max_abs_; }
  [[nodiscard]] double total_variation() const noexcept { return variation_; }

 private:
  double previous_ = 0.0;
  double max_abs_ = 0.0;
  double variation_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace trackline
