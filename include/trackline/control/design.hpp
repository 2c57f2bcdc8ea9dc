#pragma once
/// @file
/// The design rule (docs/tuning.md, D1-D17): every built-in controller's gains from the design
/// model (K, T, alpha, U_n) and the yaw input's limits (angle and rate; the Otter's yaw
/// moment). It carries the paper's choices to another vessel: each gain is the paper's (the
/// default) times a ratio of the vessel's scales to the paper's vessel's, and the bandwidth is
/// capped where the rudder could not follow. Each ratio is exactly 1 on the paper's vessel
/// without rudder limits, so there the rule gives the paper's gains bit for bit (Table 2).

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/control/controller.hpp"
#include "trackline/core/vessel_params.hpp"

namespace trackline {

/// The limits of the yaw input the controllers command: a rudder's angle [rad] and rate
/// [rad/s], or a thrust-steered vessel's yaw moment [N m] and its rate [N m/s]. Infinity: none.
struct YawInputLimits {
  double max_input = std::numeric_limits<double>::infinity();
  double max_rate = std::numeric_limits<double>::infinity();
};

/// The rule's constants (docs/tuning.md, "Constants").
namespace design_constants {
/// e_d [rad]: the heading error of D2-D3 whose linear stabilising command must fit the rudder.
inline constexpr double heading_error = 0.1;
/// a [-]: the share of the rudder's angle (D2) and rate (D3) that command may take; the rest is
/// left to the nominal turn and the disturbance estimate.
inline constexpr double authority_share = 0.5;
/// m [-]: the path pole k U is at least this many times slower than omega_n (D6).
inline constexpr double path_margin = 10.0;
/// a_theta [-]: the FDO's |eta_hat| <= M_theta may ask at most this share of the rudder's
/// authority |K/T| delta_max (D12).
inline constexpr double estimate_share = 1.0;
}  // namespace design_constants

/// One gain of the rule: its value and, in one line, why (the rule with its numbers).
struct GainRule {
  double value;
  std::string reason;
};

/// The paper's vessel and gains: the defaults of NomotoParams and the controllers' Params,
/// the reference the rule scales from.
struct PaperDesign {
  NomotoParams vessel{};
  TlcParams tlc{};
  NdoParams ndo{};
  FdoParams fdo{};
  LosParams los{};
  ReferenceParams reference{};
};

/// The named rules (docs/tuning.md). `model` is the design model, `limits` the yaw input's.
namespace design_rules {
/// D1-D4: omega_n = min(omega_p min(1, sqrt(|b|/|b_p|)), sqrt(a |b| delta_max/e_d), cbrt(a |b| delta'_max/e_d)),
/// b = K/T.
[[nodiscard]] GainRule natural_frequency(const NomotoParams& model, const YawInputLimits& limits);
/// s = min(1, omega_n/omega_p): the closed loop's speed relative to the paper's (D4).
[[nodiscard]] double time_scale(double omega_n) noexcept;
/// D5: zeta = zeta_p (dimensionless: the paper's damping on any vessel).
[[nodiscard]] GainRule damping();
/// D6: k = min(k_p U_p/U, omega_n/(m U)).
[[nodiscard]] GainRule path_gain(double omega_n, const NomotoParams& model);
/// D7: T_s = T_sp / sqrt(s (k U)/(k_p U_p)): the SOLD's pole between the path pole and omega_n
/// as the paper's.
[[nodiscard]] GainRule sold_time_constant(double omega_n, double k, const NomotoParams& model);
/// D8: c = c_p s.
[[nodiscard]] GainRule ndo_gain(double omega_n);
/// D9: epsilon = epsilon_p s.
[[nodiscard]] GainRule fdo_epsilon(double omega_n);
/// D10: q = q_p s P22(omega_p, zeta_p)/P22(omega_n, zeta), P22 of Q = I: P22 = q_p s P22_p.
[[nodiscard]] GainRule fdo_lyapunov_weight(double omega_n, double zeta);
/// D11: beta = beta_p s^2 (1 + P22_p)/(1 + P22): the adaptive loop s^2 + eps s + beta (1 + P22)
/// scaled by s.
[[nodiscard]] GainRule fdo_beta(double omega_n, double zeta, double lyapunov_weight);
/// D12: M_theta = min(M_p s^2, a_theta |K/T| delta_max).
[[nodiscard]] GainRule fdo_theta_bound(double omega_n, const NomotoParams& model, const YawInputLimits& limits);
/// D13: Delta = Delta_p k_p/k (the paper's Delta = 1/k).
[[nodiscard]] GainRule lookahead(double k);
/// D14: sigma = sigma_p U/U_p (U/4: the linearised ILOS loop critically damped, M33).
[[nodiscard]] GainRule ilos_integral_gain(const NomotoParams& model);
/// D15: gamma_h = gamma_p (U/U_p)(Delta_p/Delta)^2 (U/(4 Delta^2), M72).
[[nodiscard]] GainRule alos_adaptive_gain(const NomotoParams& model, double lookahead);
/// D16: omega_d = omega_dp sqrt(s (k U)/(k_p U_p)): between the path pole and omega_n as
/// the paper's (12x above k U, 10x below omega_n).
[[nodiscard]] GainRule reference_omega(double omega_n, double k, const NomotoParams& model);
/// D17: K_f = K_fp s.
[[nodiscard]] GainRule reference_observer_gain(double omega_n);
/// T_i = 0, the PID's own rule T_i = 10/omega_n (M35), which follows omega_n already.
[[nodiscard]] GainRule pid_integral_time(double omega_n);
}  // namespace design_rules

/// One gain of a design: its key under `controller`, value, reason, and whether the rule
/// derived it (false: the scenario's value, "given").
struct DesignedGain {
  std::string_view key;      ///< e.g. "omega_n", "fdo.beta"
  std::string_view used_by;  ///< the controllers that use it, e.g. "all", "fdo-tlc"
  double value = 0.0;
  std::string reason;
  bool derived = false;
};

/// The gains of every built-in controller, in dependency order.
struct GainDesign {
  ControllerParams controller;      ///< the input with each derived gain set
  std::vector<DesignedGain> gains;  ///< every gain of the rule, in the order of gain_keys
};

/// The keys (under `controller`) the rule sets, in the order it sets them; a later rule reads
/// the values of the earlier ones (derived or given).
inline constexpr std::array<std::string_view, 15> gain_keys{"omega_n",
                                                            "zeta",
                                                            "k",
                                                            "sold_time_constant",
                                                            "ndo.gain",
                                                            "fdo.epsilon",
                                                            "fdo.lyapunov_weight",
                                                            "fdo.beta",
                                                            "fdo.theta_bound",
                                                            "los.lookahead",
                                                            "los.integral_gain",
                                                            "los.adaptive_gain",
                                                            "reference.omega",
                                                            "reference.observer_gain",
                                                            "pid.integral_time"};

/// Applies the rule to `base`: every gain for which `given(key)` is false is derived from
/// `model` and `limits`; the others keep `base`'s value. `model` must be a valid NomotoParams.
[[nodiscard]] GainDesign design_gains(const ControllerParams& base, const NomotoParams& model,
                                      const YawInputLimits& limits,
                                      const std::function<bool(std::string_view key)>& given);

/// The controllers that use gain `key` ("all", "tlc ndo-tlc fdo-tlc", ...).
[[nodiscard]] std::string_view gain_used_by(std::string_view key) noexcept;

/// Whether `used_by` (as gain_used_by returns: "all" or controllers' scenario names, spaced)
/// names `controller`.
[[nodiscard]] bool gain_used_by_includes(std::string_view used_by, std::string_view controller) noexcept;

}  // namespace trackline
