#pragma once
/// @file
/// The Otter USV (Maritime Robotics; L = 2 m, B = 1.08 m, 55 kg): a twin-hull catamaran
/// steered by the thrust difference of its two propellers, in six degrees of freedom, as MSS
/// (revision 736a3d1) codes it in CRAFT/USV/models/otter.m after Fossen (2021, Handbook of
/// Marine Craft Hydrodynamics and Motion Control, 2nd ed.), with SIMotter.m's thrust
/// allocation and propeller lag. docs/vessels.md, equations M53a-M53k. A model of the Vessel
/// concept (plant/vessel.hpp), ready for the vessel registry (plant/vessel_type.hpp).
///
/// Conventions are MSS's and trackline's: x north, y east, z down; body x forward, y to
/// starboard, z down; psi clockwise from north, not wrapped. Unlike the Mariner and the
/// container ship, the body velocities nu = (u, v, w, p, q, r) of the state are over ground
/// (otter.m's nu): the hydrodynamics see nu_r = nu - nu_c, the relative velocity (M53b).
///
/// Steering: the yaw input is a moment tau_N [N m], not a rudder angle. It arrives in the
/// Vessel concept's `rudder` argument of derivative(); the surge force tau_X is the parameter
/// `surge_force`, or a speed controller's command (control/speed.hpp). The allocation (M53i) turns (tau_X, tau_N)
/// into the shaft-speed commands, and the shafts follow them through a first-order lag (M53j).

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "trackline/core/fields.hpp"
#include "trackline/core/spelling.hpp"
#include "trackline/core/step_bound.hpp"
#include "trackline/core/validated.hpp"
#include "trackline/core/vessel_params.hpp"
#include "trackline/plant/nomoto.hpp"
#include "trackline/plant/vessel.hpp"
#include "trackline/core/yaw_input.hpp"

namespace trackline {

/// How the thrust allocation meets the shafts' limits (docs/vessels.md M53i).
enum class OtterAllocation : unsigned char {
  /// MSS's rule (SIMotter.m:183-185): each shaft's command clamped on its own, so that a
  /// saturated shaft cuts the surge force and the yaw moment alike (default: SIMotter's demo).
  clip,
  /// Yaw before surge: the allocation inverts the thrust law itself (k_neg astern), and the
  /// surge force yields first, to the nearest value at which both shafts deliver the yaw
  /// moment; only a yaw moment beyond the shafts' reach is clipped.
  yaw_priority,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<OtterAllocation>) noexcept {
  return std::array{Spelling{OtterAllocation::clip, "clip"}, Spelling{OtterAllocation::yaw_priority, "yaw_priority"}};
}

/// The Otter's payload, its constant surge command, its allocation rule and its propellers'
/// lag. Defaults are SIMotter.m's (MSS 736a3d1).
struct OtterParams {
  double payload_mass = 25.0;    ///< m_p [kg], a point mass (SIMotter.m:61)
  double payload_x = 0.05;       ///< r_p x [m], forward of the CO midships (SIMotter.m:62)
  double payload_y = 0.0;        ///< r_p y [m], to starboard (SIMotter.m:62)
  double payload_z = -0.35;      ///< r_p z [m], down (negative: above the CO) (SIMotter.m:62)
  double surge_force = 100.0;    ///< tau_X [N], held constant (SIMotter.m:177)
  OtterAllocation allocation = OtterAllocation::clip;  ///< the rule at the shafts' limits (M53i)
  double propeller_time_constant = 0.1;  ///< T_n [s] of both shafts' lag (SIMotter.m:115)
  double initial_surge = 0.0;    ///< u at t = 0 [m/s]; SIMotter starts at rest (SIMotter.m:119)

  /// Throws `ParameterError` naming `where`.key unless every field is in its table's range.
  void validate(const char* where = "OtterParams") const;
};

/// The largest surge force the two propellers give, 2 k_pos n_max^2 = 24.4 kg g = 239.364 N (otter.m:134-136).
inline constexpr double otter_max_surge_force = 24.4 * 9.81;

/// OtterParams' fields (core/fields.hpp).
[[nodiscard]] constexpr auto fields(std::type_identity<OtterParams>) noexcept {
  return std::tuple{
      number<&OtterParams::payload_mass>(
          {.unit = "kg",
           .range = Range::nonnegative().at_most(100.0).because_above(
               "four times SIMotter's payload: the hydrostatics are linear about a draft of a few cm"),
           .doc = "payload mass m_p, a point mass at (payload_x, payload_y, payload_z)",
           .source = "MSS SIMotter.m:61 (mp = 25)"}),
      number<&OtterParams::payload_x>({.unit = "m",
                                       .range = Range::between(-1.0, 1.0).because_outside("on board: |x| <= L/2"),
                                       .doc = "payload position r_p, forward of the CO midships",
                                       .source = "MSS SIMotter.m:62 (rp = [0.05 0 -0.35])"}),
      number<&OtterParams::payload_y>({.unit = "m",
                                       .range = Range::between(-0.54, 0.54).because_outside("on board: |y| <= B/2"),
                                       .doc = "payload position r_p, to starboard of the centreline",
                                       .source = "MSS SIMotter.m:62"}),
      number<&OtterParams::payload_z>(
          {.unit = "m",
           .range = Range::between(-1.0, 0.2).because_outside("on board: from 1 m above the CO to the keel"),
           .doc = "payload position r_p, down from the CO (negative: above it)",
           .source = "MSS SIMotter.m:62"}),
      number<&OtterParams::surge_force>({.unit = "N",
                                         .range = Range::positive()
                                                      .at_most(otter_max_surge_force, "239.364")
                                                      .because_above("the bollard pull of both propellers at n_max"),
                                         .doc = "surge force command tau_X, held constant",
                                         .source = "MSS SIMotter.m:177 (tau_X = 100)"}),
      choice<all_values<OtterAllocation>, &OtterParams::allocation>(
          {.doc = "the thrust allocation at the shafts' limits: `clip` each shaft (MSS) or `yaw_priority` (the surge "
                  "force yields first)",
           .source = "MSS SIMotter.m:183-185 (clip)"}),
      number<&OtterParams::propeller_time_constant>({.unit = "s",
                                                     .range = Range::positive(),
                                                     .doc = "time constant T_n of the shafts' first-order lag",
                                                     .source = "MSS SIMotter.m:115 (T_n = 0.1)"}),
      number<&OtterParams::initial_surge>(
          {.unit = "m/s",
           .range = Range::nonnegative().at_most(3.0864, "6 kn").because_above("otter.m's U_max"),
           .doc = "surge velocity u at t = 0 (the shafts start at rest)",
           .source = "MSS SIMotter.m:119 (x = 0: at rest)"}),
  };
}

/// A 6x6 matrix, row-major.
using OtterMatrix6 = std::array<std::array<double, 6>, 6>;
/// A 3x3 matrix, row-major.
using OtterMatrix3 = std::array<std::array<double, 3>, 3>;
/// A 3-vector (body or earth axes).
using OtterVector3 = std::array<double, 3>;

/// Every state-independent quantity otter.m derives from its data and the payload
/// (otter.m:89-207; docs/vessels.md M53c-M53h): computed once, by `otter_constants`.
/// Names follow otter.m.
struct OtterConstants {
  // Data (otter.m:90-107)
  double g = 9.81, rho = 1025.0, L = 2.0, B = 1.08, m = 55.0;
  double R44 = 0.0, R55 = 0.0, R66 = 0.0, T_sway = 1.0, T_yaw = 1.0, Umax = 0.0;
  double B_pont = 0.25, y_pont = 0.395, Cw_pont = 0.75, Cb_pont = 0.4;
  double mp = 0.0;             ///< payload [kg]
  OtterVector3 rp{};           ///< payload position [m]
  // Mass properties (M53c)
  double mass_total = 0.0;     ///< m + m_p [kg]
  double nabla = 0.0;          ///< displaced volume [m^3]
  double T = 0.0;              ///< draft [m]
  OtterVector3 rg_total{};     ///< CG of hull and payload [m]
  OtterMatrix6 MRB{};          ///< rigid-body mass matrix about the CO
  OtterMatrix3 Ig{};           ///< inertia about the total CG [kg m^2]
  // Added mass (M53d)
  double Xudot = 0.0, Yvdot = 0.0, Zwdot = 0.0, Kpdot = 0.0, Mqdot = 0.0, Nrdot = 0.0;
  std::array<double, 6> MA{};  ///< diagonal of M_A = -diag(Xudot, ..., Nrdot)
  OtterMatrix6 M{};            ///< M = M_RB + M_A
  OtterMatrix6 Minv{};         ///< M^-1
  // Hydrostatics (M53e)
  double Aw_pont = 0.0, I_T = 0.0, I_L = 0.0, KB = 0.0, BM_T = 0.0, BM_L = 0.0, KM_T = 0.0, KM_L = 0.0;
  double KG = 0.0, GM_T = 0.0, GM_L = 0.0, G33 = 0.0, G44 = 0.0, G55 = 0.0, LCF = -0.2;
  OtterMatrix6 G{};            ///< restoring matrix about the CO
  OtterMatrix3 G_heave_pitch_inverse{};  ///< (G(3:5,3:5))^-1, for the trim eta_0 (M53g)
  // Damping (M53f)
  double w3 = 0.0, w4 = 0.0, w5 = 0.0;
  double Xu = 0.0, Yv = 0.0, Zw = 0.0, Kp = 0.0, Mq = 0.0, Nr = 0.0;
  double N_absr_r = 0.0;       ///< the nonlinear yaw damping coefficient 10 N_r [N m s^2]
  double Cd_2D = 0.0;          ///< Hoerner's 2-D cross-flow drag coefficient at B_pont/(2T)
  // Propellers (M53h)
  double k_pos = 0.0, k_neg = 0.0, n_max = 0.0, n_min = 0.0;
  std::array<std::array<double, 2>, 2> B_prop{};  ///< [tau_X; tau_N] = B_prop [n1|n1|; n2|n2|] (k_pos)
  std::array<std::array<double, 2>, 2> Binv{};    ///< B_prop^-1 (SIMotter.m:95)
};

/// The constants of `params`' payload (no check of the params).
[[nodiscard]] OtterConstants otter_constants(const OtterParams& params) noexcept;

/// The shaft-speed commands n_c [rad/s] of the two propellers (left, right) for the forces
/// (tau_X [N], tau_N [N m]): SIMotter.m:183-185 (M53i).
struct OtterShaftCommand {
  double left = 0.0;
  double right = 0.0;
};

/// The Otter USV (docs/vessels.md, M53). Construct once (validates and derives every
/// constant), then call `pose` and `derivative` freely: noexcept, allocation-free, O(1).
class Otter {
 public:
  using Params = OtterParams;
  /// [u v w p q r  x y z  phi theta psi  n1 n2]: otter.m's x (MSS order), then the left and
  /// right shaft speeds [rad/s]. Velocities over ground, body axes; angles [rad].
  using State = std::array<double, 14>;
  /// The index of each component in State.
  struct Component {
    static constexpr std::size_t u = 0, v = 1, w = 2, p = 3, q = 4, r = 5, x = 6, y = 7, z = 8, phi = 9, theta = 10,
                                 psi = 11, n1 = 12, n2 = 13;
  };

  /// The scenario's `vessel.type` (the vessel registry, plant/vessel_type.hpp).
  static constexpr std::string_view name = "otter";
  /// Its keys: `vessel.otter.*`.
  static constexpr FieldDoc section{.key = "otter",
                                    .doc = "the Otter USV, steered by its two propellers (vessel.type otter)",
                                    .source = "docs/vessels.md M53; MSS otter.m and SIMotter.m (736a3d1)"};
  /// ns per RK4 step of a run without a controller (output/cost.hpp; docs/reliability.md
  /// section 17: the rate times 1.25, rounded up to 50 ns). Not yet measured as a run (the
  /// vessel is not registered): the container's manoeuvre rate 889 ns plus the Otter's
  /// open-loop step's excess over the container's (~150 ns, a timing loop), docs/vessels.md.
  static constexpr double step_cost_ns = 1300.0;
  /// Its yaw input: the yaw moment tau_N [N m] the allocation turns into shaft speeds (M53i),
  /// which the controllers command and every output names (core/yaw_input.hpp).
  static constexpr YawInput steered_by = yaw_moment_input;

  /// The speed at the start [m/s] (the position-resolution rule): initial_surge, or, when the
  /// vessel starts at rest, the straight-running speed surge_force/(-X_u) it accelerates to
  /// within a few seconds (M53k).
  [[nodiscard]] static double start_speed(const OtterParams& params) noexcept;

  /// @throws ParameterError if `params` breaks OtterParams::validate.
  explicit Otter(const OtterParams& params) : Otter(Validated<OtterParams>(params, "vessel.otter")) {}
  /// From parameters already checked (a validated scenario's `vessel.otter`): no check.
  explicit Otter(const Validated<OtterParams>& params) noexcept;

  /// The pose: position, heading psi, yaw rate r, and the velocity over ground, the
  /// horizontal part of J's R nu (M53k): what derivative() integrates as x', y'. The course
  /// is psi + atan2(across, along) (unwrapped like psi), the speed its norm.
  [[nodiscard]] Pose pose(const State& s, const EnvironmentSample& environment) const noexcept;
  /// The pose in still water (the current does not enter: nu is over ground).
  [[nodiscard]] Pose pose(const State& s) const noexcept { return pose(s, EnvironmentSample{}); }
  /// Position, heading and yaw rate only (the rest NaN), without trigonometry.
  [[nodiscard]] Pose position(const State& s) const noexcept {
    return position_only(s[Component::x], s[Component::y], s[Component::psi], s[Component::r]);
  }

  /// Time derivative of the state for the yaw-moment command `yaw_moment_command` = tau_N
  /// [N m] (> 0 turns to starboard; the Vessel concept's `rudder` argument) in `environment`
  /// at time t [s]: otter.m's xdot (M53a) with the thrust of the current shaft speeds (M53h),
  /// and the shafts' lag towards the allocation of (surge_force, tau_N) (M53i, M53j). The
  /// current enters as nu_c (M53b); environment.yaw_acceleration is added to r'.
  [[nodiscard]] State derivative(const State& s, double yaw_moment_command, const EnvironmentSample& environment,
                                 double t) const noexcept {
    return derivative(s, yaw_moment_command, params_.surge_force, environment, t);
  }

  /// The same under the surge-force command `surge_force` = tau_X [N] in place of the
  /// parameter's: what a speed controller drives (plant/vessel.hpp, VesselTakesSurge;
  /// control/speed.hpp). The allocation (M53i) turns (tau_X, tau_N) into the shaft commands.
  [[nodiscard]] State derivative(const State& s, double yaw_moment_command, double surge_force,
                                 const EnvironmentSample& environment, double t) const noexcept;

  // ---- the surge input (plant/vessel.hpp, VesselTakesSurge; docs/vessels.md, "Speed control")
  /// The constant surge command tau_X [N] without a speed controller: vessel.otter.surge_force.
  [[nodiscard]] double surge_command() const noexcept { return params_.surge_force; }
  /// The surge velocity u over ground [m/s] (the state's nu is over ground).
  [[nodiscard]] double surge_speed(const State& s) const noexcept { return s[Component::u]; }
  /// m' = M[0][0] = m + m_p - X_udot and d(u) = -X_u u (M53d, M53f; the cross-flow drag has
  /// no surge part, the Coriolis terms vanish in straight running): model.md M77.
  [[nodiscard]] SurgeModel surge_model() const noexcept { return {constants_.M[0][0], -constants_.Xu, 0.0}; }
  /// Both propellers at n_min and at n_max: 2 k_neg n_min |n_min| and 2 k_pos n_max^2
  /// (= otter_max_surge_force up to round-off), M53h.
  [[nodiscard]] SurgeForceLimits surge_force_limits() const noexcept {
    return {2.0 * thrust(constants_.n_min), 2.0 * thrust(constants_.n_max)};
  }
  /// The surge force [N] the allocation delivers of (`surge_force`, `yaw_moment`) once the
  /// shafts reach their commands: T(n_c1) + T(n_c2) (M53h-M53i).
  [[nodiscard]] double delivered_surge_force(double surge_force, double yaw_moment) const noexcept {
    const OtterShaftCommand command = allocate(surge_force, yaw_moment);
    return thrust(command.left) + thrust(command.right);
  }

  /// The shaft-speed commands for (tau_X, tau_N) (M53i): u = B_prop^-1 [tau_X; tau_N],
  /// n_c = sign(u) sqrt|u|, each clamped to [n_min, n_max] (MSS's rule, SIMotter.m:183-185),
  /// or, with `allocation` = yaw_priority, T_1,2 = tau_X/2 +- tau_N/(2 y_pont) inverted through
  /// the thrust law, tau_X first moved to the nearest value at which both thrusts are
  /// reachable.
  [[nodiscard]] OtterShaftCommand allocate(double surge_force, double yaw_moment) const noexcept;

  /// The thrust [N] of one propeller at shaft speed n [rad/s] (M53h): n clamped to
  /// [n_min, n_max], then k_pos n|n| forward, k_neg n|n| astern.
  [[nodiscard]] double thrust(double n) const noexcept;

  /// The yaw moment [N m] the propellers produce at the state's shaft speeds,
  /// y_pont (T(n1) - T(n2)) (M53h): the yaw input the vessel's actuators deliver now, after
  /// the allocation's clamp and the lag (plant/vessel.hpp, yaw_input_of: the record's actual
  /// input, as a ship's servo angle).
  [[nodiscard]] double yaw_input(const State& s) const noexcept {
    return constants_.y_pont * (thrust(s[Component::n1]) - thrust(s[Component::n2]));
  }

  /// The yaw moment [N m] the allocation delivers of the command `yaw_moment` at the surge
  /// force `surge_force` once the shafts reach their commands, y_pont (T(n_c1) - T(n_c2)): what
  /// the controllers are told was applied (plant/vessel.hpp, delivered_yaw_input_of), so that
  /// their anti-windup and observers see the clip; the shaft lag is left to them as a model
  /// error, as a ship's servo lag is (docs/vessels.md M51d).
  [[nodiscard]] double delivered_yaw_input(double yaw_moment) const noexcept {
    return delivered_yaw_input(yaw_moment, params_.surge_force);
  }
  /// The same at the surge-force command `surge_force` [N] (a speed controller's).
  [[nodiscard]] double delivered_yaw_input(double yaw_moment, double surge_force) const noexcept {
    const OtterShaftCommand command = allocate(surge_force, yaw_moment);
    return constants_.y_pont * (thrust(command.left) - thrust(command.right));
  }

  /// From the scenario's start: x, y, psi and r, surge `initial_surge`, everything else 0
  /// (level, at the zero-payload draft, shafts at rest: SIMotter.m:116-119).
  [[nodiscard]] State initial_state(const VesselState& start) const noexcept;

  /// The largest stable RK4 step: the tighter of the shafts' lag pole 1/T_n and the hull's
  /// stable modes linearised at rest and in straight running (docs/vessels.md, "step bound").
  [[nodiscard]] static StepBound step_bound(const Params& params) noexcept;

  /// Straight running at surge speed `surge` [m/s]: v = w = p = q = r = 0, the payload trim
  /// (z, phi, theta) at its own attitude, the shafts at the allocation of (surge_force, 0). An
  /// equilibrium when surge = surge_force/(-X_u) (or 0 with the shafts held), psi = 0.
  [[nodiscard]] State straight_running(double surge) const noexcept;

  /// The eigenvalues [1/s] of the 12 hull states' Jacobian at `s` under the yaw moment
  /// `yaw_moment` [N m], still water (central differences; the shafts held). Cold code.
  [[nodiscard]] std::array<std::complex<double>, 12> hull_eigenvalues(const State& s, double yaw_moment) const noexcept;

  /// SIMotter's design model of its PID heading autopilot (SIMotter.m:94-99): T = 1 s,
  /// K = 1/M66 [(rad/s)/(N m)] of the mass matrix with the payload at the origin (SIMotter
  /// calls otter() without arguments: m_p at r_p = 0), alpha = 0, and the speed the
  /// straight-running surge speed surge_force/(-X_u). A Nomoto model from yaw MOMENT to yaw
  /// rate: K/T = 1/M66, so K is in (rad/s)/(N m), not 1/s per rad of rudder.
  [[nodiscard]] static NomotoParams design_model(const Params& params) noexcept;
  /// The note of a scenario that leaves controller.model out (VesselParams::design_model_origin).
  static constexpr std::string_view design_model_origin =
      "the design model is SIMotter's for the Otter (T = 1 s, K = 1/M66 with the payload at the origin)";

  [[nodiscard]] const OtterParams& params() const noexcept { return params_; }
  [[nodiscard]] const OtterConstants& constants() const noexcept { return constants_; }

 private:
  OtterParams params_;
  OtterConstants constants_;
  double inverse_time_constant_ = 0.0;  ///< 1/T_n [1/s]
  double crossflow_coefficient_ = 0.0;  ///< -rho T Cd_2D dx / 2 [kg/m^2] (M53f)
  double payload_weight_ = 0.0;         ///< m_p g [N]
};

static_assert(Vessel<Otter>);
static_assert(VesselTakesSurge<Otter>);

}  // namespace trackline
