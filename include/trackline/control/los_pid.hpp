#pragma once
/// @file
/// The baseline controllers LOS-PID and ILOS-PID (model.md section 7, M32-M37): LOS or ILOS
/// guidance gives a relative heading reference psi_ref, a third-order reference model
/// smooths it to (psi_d, r_d, a_d), and a PID heading autopilot placed on the design model's
/// Nomoto (K, T) tracks it with feedforward. They use only the Measurement (y_e, psi_e, r),
/// so they run on any path. ControlOutput::output_we is the guidance error
/// ssa(psi_e - psi_ref) (with Delta = 1/k and no integral, the paper's w_e of M5),
/// nominal_we the reference model's lag ssa(psi_d - psi_ref); no disturbance estimate.

#include <array>
#include <string_view>

#include "trackline/control/los.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/angle.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

/// Parameters of LOS-PID and ILOS-PID (LOS-PID does not use los.integral_gain).
struct LosPidParams {
  TlcParams tlc;  ///< controller.omega_n, controller.zeta and controller.model are shared
  LosParams los;
  ReferenceParams reference;
  PidParams pid;
  /// Throws `ParameterError` naming `where`.key unless every section is valid, the gains of
  /// M35 are finite and the PID loop is Hurwitz (resolved T_i > 1/(2 zeta omega_n)).
  void validate(const char* where = "controller") const;
  /// The rules across the sections, for a caller that validated each already
  /// (ControllerParams::validate): the gains of M35 and the Hurwitz PID loop.
  void validate_across_sections(const char* where = "controller") const;
  /// The gains of M35 on the design model (`tlc.model`).
  [[nodiscard]] PidGains gains() const noexcept {
    return PidGains::place(tlc.model.K, tlc.model.T, tlc.omega_n, tlc.zeta, pid.integral_time);
  }
};

/// The step bound of LOS-PID (`integral` false) or ILOS-PID (true), model.md section 5.1.
[[nodiscard]] StepBound los_pid_step_bound(const LosPidParams& params, bool integral) noexcept;

/// LOS-PID (Integral = false) and ILOS-PID (Integral = true). State: psi_d, r_d, a_d of the
/// reference model, the PID integral z, and for ILOS y_int.
template <bool Integral>
class BasicLosPid {
 public:
  using Params = LosPidParams;
  static constexpr std::string_view name = Integral ? "ilos-pid" : "los-pid";
  static constexpr std::string_view display_name = Integral ? "ILOS-PID" : "LOS-PID";
  /// ns per RK4 step this controller adds to a vessel's (output/cost.hpp): the largest
  /// measured difference over the registered vessels (docs/reliability.md section 17) times
  /// 1.25, rounded up to 50 ns, so that the estimate errs long.
  static constexpr double step_cost_ns = Integral ? 150.0 : 400.0;
  static constexpr bool estimates_disturbance = false;
  using State = std::array<double, Integral ? 5 : 4>;
  static constexpr std::size_t psi_d = 0, r_d = 1, a_d = 2, pid_integral = 3, los_integral = 4;
  struct Evaluation {
    ControlOutput output;
    double reference;  ///< psi_ref [rad] (M32 or M33)
    double error;      ///< e = ssa(psi_e - psi_d) [rad]
  };

  /// @throws ParameterError if `params` is invalid.
  explicit BasicLosPid(const LosPidParams& params) : BasicLosPid(Validated<LosPidParams>(params)) {}
  /// From parameters already checked (make_controller): no second check.
  explicit BasicLosPid(const Validated<LosPidParams>& params)
      : los_(params->los), reference_(params->reference), pid_(params->gains()) {}

  /// The RK4 step bound of the modes (model.md section 5.1): the reference model's poles,
  /// the PID loop's three and the (I)LOS path mode(s); `params` must be valid.
  [[nodiscard]] static StepBound step_bound(const LosPidParams& params) noexcept {
    return los_pid_step_bound(params, Integral);
  }

  /// psi_d(0) = psi_e(0), r_d = a_d = 0, z = 0, y_int = 0.
  [[nodiscard]] State initial_state(const Measurement& m) const noexcept {
    State s{};
    s[psi_d] = m.heading;
    return s;
  }

  [[nodiscard, gnu::always_inline]] Evaluation evaluate(const Measurement& m, const State& s) const noexcept {
    const double reference = guidance(m, s);
    const double error = ssa(m.heading - s[psi_d]);
    const double rudder = pid_.command(error, m.yaw_rate, s[r_d], s[a_d], s[pid_integral]);
    return {ControlOutput{rudder, ssa(m.heading - reference), ssa(s[psi_d] - reference), 0.0}, reference, error};
  }

  /// M33-M36, the integral frozen by the anti-windup rule against the rudder applied.
  [[nodiscard, gnu::always_inline]] State derivative(const Measurement& m, const State& s, const Evaluation& e,
                                 double applied_rudder) const noexcept {
    State d{};
    d[psi_d] = s[r_d];
    d[r_d] = s[a_d];
    d[a_d] = reference_.jerk(e.reference, s[psi_d], s[r_d], s[a_d]);
    d[pid_integral] = pid_.integral_rate(e.error, e.output.rudder, applied_rudder);
    if constexpr (Integral) d[los_integral] = ilos_integral_rate(m.cross_track, s[los_integral], los_);
    return d;
  }

  /// psi_d wrapped, r_d clipped to controller.reference.max_rate (M34).
  void constrain(State& s) const noexcept { reference_.constrain(s[psi_d], s[r_d], s[a_d]); }

  /// At a path switch psi_d moves with the relative heading's jump, so that it keeps its
  /// absolute heading; r_d, a_d, z and y_int carry over (M37).
  void on_path_switch(State& s, const Measurement& before, const Measurement& after) const noexcept {
    s[psi_d] = ssa(s[psi_d] + ssa(after.heading - before.heading));
  }

  [[nodiscard]] const HeadingPid& pid() const noexcept { return pid_; }

 private:
  [[nodiscard]] double guidance(const Measurement& m, const State& s) const noexcept {
    if constexpr (Integral)
      return ilos_heading(m.cross_track, s[los_integral], los_);
    else
      return los_heading(m.cross_track, los_.lookahead);
  }

  LosParams los_;
  ReferenceModel reference_;
  HeadingPid pid_;
};

using LosPid = BasicLosPid<false>;
using IlosPid = BasicLosPid<true>;


}  // namespace trackline
