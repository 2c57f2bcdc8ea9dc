// Example 2: your own controller in trackline's loop, beside the built-in ones
// (docs/own-controller.md).
//
// Two routes, neither needs the controller registered:
//   1. a class that models ContinuousController (control/controller.hpp): a sliding-mode law
//      on the Nomoto model, stateless. simulate_with(scenario, law) runs it in the scenario's
//      loop, continuous or (with controller.sample_time) sampled, compiled here for the class.
//   2. an ExternalController (sim/external_controller.hpp): a sampled law behind a virtual
//      update(ControllerInput) -> rudder [rad], called once a sample through the loop's digital
//      hook; what the Python bindings' controllers are. simulate(scenario, controller) runs it
//      with the library's compiled loop; a ContinuousController becomes one with SampledLaw<C>.
// Each runs the scenario's vessel, sea, route, rudder limits and metrics, as FDO-TLC does.
// The exit status is 1 if the sliding-mode law does not converge on the route.
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "trackline/control/controller.hpp"
#include "trackline/guidance/waypoint_route.hpp"
#include "trackline/sim/external_controller.hpp"
#include "trackline/sim/simulate_with.hpp"

namespace {

using namespace trackline;

/// A sliding-mode path-following law on the Nomoto model T r' + r = K delta. The error
/// e = psi_e + atan(y / Delta) (the heading error from a line-of-sight angle with lookahead
/// Delta [m]); its rate with the path's turning, e' = r + Delta U sin(psi_e) / (Delta^2 + y^2)
/// - kappa U; the surface s = e' + lambda e. delta = (r + T (-lambda e' - k s - eta tanh(s / phi))) / K
/// makes s' = -k s - eta tanh(s / phi) on the design model, the tanh a boundary layer against chattering.
class SlidingMode {
 public:
  using State = std::array<double, 0>;  // no internal state
  struct Evaluation {
    ControlOutput output;
  };
  struct Gains {
    double lookahead = 60.0;  ///< Delta [m]
    double lambda = 0.8;      ///< surface slope [1/s]
    double k = 1.5;           ///< linear reaching gain [1/s]
    double eta = 0.6;         ///< switching gain [rad/s^2], above the case-3 sea's |eta(t)| <= 0.5
    double phi = 0.02;        ///< boundary layer [rad/s]
  };
  SlidingMode(const NomotoParams& model, Gains gains) noexcept : model_(model), gains_(gains) {}

  [[nodiscard]] State initial_state(const Measurement&) const noexcept { return {}; }
  [[nodiscard]] Evaluation evaluate(const Measurement& m, const State&) const noexcept {
    const double u = model_.speed;
    const double d = gains_.lookahead;
    const double e = m.heading + std::atan(m.cross_track / d);
    const double e_rate =
        m.yaw_rate + d * u * std::sin(m.heading) / (d * d + m.cross_track * m.cross_track) - m.curvature * u;
    const double s = e_rate + gains_.lambda * e;
    const double wanted = -gains_.lambda * e_rate - gains_.k * s - gains_.eta * std::tanh(s / gains_.phi);
    Evaluation out;
    out.output.rudder = (m.yaw_rate + model_.T * wanted) / model_.K;
    out.output.output_we = e;
    return out;
  }
  [[nodiscard]] State derivative(const Measurement&, const State&, const Evaluation&, double) const noexcept {
    return {};
  }
  void constrain(State&) const noexcept {}
  void on_path_switch(State&, const Measurement&, const Measurement&) const noexcept {}

 private:
  NomotoParams model_;
  Gains gains_;
};
static_assert(ContinuousController<SlidingMode>);

/// A sampled PD law on the line-of-sight heading error, written directly as an
/// ExternalController: what a law from another tool (or Python) looks like to the loop.
class LosPd final : public ExternalController {
 public:
  double update(const ControllerInput& in) override {
    const double e = in.heading_error + std::atan(in.cross_track / 60.0);
    return -1.2 * e - 0.9 * in.yaw_rate;
  }
  [[nodiscard]] std::string name() const override { return "los-pd"; }
  [[nodiscard]] std::string display_name() const override { return "LOS-PD (external)"; }
};

void row(const char* name, const RunResult& r) {
  std::printf("%-28s %-14s %12.1f %10.1f %9.2f %8.2f\n", name, std::string(to_string(r.status)).c_str(),
              r.metrics.itae_we, r.metrics.iae_y, r.metrics.max_abs_rudder * 180.0 / std::numbers::pi,
              r.metrics.tail_max_abs_y);
}

}  // namespace

int main() {
  constexpr double deg = std::numbers::pi / 180.0;
  // The paper's vessel on route-lawn-mower-fillets.yaml's survey in its case-3 sea (eq. 66), a
  // 35 deg, 10 deg/s rudder.
  Scenario scenario;
  scenario.name = "own controller on the filleted lawn-mower";
  scenario.initial = {0.0, 40.0, 0.0, 0.0};
  scenario.path.type = path_type_of<WaypointRoute>;
  scenario.path.of<WaypointRoute>().points = {{0, 0}, {600, 0}, {600, 150}, {0, 150}, {0, 300}, {600, 300}};
  scenario.path.of<WaypointRoute>().turn_radius = 40.0;
  scenario.rudder = {35.0 * deg, 10.0 * deg};
  scenario.disturbance.sine = {{0.2, 0.1, 0.0}, {0.3, 0.3, 0.0}};  // [rad/s^2, rad/s, rad]
  scenario.simulation.duration = 700.0;
  const NomotoParams model = scenario.resolved_controller().tlc.model;  // the design model: the vessel
  const SlidingMode smc(model, SlidingMode::Gains{});

  std::printf("%-28s %-14s %12s %10s %9s %8s\n", "controller", "status", "ITAE w_e", "IAE y", "max|d|deg", "tail|y|");
  // The built-in FDO-TLC and the sliding-mode law, continuous.
  row("FDO-TLC (built-in)", simulate(scenario));
  const RunResult continuous = simulate_with(scenario, smc);
  row("sliding mode, continuous", continuous);

  // Sampled at 20 Hz (FDO-TLC's modes bound controller.sample_time to 0.085 s) with one sample of delay: every law
  // through the digital hook.
  Scenario sampled = scenario;
  sampled.controller.connection.sample_time = 0.05;
  sampled.controller.connection.delay = 1.0;
  row("FDO-TLC, 20 Hz", simulate(sampled));
  row("sliding mode, 20 Hz", simulate_with(sampled, smc));
  SampledLaw<SlidingMode> smc_external(smc, "smc", "Sliding mode");
  row("sliding mode as external", simulate(sampled, smc_external));  // the same run, bit for bit
  LosPd pd;
  row("LOS-PD (external), 20 Hz", simulate(sampled, pd));
  return continuous.status == RunStatus::converged ? 0 : 1;
}
