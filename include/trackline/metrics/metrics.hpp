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
  /// The share of the run, at its end, that the oscillation indices and the limit-cycle test
  /// cover (M80): in (0, 1]. Default 0.25: the last quarter, long enough for several periods
  /// of the slow cycles seen (13 s in a 520 s run: 10 periods), late enough that an
  /// approach's transient has died out.
  double oscillation_window = 0.25;
  /// The reversal band as a share of the yaw input's limit (M80): in (0, 1]. A reversal is a
  /// swing of the actual rudder from below -b to above +b or back, b = this share of the
  /// rudder's limit (of the run's largest |rudder| before the window when it has none).
  /// Default 0.5: a swing across the middle half of the rudder's range, the bang-bang of a
  /// saturated loop (the Mariner's servo triangle reaches 99 % of its limit) but not a
  /// sensor's noise, a sea's wave-frequency jitter or the rudder's answer to a disturbance it
  /// can hold (docs/metrics.md: 0.25 counted the paper's case-3 response, whose rudder
  /// swings 0.19 rad against 0.7 rad at the approach).
  double oscillation_band = 0.5;
  /// The least reversals inside the window that make a limit cycle (M81): >= 2. Default 4: two
  /// full periods, so that one late manoeuvre (a corner: one swing out, one back) is not one.
  double limit_cycle_reversals = 4.0;
};

/// MetricsParams' fields (core/fields.hpp): the scenario's `metrics` section.
[[nodiscard]] constexpr auto fields(std::type_identity<MetricsParams>) noexcept {
  return std::tuple{
      number<&MetricsParams::k>({.unit = "1/m",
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
           .source = "library: the speed loop's 2 % settling time 5.8/ω_s at ω_s = 1 rad/s, rounded up"}),
      number<&MetricsParams::oscillation_window>(
          {.unit = "-",
           .range = Range::above(0.0).at_most(1.0),
           .doc = "share of the run, at its end, the oscillation indices and the limit-cycle test cover (M80)",
           .source = "library: the last quarter, several periods of the slowest cycle seen"}),
      number<&MetricsParams::oscillation_band>(
          {.unit = "-",
           .range = Range::above(0.0).at_most(1.0),
           .doc = "reversal band b as a share of the yaw input's limit (M80)",
           .source = "library: a swing across the middle half of the rudder's range"}),
      number<&MetricsParams::limit_cycle_reversals>(
          {.unit = "-",
           .range = Range::at_least(2.0),
           .doc = "least rudder reversals inside the window that make a limit cycle (M81)",
           .source = "library: two full periods"})};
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
  /// RMS of y_e over the step boundaries, sqrt(sum y_n^2 / (N + 1)) [m] (M82).
  double rms_y = 0.0;
  /// The first instant after which |y_e| stays within the convergence band
  /// (simulation.converged_cross_track) at every step boundary [s] (M83): 0 for a run that
  /// never leaves it, NaN for one that ends outside it (it never settled).
  double settling_time_y = 0.0;
  // The actual rudder (M84): a ship's servo angle, the Nomoto model's applied command (it has
  // no servo), the Otter's delivered yaw moment; max_abs_rudder and total_rudder_variation
  // above are of it too, and the command's own are kept beside them.
  double rms_rudder = 0.0;  ///< sqrt(sum delta_n^2 / (N + 1)) of the actual rudder [rad] (M84)
  /// sqrt(sum ((delta_{n+1} - delta_n) / h)^2 / N') over the N' steps without a path switch
  /// [rad/s] (M84)
  double rms_rudder_rate = 0.0;
  /// Share of the step boundaries with the actual |delta| within 1 % of the rudder's limit [-]
  /// (M84); 0 without a finite limit.
  double rudder_at_limit_share = 0.0;
  double max_abs_rudder_command = 0.0;          ///< max |delta_c| of the command applied [rad]
  double total_rudder_command_variation = 0.0;  ///< sum |delta_c,{n+1} - delta_c,n| [rad] (M24)
  // The oscillation over the run's last part, metrics.oscillation_window (M80-M81).
  double tail_rudder_reversals_per_minute = 0.0;  ///< reversals of the actual rudder across +-b, per minute [1/min]
  double tail_rudder_amplitude = 0.0;             ///< (max - min) / 2 of the actual rudder [rad]
  double tail_rudder_at_limit_share = 0.0;        ///< share of the window's boundaries at the limit [-]
  /// The oscillation's period, 2 (t_last - t_first) / (reversals - 1) [s]; NaN with fewer than
  /// two reversals.
  double tail_rudder_period = 0.0;
  /// The largest excursion to the outside of a corner's turn, max(0, -sign(delta_i) y_n), over
  /// the step boundaries in the corners' spans (a waypoint route's fillet arc and the leg after
  /// it) [m] (M87); NaN without a corner reached (a line, a circle, a spline, the first leg).
  double max_corner_overshoot = 0.0;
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
  // An index in the rudder's unit, or its rate: the input's unit in place of "rad"; a share
  // or a rate of reversals keeps its own.
  if (field.unit.starts_with("rad")) out.unit = std::string(input.unit) + std::string(field.unit.substr(3));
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
    MetricField{"rms_y", &Metrics::rms_y, "m", "RMS y", "sqrt(mean y_n^2) over the step boundaries (M82)"},
    MetricField{"settling_time_y", &Metrics::settling_time_y, "s", "settling time y",
                "first t after which |y_e| stays within simulation.converged_cross_track (M83)",
                MetricSpan::may_be_missing},
    MetricField{"rms_rudder", &Metrics::rms_rudder, "rad", "RMS rudder", "sqrt(mean delta_n^2), actual (M84)",
                MetricSpan::whole_run, true},
    MetricField{"rms_rudder_rate", &Metrics::rms_rudder_rate, "rad/s", "RMS rudder rate",
                "sqrt(mean ((delta_{n+1} - delta_n) / h)^2) over the steps without a path switch, actual (M84)",
                MetricSpan::whole_run, true},
    MetricField{"rudder_at_limit_share", &Metrics::rudder_at_limit_share, "-", "rudder at limit",
                "share of the samples with the actual |delta| within 1 % of its limit (M84)", MetricSpan::whole_run,
                true},
    MetricField{"max_abs_rudder_command", &Metrics::max_abs_rudder_command, "rad", "max |rudder command|",
                "max |delta_c| of the command applied (M84)", MetricSpan::whole_run, true},
    MetricField{"total_rudder_command_variation", &Metrics::total_rudder_command_variation, "rad",
                "rudder command variation", "sum |delta_c,{n+1} - delta_c,n| (M24, M84)", MetricSpan::whole_run, true},
    MetricField{"tail_rudder_reversals_per_minute", &Metrics::tail_rudder_reversals_per_minute, "1/min",
                "rudder reversals, window", "reversals of the actual delta across +-b per minute, last window (M80)",
                MetricSpan::last_tenth, true},
    MetricField{"tail_rudder_amplitude", &Metrics::tail_rudder_amplitude, "rad", "rudder amplitude, window",
                "(max - min) / 2 of the actual delta over the last window (M80)", MetricSpan::last_tenth, true},
    MetricField{"tail_rudder_at_limit_share", &Metrics::tail_rudder_at_limit_share, "-", "rudder at limit, window",
                "share of the last window at the limit (M80)", MetricSpan::last_tenth, true},
    MetricField{"tail_rudder_period", &Metrics::tail_rudder_period, "s", "rudder period, window",
                "2 (t_last - t_first) / (reversals - 1) of the reversals in the last window (M80)",
                MetricSpan::may_be_missing, true},
    MetricField{"max_corner_overshoot", &Metrics::max_corner_overshoot, "m", "max corner overshoot",
                "largest excursion to the outside of a corner's turn over its fillet and the leg after (M87)",
                MetricSpan::may_be_missing},
};

static_assert(metric_fields.size() * sizeof(double) == sizeof(Metrics), "every member of Metrics is in metric_fields");

/// Online accumulator of the indices sampled at the step boundaries (the integrals are
/// states, see ClosedLoop): y_e's RMS and settling (M82-M83), the actual rudder's and the
/// command's (M24, M84), and the oscillation over the run's last window (M80). O(1) a step,
/// no allocation.
class SampledMetrics {
 public:
  /// For steps of `step` [s], a run of `steps` steps, the rudder limit `limit` [rad or the
  /// yaw input's unit] (+inf: none), the convergence band `band` [m] and the parameters.
  SampledMetrics(double step, std::int64_t steps, double limit, double band, const MetricsParams& params) noexcept
      : step_(step),
        limit_(limit),
        at_limit_(std::isfinite(limit) ? 0.99 * limit : std::numeric_limits<double>::infinity()),
        band_(band),
        window_start_(steps -
                      static_cast<std::int64_t>(std::floor(params.oscillation_window * static_cast<double>(steps)))),
        band_share_(params.oscillation_band) {}

  /// Step boundary n: the true cross-track error `cross_track` [m], the actual rudder
  /// `actual` and the command applied `command`; `after_switch` when the path switched inside
  /// the step just ended (a rudder without a rate limit jumps there, where its rate is not
  /// defined: that step is left out of the rate's RMS, M84).
  void add(std::int64_t n, double cross_track, double actual, double command, bool after_switch = false) noexcept {
    const double abs_actual = std::abs(actual);
    sum_y2_ += cross_track * cross_track;
    if (std::abs(cross_track) > band_) last_outside_ = n;
    sum_rudder2_ += actual * actual;
    const bool at_limit = abs_actual >= at_limit_;
    at_limit_count_ += at_limit ? 1 : 0;
    if (samples_ > 0) {
      const double change = actual - previous_;
      variation_ += std::abs(change);
      if (!after_switch) {
        sum_rate2_ += change * change;
        ++rate_intervals_;
      }
      command_variation_ += std::abs(command - previous_command_);
    }
    max_abs_ = std::max(max_abs_, abs_actual);
    max_abs_command_ = std::max(max_abs_command_, std::abs(command));
    previous_ = actual;
    previous_command_ = command;
    ++samples_;
    if (n >= window_start_) [[unlikely]]
      add_to_window(n, actual, at_limit);
  }

  /// The indices into `m`.
  void result(Metrics& m) const noexcept {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double n = static_cast<double>(samples_);
    m.max_abs_rudder = max_abs_;
    m.total_rudder_variation = variation_;
    m.max_abs_rudder_command = max_abs_command_;
    m.total_rudder_command_variation = command_variation_;
    m.rms_y = samples_ > 0 ? std::sqrt(sum_y2_ / n) : nan;
    m.rms_rudder = samples_ > 0 ? std::sqrt(sum_rudder2_ / n) : nan;
    m.rms_rudder_rate =
        rate_intervals_ > 0 ? std::sqrt(sum_rate2_ / static_cast<double>(rate_intervals_)) / step_ : 0.0;
    m.rudder_at_limit_share = samples_ > 0 ? static_cast<double>(at_limit_count_) / n : nan;
    // Settled at the boundary after the last one outside; never if that was the last.
    m.settling_time_y = last_outside_ < 0               ? 0.0
                        : last_outside_ + 1 >= samples_ ? nan
                                                        : static_cast<double>(last_outside_ + 1) * step_;
    if (window_samples_ == 0) {
      m.tail_rudder_reversals_per_minute = nan;
      m.tail_rudder_amplitude = nan;
      m.tail_rudder_at_limit_share = nan;
      m.tail_rudder_period = nan;
      return;
    }
    const double window_minutes = static_cast<double>(window_samples_) * step_ / 60.0;
    m.tail_rudder_reversals_per_minute = static_cast<double>(reversals_) / window_minutes;
    m.tail_rudder_amplitude = 0.5 * (window_max_ - window_min_);
    m.tail_rudder_at_limit_share = static_cast<double>(window_at_limit_) / static_cast<double>(window_samples_);
    m.tail_rudder_period = reversals_ >= 2 ? 2.0 * static_cast<double>(last_reversal_ - first_reversal_) * step_ /
                                                 static_cast<double>(reversals_ - 1)
                                           : nan;
  }

  /// Reversals counted in the window (M80).
  [[nodiscard]] std::int64_t reversals() const noexcept { return reversals_; }
  /// Whether the rudder has a finite limit (the band is then a share of it).
  [[nodiscard]] bool has_limit() const noexcept { return std::isfinite(limit_); }

 private:
  void add_to_window(std::int64_t n, double actual, bool at_limit) noexcept {
    if (window_samples_ == 0) {
      // The band: a share of the limit, or of the largest |rudder| so far without one.
      band_rudder_ = band_share_ * (std::isfinite(limit_) ? limit_ : max_abs_);
      window_min_ = actual;
      window_max_ = actual;
    }
    ++window_samples_;
    window_at_limit_ += at_limit ? 1 : 0;
    window_min_ = std::min(window_min_, actual);
    window_max_ = std::max(window_max_, actual);
    const int side = actual > band_rudder_ ? 1 : actual < -band_rudder_ ? -1 : 0;
    if (side != 0 && band_rudder_ > 0.0) {
      if (side_ != 0 && side != side_) {
        if (reversals_ == 0) first_reversal_ = n;
        last_reversal_ = n;
        ++reversals_;
      }
      side_ = side;
    }
  }

  double step_;
  double limit_;
  double at_limit_;
  double band_;
  std::int64_t window_start_;
  double band_share_;
  std::int64_t samples_ = 0;
  double sum_y2_ = 0.0;
  std::int64_t last_outside_ = -1;
  double sum_rudder2_ = 0.0;
  double sum_rate2_ = 0.0;
  std::int64_t rate_intervals_ = 0;
  std::int64_t at_limit_count_ = 0;
  double previous_ = 0.0;
  double previous_command_ = 0.0;
  double max_abs_ = 0.0;
  double max_abs_command_ = 0.0;
  double variation_ = 0.0;
  double command_variation_ = 0.0;
  // The window's.
  double band_rudder_ = 0.0;
  std::int64_t window_samples_ = 0;
  std::int64_t window_at_limit_ = 0;
  double window_min_ = 0.0;
  double window_max_ = 0.0;
  int side_ = 0;
  std::int64_t reversals_ = 0;
  std::int64_t first_reversal_ = 0;
  std::int64_t last_reversal_ = 0;
};

/// Whether the rudder's reversals over the window make a limit cycle (M81): a rudder with a
/// finite limit that reversed across +-b at least `params.limit_cycle_reversals` times. A
/// rudder without a limit cannot bang-bang; its reversals are reported, not judged.
[[nodiscard]] inline bool is_limit_cycle(const SampledMetrics& sampled, const MetricsParams& params) noexcept {
  return sampled.has_limit() && static_cast<double>(sampled.reversals()) >= params.limit_cycle_reversals;
}

}  // namespace trackline
