// The design rule D1-D17 (docs/tuning.md): each gain is the paper's times a ratio that is
// exactly 1 on the paper's vessel without rudder limits (x/x and 1*1 are exact in binary
// floating point), so that there every gain is the paper's bit for bit.
#include "trackline/control/design.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "trackline/core/error.hpp"

namespace trackline {

namespace {

const PaperDesign& paper() {
  static const PaperDesign design{};
  return design;
}

std::string num(double value) { return format_short(value, 4); }

/// P22 of the Lyapunov equation (M19) with Q = I for the PD poles (omega_n, zeta).
double unit_p22(double omega_n, double zeta) {
  FdoTlcParams params{};
  params.tlc.omega_n = omega_n;
  params.tlc.zeta = zeta;
  params.fdo.lyapunov_weight = 1.0;
  return params.lyapunov_matrix()[1][1];
}

/// The member of ControllerParams that gain `key` (gain_keys) is.
double& gain_member(ControllerParams& p, std::string_view key) {
  if (key == "omega_n") return p.tlc.omega_n;
  if (key == "zeta") return p.tlc.zeta;
  if (key == "k") return p.tlc.k;
  if (key == "sold_time_constant") return p.tlc.sold.time_constant;
  if (key == "ndo.gain") return p.ndo.gain;
  if (key == "fdo.epsilon") return p.fdo.epsilon;
  if (key == "fdo.lyapunov_weight") return p.fdo.lyapunov_weight;
  if (key == "fdo.beta") return p.fdo.beta;
  if (key == "fdo.theta_bound") return p.fdo.theta_bound;
  if (key == "los.lookahead") return p.los.lookahead;
  if (key == "los.integral_gain") return p.los.integral_gain;
  if (key == "los.adaptive_gain") return p.los.adaptive_gain;
  if (key == "reference.omega") return p.reference.omega;
  if (key == "reference.observer_gain") return p.reference.observer_gain;
  return p.pid.integral_time;  // "pid.integral_time", the last of gain_keys
}

}  // namespace

namespace design_rules {

GainRule natural_frequency(const NomotoParams& model, const YawInputLimits& limits) {
  using namespace design_constants;
  const PaperDesign& p = paper();
  const double authority = std::abs(model.K / model.T);
  // D1: the paper's omega_n^2/|b| = 4.23 rad of rudder per rad of error kept, so that an error
  // asks the rudder the paper's vessel would give it; never faster than the paper's loop, so
  // that the derived gains keep the paper's step bound (0.0854 s for FDO-TLC).
  const double by_effectiveness =
      p.tlc.omega_n * std::min(1.0, std::sqrt(authority / std::abs(p.vessel.K / p.vessel.T)));
  // D2: omega_n^2 e_d / |b| <= a delta_max (the linear command for e_d inside the rudder).
  const double by_angle = std::sqrt(authority_share * authority * limits.max_input / heading_error);
  // D3: omega_n^3 e_d / |b| <= a delta'_max (that command's rate at omega_n inside the rate limit).
  const double by_rate = std::cbrt(authority_share * authority * limits.max_rate / heading_error);
  const double omega_n = std::min({by_effectiveness, by_angle, by_rate});
  std::string reason = "D1-D4: min(omega_p min(1, sqrt(b/b_p)) = " + num(by_effectiveness) + ", angle cap " +
                       (std::isfinite(by_angle) ? num(by_angle) : std::string("none")) + ", rate cap " +
                       (std::isfinite(by_rate) ? num(by_rate) : std::string("none")) + ") rad/s";
  if (omega_n == by_effectiveness)
    reason += ": the rudder effectiveness |K/T| = " + num(authority) + " 1/s^2 (the paper's " +
              num(std::abs(p.vessel.K / p.vessel.T)) + ")";
  else if (omega_n == by_angle)
    reason += ": the rudder's authority |K/T| delta_max = " + num(authority * limits.max_input) + " rad/s^2";
  else
    reason += ": the rudder's rate |K/T| delta'_max = " + num(authority * limits.max_rate) + " rad/s^3";
  return {omega_n, reason};
}

double time_scale(double omega_n) noexcept {
  // Never above the paper's: a given omega_n above 3 rad/s keeps the paper's observers and
  // filters (and their RK4 step bound).
  return std::min(1.0, omega_n / paper().tlc.omega_n);
}

GainRule damping() { return {paper().tlc.zeta, "D5: the paper's zeta (dimensionless, the same on any vessel)"}; }

GainRule path_gain(double omega_n, const NomotoParams& model) {
  using namespace design_constants;
  const PaperDesign& p = paper();
  // The paper's path pole k U = 0.025 1/s (a 40 s approach), unless omega_n is too slow for it.
  const double by_pole = p.tlc.k * (p.vessel.speed / model.speed);
  const double by_margin = omega_n / (path_margin * model.speed);
  const double k = std::min(by_pole, by_margin);
  return {k, "D6: min(k_p U_p/U = " + num(by_pole) + ", omega_n/(" + num(path_margin) + " U) = " + num(by_margin) +
                 ") 1/m: path pole k U = " + num(k * model.speed) + " 1/s"};
}

GainRule sold_time_constant(double omega_n, double k, const NomotoParams& model) {
  const PaperDesign& p = paper();
  // The SOLD's pole 1/T_s between the path pole and omega_n as the paper's (17x above the
  // one, 7x below the other): their geometric mean scaled from the paper's.
  const double s = time_scale(omega_n);
  const double path = (k * model.speed) / (p.tlc.k * p.vessel.speed);
  const double value = p.tlc.sold.time_constant / std::sqrt(s * path);
  return {value, "D7: T_sp/sqrt(s (k U)/(k_p U_p)) = " + num(p.tlc.sold.time_constant) + "/sqrt(" + num(s) + " * " +
                     num(path) + ") s: 1/T_s " + num(1.0 / (value * k * model.speed)) + "x the path pole, " +
                     num(omega_n * value) + "x below omega_n"};
}

GainRule ndo_gain(double omega_n) {
  const double s = time_scale(omega_n);
  return {paper().ndo.gain * s, "D8: c_p s = " + num(paper().ndo.gain) + " * " + num(s) + " 1/s"};
}

GainRule fdo_epsilon(double omega_n) {
  const double s = time_scale(omega_n);
  return {paper().fdo.epsilon * s, "D9: eps_p s = " + num(paper().fdo.epsilon) + " * " + num(s) + " 1/s"};
}

GainRule fdo_lyapunov_weight(double omega_n, double zeta) {
  const PaperDesign& p = paper();
  const double s = time_scale(omega_n);
  const double reference = unit_p22(p.tlc.omega_n, p.tlc.zeta);
  const double here = unit_p22(omega_n, zeta);
  const double q = p.fdo.lyapunov_weight * s * (reference / here);
  return {q, "D10: q_p s P22_1(omega_p)/P22_1(omega_n) = " + num(s) + " * " + num(reference) + "/" + num(here) +
                 ": P22 = " + num(q * here) + " grows with s as the paper's"};
}

GainRule fdo_beta(double omega_n, double zeta, double lyapunov_weight) {
  const PaperDesign& p = paper();
  const double s = time_scale(omega_n);
  const double reference = p.fdo.lyapunov_weight * unit_p22(p.tlc.omega_n, p.tlc.zeta);
  const double here = lyapunov_weight * unit_p22(omega_n, zeta);
  const double beta = p.fdo.beta * (s * s) * ((1.0 + reference) / (1.0 + here));
  return {beta, "D11: beta_p s^2 (1 + P22_p)/(1 + P22) = " + num(p.fdo.beta) + " * " + num(s * s) + " * " +
                    num((1.0 + reference) / (1.0 + here)) + ": adaptive loop at " +
                    num(std::sqrt(beta * (1.0 + here))) + " rad/s"};
}

GainRule fdo_theta_bound(double omega_n, const NomotoParams& model, const YawInputLimits& limits) {
  using namespace design_constants;
  const PaperDesign& p = paper();
  const double s = time_scale(omega_n);
  const double by_scale = p.fdo.theta_bound * (s * s);
  const double authority = estimate_share * std::abs(model.K / model.T) * limits.max_input;
  const double value = std::min(by_scale, authority);
  return {value, "D12: min(M_p s^2 = " + num(by_scale) + ", " + num(estimate_share) +
                     " |K/T| delta_max = " + (std::isfinite(authority) ? num(authority) : std::string("none")) +
                     ") rad/s^2: |eta_hat| never asks more than the rudder gives"};
}

GainRule lookahead(double k) {
  const PaperDesign& p = paper();
  const double value = p.los.lookahead * (p.tlc.k / k);
  return {value, "D13: Delta_p k_p/k = 1/k = " + num(value) + " m (LOS's geometry = w_e's)"};
}

GainRule ilos_integral_gain(const NomotoParams& model) {
  const PaperDesign& p = paper();
  const double value = p.los.integral_gain * (model.speed / p.vessel.speed);
  return {value, "D14: sigma_p U/U_p = U/4 = " + num(value) + " m/s (integral loop critically damped)"};
}

GainRule alos_adaptive_gain(const NomotoParams& model, double lookahead) {
  const PaperDesign& p = paper();
  const double ratio = p.los.lookahead / lookahead;
  const double value = p.los.adaptive_gain * (model.speed / p.vessel.speed) * (ratio * ratio);
  return {value, "D15: gamma_p (U/U_p)(Delta_p/Delta)^2 = U/(4 Delta^2) = " + num(value) +
                     " 1/(m s) (adaptive loop critically damped)"};
}

GainRule reference_omega(double omega_n, double k, const NomotoParams& model) {
  const PaperDesign& p = paper();
  // Between the path pole k U and omega_n, where the paper's 0.3 rad/s sits (12x above the
  // one, 10x below the other): their geometric mean scaled from the paper's.
  const double s = time_scale(omega_n);
  const double path = (k * model.speed) / (p.tlc.k * p.vessel.speed);
  const double value = p.reference.omega * std::sqrt(s * path);
  return {value, "D16: omega_dp sqrt(s (k U)/(k_p U_p)) = " + num(p.reference.omega) + " * sqrt(" + num(s) + " * " +
                     num(path) + ") rad/s: " + num(value / (k * model.speed)) + "x the path pole, " +
                     num(omega_n / value) + "x below omega_n"};
}

GainRule reference_observer_gain(double omega_n) {
  const double s = time_scale(omega_n);
  return {paper().reference.observer_gain * s,
          "D17: K_fp s = " + num(paper().reference.observer_gain) + " * " + num(s) + " 1/s"};
}

GainRule pid_integral_time(double omega_n) {
  return {0.0, "0: the PID's T_i = 10/omega_n = " + num(10.0 / omega_n) + " s (M35)"};
}

}  // namespace design_rules

std::string_view gain_used_by(std::string_view key) noexcept {
  if (key == "omega_n" || key == "zeta") return "all";
  if (key == "k" || key == "sold_time_constant") return "tlc ndo-tlc fdo-tlc";
  if (key == "ndo.gain") return "ndo-tlc";
  if (key.starts_with("fdo.")) return "fdo-tlc";
  if (key == "los.integral_gain") return "ilos-pid";
  if (key == "los.adaptive_gain") return "alos-pid";
  return "los-pid ilos-pid alos-pid";
}

bool gain_used_by_includes(std::string_view used_by, std::string_view controller) noexcept {
  if (used_by == "all") return true;
  std::string_view rest = used_by;
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == controller) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

GainDesign design_gains(const ControllerParams& base, const NomotoParams& model, const YawInputLimits& limits,
                        const std::function<bool(std::string_view key)>& given) {
  namespace r = design_rules;
  GainDesign design{base, {}};
  ControllerParams& c = design.controller;
  for (const std::string_view key : gain_keys) {
    double& member = gain_member(c, key);
    DesignedGain gain{key, gain_used_by(key), member, "given", false};
    if (!given(key)) {
      // Each rule reads the gains set before it (gain_keys' order): derived or given.
      const GainRule rule = [&]() -> GainRule {
        if (key == "omega_n") return r::natural_frequency(model, limits);
        if (key == "zeta") return r::damping();
        if (key == "k") return r::path_gain(c.tlc.omega_n, model);
        if (key == "sold_time_constant") return r::sold_time_constant(c.tlc.omega_n, c.tlc.k, model);
        if (key == "ndo.gain") return r::ndo_gain(c.tlc.omega_n);
        if (key == "fdo.epsilon") return r::fdo_epsilon(c.tlc.omega_n);
        if (key == "fdo.lyapunov_weight") return r::fdo_lyapunov_weight(c.tlc.omega_n, c.tlc.zeta);
        if (key == "fdo.beta") return r::fdo_beta(c.tlc.omega_n, c.tlc.zeta, c.fdo.lyapunov_weight);
        if (key == "fdo.theta_bound") return r::fdo_theta_bound(c.tlc.omega_n, model, limits);
        if (key == "los.lookahead") return r::lookahead(c.tlc.k);
        if (key == "los.integral_gain") return r::ilos_integral_gain(model);
        if (key == "los.adaptive_gain") return r::alos_adaptive_gain(model, c.los.lookahead);
        if (key == "reference.omega") return r::reference_omega(c.tlc.omega_n, c.tlc.k, model);
        if (key == "reference.observer_gain") return r::reference_observer_gain(c.tlc.omega_n);
        return r::pid_integral_time(c.tlc.omega_n);
      }();
      member = rule.value;
      gain.value = rule.value;
      gain.reason = rule.reason;
      gain.derived = true;
    }
    design.gains.push_back(std::move(gain));
  }
  return design;
}

}  // namespace trackline
