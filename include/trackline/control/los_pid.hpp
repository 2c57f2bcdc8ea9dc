#pragma once
/// @file
/// The baseline controllers LOS-PID, ILOS-PID and ALOS-PID (model.md section 7, M32-M37,
/// M71-M74): LOS, ILOS or ALOS guidance gives a relative heading reference psi_ref, a
/// reference filter (the third-order reference model or MSS's LOS observer) smooths it to
/// (psi_d, r_d, a_d), and a PID heading autopilot placed on the design model's Nomoto (K, T)
/// tracks it with feedforward. They use only the Measurement (y_e, psi_e, r), so they run on
/// any path. ControlOutput::output_we is the guidance error ssa(psi_e - psi_ref) (with
/// Delta = 1/k and no integral, the paper's w_e of M5), nominal_we the reference filter's lag
/// ssa(psi_d - psi_ref); no disturbance estimate (ALOS's crab-angle estimate is a heading
/// offset, not the yaw disturbance of M4).

#include <array>
#include <string_view>

#include "trackline/control/los.hpp"
#include "trackline/control/tlc.hpp"
#include "trackline/core/angle.hpp"
#include "trackline/core/signals.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"

namespace trackline {

/// The guidance law of a BasicLosPid: LOS (M32), ILOS (M33) or ALOS (M71).
enum class LosGuidance : unsigned char { los, ilos, alos };

/// Parameters of LOS-PID, ILOS-PID and ALOS-PID (each uses only its own law's keys of `los`).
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

/// The step bound of LOS-PID, ILOS-PID or ALOS-PID (`guidance`), model.md section 5.1.
[[nodiscard]] StepBound los_pid_step_bound(const LosPidParams& params, LosGuidance guidance) noexcept;

/// The per-stage arithmetic of LOS-PID, ILOS-PID and ALOS-PID (M32-M36, M71-M73), generic
/// over the scalar: BasicLosPid is its double form; the lane form is packed from N of them
/// (core/lanes.hpp), each lane the double computation of its case. State: psi_d, r_d, a_d of
/// the reference filter, the PID integral z, and the guidance's own state: y_int for ILOS,
/// beta_hat for ALOS.
template <LosGuidance Guidance, class T>
class LosPidKernel {
 protected:
  static constexpr bool has_guidance_state = Guidance != LosGuidance::los;

 public:
  using State = std::array<T, has_guidance_state ? 5 : 4>;
  /// State indices; los_integral holds y_int (ILOS) or beta_hat (ALOS, crab_estimate).
  static constexpr std::size_t psi_d = 0, r_d = 1, a_d = 2, pid_integral = 3, los_integral = 4, crab_estimate = 4;
  struct Evaluation {
    BasicControlOutput<T> output;
    T reference;  ///< psi_ref [rad] (M32, M33 or M71)
    T error;      ///< e = ssa(psi_e - psi_d) [rad]
  };

  /// The lane form, filled by pack_lane (core/lanes.hpp).
  LosPidKernel() = default;
  LosPidKernel(const BasicLosGains<T>& los, const ReferenceModelKernel<T>& reference,
               const HeadingPidKernel<T>& pid) noexcept
      : los_(los), reference_(reference), pid_(pid) {}

  [[nodiscard, gnu::always_inline]] Evaluation evaluate(const BasicMeasurement<T>& m, const State& s) const noexcept {
    const T reference = guidance(m, s);
    const T error = ssa(m.heading - s[psi_d]);
    const T rudder = pid_.command(error, m.yaw_rate, s[r_d], s[a_d], s[pid_integral]);
    return {BasicControlOutput<T>{rudder, ssa(m.heading - reference), ssa(s[psi_d] - reference), 0.0}, reference,
            error};
  }

  /// M33-M36 and M71-M73, the integral frozen by the anti-windup rule against the rudder
  /// applied, beta_hat's rate cut by the projection.
  [[nodiscard, gnu::always_inline]] State derivative(const BasicMeasurement<T>& m, const State& s, const Evaluation& e,
                                                     T applied_rudder) const noexcept {
    State d{};
    const std::array<T, 3> filter = reference_.rates(e.reference, s[psi_d], s[r_d], s[a_d]);
    d[psi_d] = filter[0];
    d[r_d] = filter[1];
    d[a_d] = filter[2];
    d[pid_integral] = pid_.integral_rate(e.error, e.output.rudder, applied_rudder);
    if constexpr (Guidance == LosGuidance::ilos)
      d[los_integral] = ilos_integral_rate(m.cross_track, s[los_integral], los_);
    else if constexpr (Guidance == LosGuidance::alos)
      d[crab_estimate] = alos_crab_rate(m.cross_track, s[crab_estimate], los_);
    return d;
  }

  /// psi_d wrapped, r_d clipped to controller.reference.max_rate (M34); ALOS's beta_hat
  /// projected onto [-beta_max, beta_max] (M71).
  [[gnu::always_inline]] void constrain(State& s) const noexcept {
    reference_.constrain(s[psi_d], s[r_d], s[a_d]);
    if constexpr (Guidance == LosGuidance::alos) s[crab_estimate] = alos_project(s[crab_estimate], los_);
  }

 protected:
  [[nodiscard, gnu::always_inline]] T guidance(const BasicMeasurement<T>& m, const State& s) const noexcept {
    if constexpr (Guidance == LosGuidance::ilos)
      return ilos_heading(m.cross_track, s[los_integral], los_);
    else if constexpr (Guidance == LosGuidance::alos)
      return alos_heading(m.cross_track, s[crab_estimate], los_.lookahead);
    else
      return los_heading(m.cross_track, los_.lookahead);
  }

  BasicLosGains<T> los_;
  ReferenceModelKernel<T> reference_;
  HeadingPidKernel<T> pid_;

 public:
  /// The members pack_lane fills lane by lane (core/lanes.hpp), after their declarations.
  static constexpr std::tuple components{&LosPidKernel::los_, &LosPidKernel::reference_, &LosPidKernel::pid_};
};

/// LOS-PID, ILOS-PID and ALOS-PID (see LosPidKernel).
template <LosGuidance Guidance>
class BasicLosPid : public LosPidKernel<Guidance, double> {
  using Base = LosPidKernel<Guidance, double>;
  static constexpr std::string_view names[3][2] = {{"los-pid", "LOS-PID"}, {"ilos-pid", "ILOS-PID"}, {"alos-pid", "ALOS-PID"}};

 public:
  /// Its per-stage part over another scalar: the batch engine's lanes (sim/batch.hpp).
  template <class S>
  using Kernel = LosPidKernel<Guidance, S>;
  using Params = LosPidParams;
  using Base::a_d, Base::crab_estimate, Base::los_integral, Base::pid_integral, Base::psi_d, Base::r_d;
  using typename Base::Evaluation;
  using typename Base::State;
  static constexpr std::string_view name = names[static_cast<int>(Guidance)][0];
  static constexpr std::string_view display_name = names[static_cast<int>(Guidance)][1];
  /// ns per RK4 step this controller adds to a vessel's (output/cost.hpp): the largest
  /// measured difference over the registered vessels (docs/reliability.md section 17) times
  /// 1.25, rounded up to 50 ns, so that the estimate errs long. ALOS-PID: not measured, the
  /// family's larger value.
  static constexpr double step_cost_ns = Guidance == LosGuidance::ilos ? 150.0 : 400.0;
  static constexpr bool estimates_disturbance = false;

  /// Its Params from the scenario's controller sections (params_for, control/controller.hpp):
  /// the TLC section's design model and poles, `los`, `reference` and `pid`.
  template <class ControllerSections>
  [[nodiscard]] static LosPidParams params_from(const ControllerSections& sections) {
    return {sections.tlc, sections.los, sections.reference, sections.pid};
  }

  /// @throws ParameterError if `params` is invalid.
  explicit BasicLosPid(const LosPidParams& params) : BasicLosPid(Validated<LosPidParams>(params)) {}
  /// From parameters already checked (make_controller): no second check.
  explicit BasicLosPid(const Validated<LosPidParams>& params)
      : Base(los_gains(params->los), ReferenceModel(params->reference), HeadingPid(params->gains())) {}

  /// The RK4 step bound of the modes (model.md section 5.1): the reference filter's poles,
  /// the PID loop's three and the (I/A)LOS path mode(s); `params` must be valid.
  [[nodiscard]] static StepBound step_bound(const LosPidParams& params) noexcept {
    return los_pid_step_bound(params, Guidance);
  }

  /// psi_d(0) = psi_e(0), r_d = a_d = 0, z = 0, y_int = 0 or beta_hat = 0 (as MSS's ALOSpsi.m).
  [[nodiscard]] State initial_state(const Measurement& m) const noexcept {
    State s{};
    s[psi_d] = m.heading;
    return s;
  }

  /// At a path switch psi_d moves with the relative heading's jump, so that it keeps its
  /// absolute heading; r_d, a_d, z, y_int and beta_hat carry over (M37; MSS's ALOSpsi.m keeps
  /// beta_hat at a waypoint switch too, M74).
  void on_path_switch(State& s, const Measurement& before, const Measurement& after) const noexcept {
    s[psi_d] = ssa(s[psi_d] + ssa(after.heading - before.heading));
  }
};

using LosPid = BasicLosPid<LosGuidance::los>;
using IlosPid = BasicLosPid<LosGuidance::ilos>;
/// ALOS-PID: Fossen's (2023) adaptive LOS as guidance for the PID autopilot (M71-M72).
using AlosPid = BasicLosPid<LosGuidance::alos>;


}  // namespace trackline
