#pragma once
/// @file
/// Identification of the nonlinear first-order Nomoto model
///   T r' + r + alpha r^3 = K (delta + delta_0)                                  (model.md M60)
/// from a manoeuvre record (zig-zag, turning circle, spiral): an equation-error start solved
/// by QR (M61), refined by an output-error fit, Levenberg-Marquardt with forward sensitivities
/// (M62-M64), with standard errors and 95 % intervals from sigma^2 (J^T J)^-1 and the delta
/// method (M65-M66), and a statement of whether the record could excite alpha at all (M67).
/// Cold code: nothing here runs inside a control loop.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "trackline/core/vessel_params.hpp"
#include "trackline/core/yaw_input.hpp"

namespace trackline {

/// Equally spaced samples of one manoeuvre. Sample k is taken at t_k = k sample_time; the
/// rudder sample rudder[k] is taken to be held from t_k to t_{k+1} (zero-order hold, M62),
/// which is what a digital autopilot or a zig-zag logic that decides at the samples applies.
struct ManoeuvreRecord {
  double sample_time = 0.0;       ///< Delta [s]: finite and > 0
  std::vector<double> rudder;     ///< applied rudder delta_k [rad], held over [t_k, t_{k+1})
  std::vector<double> yaw_rate;   ///< measured yaw rate r_k [rad/s], same length as rudder
  std::vector<double> heading;    ///< measured heading psi_k [rad], optional (empty: none);
                                  ///< may be wrapped: it is unwrapped assuming |psi_{k+1} - psi_k| < pi

  /// Throws `ParameterError` ("ManoeuvreRecord.<field>...") unless sample_time is finite and
  /// > 0, rudder and yaw_rate have the same length >= `minimum_samples`, heading is empty or of
  /// that length, every value is finite (the message names the first bad index) and the
  /// rudder is not constant (a constant rudder cannot separate K from the offset, nor show
  /// the response to a change: there is nothing to identify).
  void validate() const;

  static constexpr std::size_t minimum_samples = 20;
};

/// How `fit_nomoto` fits. Validated once by `fit_nomoto` (`validate`).
struct NomotoFitOptions {
  /// Fit alpha [s^2]; when false alpha is held at `fixed_alpha` (e.g. 0 for the linear model).
  bool fit_alpha = true;
  double fixed_alpha = 0.0;  ///< alpha [s^2] used when !fit_alpha: finite and >= 0
  /// Fit the rudder offset delta_0 [rad] (a hull or rudder asymmetry, a mis-zeroed rudder
  /// indicator); when false delta_0 = 0.
  bool fit_rudder_offset = true;
  /// Refine the equation-error start by the output-error fit (M62-M64). false returns the
  /// equation-error estimate with its own intervals (M61), for comparison.
  bool output_error = true;
  /// Fit the initial yaw rate r(0) [rad/s] as a nuisance parameter of the output-error fit,
  /// so that the noise of the one sample r_0 does not bias the whole simulated response;
  /// when false the simulation starts from the recorded r_0 exactly.
  bool fit_initial_yaw_rate = true;
  /// Weight w [1/s] of the heading residuals when the record has a heading (M63): a heading
  /// error of 1 rad counts as a yaw-rate error of w rad/s. The maximum-likelihood weight is
  /// sigma_r / sigma_psi (gyro noise over compass noise); 0.1 1/s is 0.001 rad/s over
  /// 0.01 rad. 0 ignores the heading. The 95 % intervals are right only if w is that ratio.
  double heading_weight = 0.1;
  /// Samples m spanned by one equation-error row (M61): r_{k+m} - r_k against the
  /// trapezoidal integral over the m intervals. m >= 1; larger windows average noise.
  int equation_error_window = 1;
  /// RK4 steps per sample interval of the output-error simulation; 0 chooses the smallest
  /// number with h (1/T + 3 alpha max r^2 / T) <= 0.05 at the equation-error start (M62).
  int substeps = 0;
  int max_iterations = 50;   ///< Levenberg-Marquardt iterations (accepted or not): >= 1
  /// Convergence: the scaled step ||D dp|| <= tolerance (||D p|| + tolerance) (M64): finite, > 0.
  double tolerance = 1e-10;
  /// alpha counts as excited when its cubic term reaches this fraction of the linear term at
  /// the largest recorded yaw rate (M67): finite and in (0, 1).
  double alpha_contribution_threshold = 0.01;

  /// Throws `ParameterError` ("NomotoFitOptions.<field> = value rule") on a value out of range.
  void validate() const;
};

/// One fitted quantity: estimate, standard error and 95 % interval (value -/+ t SE, M65).
/// For a quantity that was not fitted (fixed by the options) the error is 0 and the interval
/// is the value itself.
struct FitParameter {
  double value = 0.0;
  double standard_error = 0.0;
  double ci95_low = 0.0;
  double ci95_high = 0.0;
  bool fitted = false;

  [[nodiscard]] bool contains(double x) const noexcept { return ci95_low <= x && x <= ci95_high; }
};

/// Whether the record determined alpha (M67).
struct AlphaIdentifiability {
  /// rho = max_k |alpha r_k^3| / max_k |r_k| over the recorded yaw rate, with the fitted alpha:
  /// the cubic term's share of the linear one at the largest yaw rate [-].
  double cubic_contribution = 0.0;
  /// SE(alpha) / |alpha| [-] (inf when alpha = 0).
  double relative_standard_error = 0.0;
  /// Correlation of the estimates of 1/T and alpha/T [-]: near +-1, the record cannot tell
  /// the cubic term from a change of T.
  double correlation_with_linear_term = 0.0;
  /// |r| [rad/s] at which the fitted alpha's cubic term would be `alpha_contribution_threshold`
  /// of r: sqrt(threshold / alpha) (inf when alpha <= 0). A manoeuvre must reach it.
  double yaw_rate_needed = 0.0;
  bool identifiable = false;
};

/// The result of `fit_nomoto`.
struct NomotoFit {
  FitParameter K;              ///< rudder gain [1/s]
  FitParameter T;              ///< yaw time constant [s]
  FitParameter alpha;          ///< cubic coefficient [s^2]
  FitParameter rudder_offset;  ///< delta_0 [rad]
  FitParameter initial_yaw_rate;  ///< r(0) [rad/s] (a nuisance parameter)
  double residual_rms = 0.0;          ///< sqrt(mean (r_hat_k - r_k)^2) of the simulated model [rad/s]
  double heading_residual_rms = 0.0;  ///< the same for the heading [rad] (0 when not used)
  double r_squared = 0.0;             ///< 1 - SSR_r / sum (r_k - mean r)^2 [-]
  /// Lag-1 autocorrelation of the yaw-rate residuals [-]: the intervals assume white
  /// residuals (about 0); at rho_1 they are too narrow by about sqrt((1 + rho_1)/(1 - rho_1)).
  double residual_autocorrelation = 0.0;
  std::size_t residual_count = 0;   ///< residuals in the fit (yaw rate and heading)
  std::size_t degrees_of_freedom = 0;  ///< residual_count - fitted parameters
  int iterations = 0;               ///< Levenberg-Marquardt iterations (0 for equation error)
  bool converged = false;
  int substeps = 0;                 ///< RK4 steps per sample of the simulation
  std::string formulation;          ///< what was fitted and how, in one line
  AlphaIdentifiability alpha_identifiability;  ///< meaningful when alpha.fitted
  /// Plain-English warnings (empty when none): alpha not identifiable and what would excite
  /// it, no convergence, correlated residuals, alpha < 0 (as_params uses 0).
  std::string warning;

  /// {K, T, max(alpha, 0), speed} validated (alpha < 0 is not a model trackline runs).
  /// @throws ParameterError if the fit is not a valid NomotoParams (e.g. T <= 0) or speed <= 0.
  [[nodiscard]] NomotoParams as_params(double speed_m_per_s) const;
};

/// Fits M60 to `record` (formulation in docs/model.md "Nomoto identification").
/// @throws ParameterError if the record or the options are invalid, or if the record does not
/// determine the linear part of the model (rank-deficient regression, e.g. yaw rate constant).
[[nodiscard]] NomotoFit fit_nomoto(const ManoeuvreRecord& record, const NomotoFitOptions& options = {});

/// A `controller.model` YAML fragment of `fit` (K, T, alpha as in `as_params`, speed), each
/// number by format_number (reads back exactly), the 95 % intervals, the rudder offset, the
/// residual and the warning as comments; `comment` (any text, one or more lines) heads it.
/// `input` is the yaw input the record was in: K's unit is 1/s per its unit ((rad/s)/(N m)
/// for the Otter's yaw moment), the offset is in its unit.
/// @throws ParameterError as `as_params`.
[[nodiscard]] std::string nomoto_model_yaml(const NomotoFit& fit, double speed_m_per_s, std::string_view comment,
                                            const YawInput& input = rudder_angle_input);

}  // namespace trackline
