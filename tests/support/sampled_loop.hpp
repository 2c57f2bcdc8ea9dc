#pragma once
// A real-time style loop for tests: the controller runs in its sampled mode (`update(m, dt)`)
// and the test integrates the true plant over each period with the rudder held (zero-order
// hold), by RK4 with eta evaluated at each stage's time. The ITAE of w_e (metrics.k) is integrated
// with the plant, so it scores the continuous-time w_e that the sampled controller produces.
// Every output and state is checked by the invariant harness's checks (sim/invariants.hpp).

#include <array>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "support/line_plant.hpp"
#include "trackline/core/rk4.hpp"
#include "trackline/sim/invariants.hpp"
#include "trackline/sim/runner.hpp"

namespace trackline::test {

struct SampledRun {
  VesselState final_state;
  double itae_we = 0.0;        ///< int t |w_e| dt [rad s^2]
  double final_abs_we = 0.0;   ///< |w_e| at the end [rad]
  bool finite = true;
};

/// Runs `controller` (a Sampled<C>, reset first) in sampled mode for `steps` periods of `dt` on `plant`
/// from `initial`. `each(n, measurement, output, controller)` is called after every update.
template <class C, class Each>
SampledRun run_sampled(C& controller, const trackline::test::LinePlant& plant, const VesselState& initial, double dt, std::int64_t steps,
                       Each&& each) {
  using State5 = std::array<double, 5>;  // x, y, psi, r, ITAE of w_e
  // w_e scored as the runner scores it: from the vessel and the path, with the metrics' k_m.
  const OutputRedefinition scored{plant.metrics.k, plant.vessel.params().speed};
  State5 x{initial.x, initial.y, initial.psi, initial.r, 0.0};
  controller.reset();
  SampledRun run;
  for (std::int64_t n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    const Measurement m = plant.path.errors(x[0], x[1], x[2], x[3]);
    const ControlOutput out = controller.update(m, dt);
    each(n, m, out, controller);
    // The invariant harness of the continuous runner, applied to the sampled mode too.
    const auto violation = out.status == UpdateStatus::ok ? check_output(out) : std::nullopt;
    const auto state_violation = check_controller_state(controller.law(), controller.state());
    if (violation || state_violation) {
      ADD_FAILURE() << "invariant violated at sample " << n << ": " << (violation ? violation : state_violation)->rule;
      run.finite = false;
      break;
    }
    const double rudder = plant.rudder.apply(out.rudder, out.rudder, dt);  // angle limit only
    x = rk4_step(
        [&](double fraction, const State5& s) {
          const double ts = t + fraction * dt;
          const VesselState d = plant.vessel.derivative({s[0], s[1], s[2], s[3]}, rudder, plant.environment(ts), ts);
          const Measurement ms = plant.path.errors(s[0], s[1], s[2], s[3]);
          const double we = scored.output(ms.cross_track, ms.heading);
          return State5{d.x, d.y, d.psi, d.r, ts * std::abs(we)};
        },
        x, dt);
    for (double v : x) run.finite = run.finite && std::isfinite(v);
    if (!run.finite) break;
  }
  run.final_state = {x[0], x[1], x[2], x[3]};
  run.itae_we = x[4];
  const Measurement m = plant.path.errors(x[0], x[1], x[2], x[3]);
  run.final_abs_we = std::abs(scored.output(m.cross_track, m.heading));
  return run;
}

template <class C>
SampledRun run_sampled(C& controller, const trackline::test::LinePlant& plant, const VesselState& initial, double dt, std::int64_t steps) {
  return run_sampled(controller, plant, initial, dt, steps, [](auto&&...) {});
}

}  // namespace trackline::test
