#include "trackline/study/identification.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "trackline/core/error.hpp"
#include "trackline/output/report.hpp"

namespace trackline {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = 3.14159265358979323846;

/// Where each fitted quantity sits in the parameter vector p (-1: not fitted). The model
/// parameters theta = (a1, a3, b, c) = (1/T, alpha/T, K/T, K delta_0/T) come first (M61), then
/// the output-error fit's nuisance initial values r(0) and psi(0) (M63).
struct Layout {
  int a1 = 0;
  int a3 = -1;
  int b = -1;
  int c = -1;
  int model_count = 0;  ///< entries of theta
  int r0 = -1;
  int psi0 = -1;
  int count = 0;        ///< entries of p
};

Layout make_layout(const NomotoFitOptions& options, bool output_error, bool use_heading) {
  Layout l;
  int n = 1;
  if (options.fit_alpha) l.a3 = n++;
  l.b = n++;
  if (options.fit_rudder_offset) l.c = n++;
  l.model_count = n;
  if (output_error && options.fit_initial_yaw_rate) l.r0 = n++;
  if (output_error && use_heading) l.psi0 = n++;
  l.count = n;
  return l;
}

/// The model's right-hand side with its parameters read out of p once (M60 in the form M61):
/// f(r, delta) = -a1 (r + alpha_fixed r^3) - a3 r^3 + b delta + c  [rad/s^2]. With alpha held
/// fixed, a3 is absent and alpha_fixed enters through a1, so that alpha/T stays alpha_fixed/T.
struct Model {
  double a1, a3, b, c, alpha_fixed;

  Model(const Eigen::VectorXd& p, const Layout& l, double fixed)
      : a1(p[l.a1]),
        a3(l.a3 >= 0 ? p[l.a3] : 0.0),
        b(p[l.b]),
        c(l.c >= 0 ? p[l.c] : 0.0),
        alpha_fixed(l.a3 >= 0 ? 0.0 : fixed) {}

  [[nodiscard]] double f(double r, double delta) const noexcept {
    const double r3 = r * r * r;
    return -a1 * (r + alpha_fixed * r3) - a3 * r3 + b * delta + c;
  }
  /// df/dr [1/s], the yaw mode's local rate.
  [[nodiscard]] double f_r(double r) const noexcept {
    return -a1 * (1.0 + 3.0 * alpha_fixed * r * r) - 3.0 * a3 * r * r;
  }
};

/// The record as the fit uses it: the heading unwrapped, the channels chosen.
struct Data {
  double dt = 0.0;  ///< Delta [s]
  const std::vector<double>* rudder = nullptr;
  const std::vector<double>* r = nullptr;
  std::vector<double> psi;  ///< unwrapped heading [rad], empty when not used
  double heading_weight = 0.0;
  double alpha_fixed = 0.0;
  [[nodiscard]] std::size_t size() const noexcept { return r->size(); }
};

constexpr int max_parameters = 6;
/// The simulated state with its sensitivities: r, psi, dr/dp_j, dpsi/dp_j (M64).
using Augmented = std::array<double, 2 + 2 * max_parameters>;

/// Derivative of the augmented state (M62, M64): r' = f, psi' = r,
/// s_j' = f_r s_j + df/dp_j, q_j' = s_j.
Augmented augmented_derivative(const Augmented& y, double delta, const Model& m, const Layout& l,
                               bool sensitivities) noexcept {
  Augmented d{};
  const double r = y[0];
  d[0] = m.f(r, delta);
  d[1] = r;
  if (!sensitivities) return d;
  const double fr = m.f_r(r);
  const double r3 = r * r * r;
  for (int j = 0; j < l.count; ++j) {
    double fp = 0.0;
    if (j == l.a1) fp = -(r + m.alpha_fixed * r3);
    else if (j == l.a3) fp = -r3;
    else if (j == l.b) fp = delta;
    else if (j == l.c) fp = 1.0;
    d[2 + j] = fr * y[2 + j] + fp;
    d[2 + max_parameters + j] = y[2 + j];
  }
  return d;
}

/// Residuals e (simulated minus recorded: yaw rate rows, then w times heading rows) and, when
/// J is given, their Jacobian de/dp (M63-M64). RK4 with `substeps` steps per sample and the
/// rudder held over each sample (M62). The sensitivities are integrated by the same RK4
/// stages as the state, so J is the exact derivative of the discrete simulation, not an
/// approximation of the continuous one. Returns false if the simulation leaves the finite
/// numbers (a trial step with a3 < 0 can make r escape).
bool simulate(const Data& data, const Eigen::VectorXd& p, const Layout& l, int substeps, Eigen::VectorXd& e,
              Eigen::MatrixXd* J) {
  const Model m(p, l, data.alpha_fixed);
  const std::size_t n = data.size();
  const bool heading = !data.psi.empty();
  const std::size_t r_first = l.r0 >= 0 ? 0 : 1;  // r_0 is a residual only when r(0) is fitted
  const std::size_t r_rows = n - r_first;
  const std::size_t rows = r_rows + (heading ? n : 0);
  e.resize(static_cast<Eigen::Index>(rows));
  if (J) J->resize(static_cast<Eigen::Index>(rows), l.count);

  Augmented y{};
  y[0] = l.r0 >= 0 ? p[l.r0] : (*data.r)[0];
  y[1] = l.psi0 >= 0 ? p[l.psi0] : (heading ? data.psi[0] : 0.0);
  if (l.r0 >= 0) y[2 + l.r0] = 1.0;
  if (l.psi0 >= 0) y[2 + max_parameters + l.psi0] = 1.0;

  const double h = data.dt / substeps;
  const bool sens = J != nullptr;
  auto store = [&](std::size_t k) {
    if (k >= r_first) {
      const auto row = static_cast<Eigen::Index>(k - r_first);
      e[row] = y[0] - (*data.r)[k];
      if (J)
        for (int j = 0; j < l.count; ++j) (*J)(row, j) = y[2 + j];
    }
    if (heading) {
      const auto row = static_cast<Eigen::Index>(r_rows + k);
      e[row] = data.heading_weight * (y[1] - data.psi[k]);
      if (J)
        for (int j = 0; j < l.count; ++j) (*J)(row, j) = data.heading_weight * y[2 + max_parameters + j];
    }
  };
  store(0);
  const std::size_t width = 2 + (sens ? 2 * max_parameters : 0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double delta = (*data.rudder)[k];  // zero-order hold over [t_k, t_{k+1})
    for (int s = 0; s < substeps; ++s) {
      const Augmented k1 = augmented_derivative(y, delta, m, l, sens);
      Augmented stage{};
      for (std::size_t i = 0; i < width; ++i) stage[i] = y[i] + 0.5 * h * k1[i];
      const Augmented k2 = augmented_derivative(stage, delta, m, l, sens);
      for (std::size_t i = 0; i < width; ++i) stage[i] = y[i] + 0.5 * h * k2[i];
      const Augmented k3 = augmented_derivative(stage, delta, m, l, sens);
      for (std::size_t i = 0; i < width; ++i) stage[i] = y[i] + h * k3[i];
      const Augmented k4 = augmented_derivative(stage, delta, m, l, sens);
      for (std::size_t i = 0; i < width; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    if (!std::isfinite(y[0]) || std::abs(y[0]) > 1e6) return false;
    store(k + 1);
  }
  return e.allFinite() && (!J || J->allFinite());
}

/// The 0.975 quantile of Student's t with nu degrees of freedom: the Cornish-Fisher expansion
/// of t in 1/nu about the normal quantile (Abramowitz & Stegun 26.7.5), accurate to better
/// than 1e-4 for nu >= 10 (fit_nomoto has nu >= 14).
double t_quantile_975(double nu) {
  const double z = 1.959963984540054;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z, z9 = z7 * z * z;
  return z + (z3 + z) / (4.0 * nu) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * nu * nu * nu) +
         (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) / (92160.0 * nu * nu * nu * nu);
}

/// sigma^2 (J^T J)^-1 from the column-pivoted QR of J (J P = Q R, so (J^T J)^-1 =
/// P R^-1 R^-T P^T: no normal equations are formed). Entries of a rank-deficient J are inf.
Eigen::MatrixXd covariance(const Eigen::MatrixXd& J, double sigma2) {
  const Eigen::Index m = J.cols();
  // Scale the columns to unit norm first so that the rank decision is about directions, not
  // about units (a1 [1/s] and c [rad/s^2] differ by orders of magnitude).
  Eigen::VectorXd scale = J.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(scale[j] > 0.0)) scale[j] = 1.0;
  const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
  qr.setThreshold(1e-13);
  if (qr.rank() < m) return Eigen::MatrixXd::Constant(m, m, inf);
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(m, m).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));
  const Eigen::MatrixXd inner = Rinv * Rinv.transpose();
  const Eigen::MatrixXd unpivoted = qr.colsPermutation() * inner * qr.colsPermutation().transpose();
  return sigma2 * scale.cwiseInverse().asDiagonal() * unpivoted * scale.cwiseInverse().asDiagonal();
}

/// The equation-error estimate of theta (M61): rows r_{k+m} - r_k = sum over the window of
/// Delta [ -a1 (g(r_j) + g(r_{j+1}))/2 - a3 (r_j^3 + r_{j+1}^3)/2 + b delta_j + c ],
/// g(r) = r + alpha_fixed r^3, solved by column-pivoted Householder QR on unit-norm columns.
struct EquationError {
  Eigen::VectorXd theta;
  Eigen::MatrixXd covariance;
  std::size_t rows = 0;
};

EquationError equation_error(const Data& data, const Layout& l, int window) {
  const std::size_t n = data.size();
  const std::size_t w = static_cast<std::size_t>(window);
  const std::vector<double>& r = *data.r;
  const std::vector<double>& delta = *data.rudder;
  const double dt = data.dt;
  // Per-interval trapezoid terms, as prefix sums so a window of any length costs O(1).
  std::vector<std::array<double, 4>> prefix(n, {0.0, 0.0, 0.0, 0.0});
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double r3a = r[j] * r[j] * r[j], r3b = r[j + 1] * r[j + 1] * r[j + 1];
    const double ga = r[j] + data.alpha_fixed * r3a, gb = r[j + 1] + data.alpha_fixed * r3b;
    const std::array<double, 4> term{-0.5 * dt * (ga + gb), -0.5 * dt * (r3a + r3b), dt * delta[j], dt};
    for (int i = 0; i < 4; ++i) prefix[j + 1][i] = prefix[j][i] + term[i];
  }
  const std::size_t rows = n - w;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(rows), l.model_count);
  Eigen::VectorXd y(static_cast<Eigen::Index>(rows));
  for (std::size_t k = 0; k < rows; ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    y[row] = r[k + w] - r[k];
    auto window_sum = [&](int i) { return prefix[k + w][i] - prefix[k][i]; };
    A(row, l.a1) = window_sum(0);
    if (l.a3 >= 0) A(row, l.a3) = window_sum(1);
    A(row, l.b) = window_sum(2);
    if (l.c >= 0) A(row, l.c) = window_sum(3);
  }
  Eigen::VectorXd scale = A.colwise().norm().transpose();
  const char* names[] = {"1/T", "alpha/T", "K/T", "the rudder offset"};
  for (Eigen::Index j = 0; j < A.cols(); ++j)
    if (!(scale[j] > 0.0)) {
      const int which = j == l.a1 ? 0 : j == l.a3 ? 1 : j == l.b ? 2 : 3;
      throw ParameterError("ManoeuvreRecord",
                           std::string("the record does not determine ") + names[which] +
                               ": its regressor is zero throughout (a yaw rate that is zero throughout?)");
    }
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(As);
  qr.setThreshold(1e-12);
  if (qr.rank() < A.cols())
    throw ParameterError("ManoeuvreRecord",
                         "the record does not determine the model: the equation-error regressors (yaw rate, "
                         "its cube, rudder, constant) are linearly dependent (rank " +
                             std::to_string(qr.rank()) + " of " + std::to_string(A.cols()) +
                             "); a constant yaw rate or a rudder that follows the yaw rate exactly cannot be "
                             "identified");
  EquationError out;
  out.theta = scale.cwiseInverse().asDiagonal() * qr.solve(y);
  out.rows = rows;
  const Eigen::VectorXd residual = A * out.theta - y;
  const double dof = static_cast<double>(rows) - static_cast<double>(A.cols());
  out.covariance = covariance(A, residual.squaredNorm() / dof);
  return out;
}

/// The delta method (M66): (T, K, alpha, delta_0) = (1/a1, b/a1, a3/a1, c/b), its Jacobian G
/// with respect to theta, Cov = G Cov_theta G^T.
struct Physical {
  Eigen::Vector4d value;  ///< K, T, alpha, delta_0
  Eigen::Matrix4d covariance;
};

Physical to_physical(const Eigen::VectorXd& p, const Eigen::MatrixXd& cov_p, const Layout& l, double alpha_fixed) {
  const double a1 = p[l.a1];
  const double a3 = l.a3 >= 0 ? p[l.a3] : 0.0;
  const double b = p[l.b];
  const double c = l.c >= 0 ? p[l.c] : 0.0;
  Physical out;
  out.value << b / a1, 1.0 / a1, l.a3 >= 0 ? a3 / a1 : alpha_fixed, c / b;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(4, l.count);
  G(0, l.a1) = -b / (a1 * a1);
  G(0, l.b) = 1.0 / a1;
  G(1, l.a1) = -1.0 / (a1 * a1);
  if (l.a3 >= 0) {
    G(2, l.a1) = -a3 / (a1 * a1);
    G(2, l.a3) = 1.0 / a1;
  }
  if (l.c >= 0) {
    G(3, l.b) = -c / (b * b);
    G(3, l.c) = 1.0 / b;
  }
  if (!cov_p.allFinite()) {
    out.covariance = Eigen::Matrix4d::Constant(inf);
  } else {
    out.covariance = G * cov_p.topLeftCorner(l.count, l.count) * G.transpose();
  }
  return out;
}

FitParameter make_parameter(double value, double variance, bool fitted, double t) {
  FitParameter out;
  out.value = value;
  out.fitted = fitted;
  if (!fitted) {
    out.ci95_low = out.ci95_high = value;
    return out;
  }
  out.standard_error = std::isfinite(variance) ? std::sqrt(std::max(variance, 0.0)) : inf;
  out.ci95_low = value - t * out.standard_error;
  out.ci95_high = value + t * out.standard_error;
  return out;
}

std::string percent(double fraction) { return format_short(fraction * 100.0, 2) + " %"; }

void append_warning(std::string& warning, const std::string& text) {
  if (!warning.empty()) warning += ' ';
  warning += text;
}

}  // namespace

void ManoeuvreRecord::validate() const {
  if (!(std::isfinite(sample_time) && sample_time > 0.0))
    throw_parameter_error("ManoeuvreRecord.sample_time", sample_time, "must be finite and > 0 [s]");
  if (rudder.size() != yaw_rate.size())
    throw ParameterError("ManoeuvreRecord", "ManoeuvreRecord: rudder has " + std::to_string(rudder.size()) +
                                                " samples but yaw_rate has " + std::to_string(yaw_rate.size()) +
                                                "; they must be sampled together");
  if (yaw_rate.size() < minimum_samples)
    throw ParameterError("ManoeuvreRecord.yaw_rate",
                         "ManoeuvreRecord: the record is too short: " + std::to_string(yaw_rate.size()) +
                             " samples, at least " + std::to_string(minimum_samples) + " are needed");
  if (!heading.empty() && heading.size() != yaw_rate.size())
    throw ParameterError("ManoeuvreRecord.heading", "ManoeuvreRecord: heading has " + std::to_string(heading.size()) +
                                                        " samples but yaw_rate has " +
                                                        std::to_string(yaw_rate.size()) + "; give all or none");
  auto check_finite = [](const std::vector<double>& v, const char* name) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k]))
        throw_parameter_error(std::string("ManoeuvreRecord.") + name + "[" + std::to_string(k) + "]", v[k],
                              "must be finite (the record is not finite)");
  };
  check_finite(rudder, "rudder");
  check_finite(yaw_rate, "yaw_rate");
  check_finite(heading, "heading");
  const auto [lo, hi] = std::minmax_element(rudder.begin(), rudder.end());
  if (*hi - *lo <= 1e-9 * std::max(1.0, std::abs(*hi)))
    throw ParameterError("ManoeuvreRecord.rudder",
                         "ManoeuvreRecord: the rudder is constant (" + format_number(*lo) +
                             " rad throughout): there is nothing to identify, since a constant rudder cannot "
                             "separate the rudder gain from the offset; record a zig-zag or steps of the rudder");
}

void NomotoFitOptions::validate() const {
  if (!(std::isfinite(fixed_alpha) && fixed_alpha >= 0.0))
    throw_parameter_error("NomotoFitOptions.fixed_alpha", fixed_alpha, "must be finite and >= 0 [s^2]");
  if (!(std::isfinite(heading_weight) && heading_weight >= 0.0))
    throw_parameter_error("NomotoFitOptions.heading_weight", heading_weight, "must be finite and >= 0 [1/s]");
  if (equation_error_window < 1)
    throw_parameter_error("NomotoFitOptions.equation_error_window", equation_error_window, "must be >= 1");
  if (substeps < 0 || substeps > 1000)
    throw_parameter_error("NomotoFitOptions.substeps", substeps, "must be in [0, 1000] (0: automatic)");
  if (max_iterations < 1)
    throw_parameter_error("NomotoFitOptions.max_iterations", max_iterations, "must be >= 1");
  if (!(std::isfinite(tolerance) && tolerance > 0.0))
    throw_parameter_error("NomotoFitOptions.tolerance", tolerance, "must be finite and > 0");
  if (!(std::isfinite(alpha_contribution_threshold) && alpha_contribution_threshold > 0.0 &&
        alpha_contribution_threshold < 1.0))
    throw_parameter_error("NomotoFitOptions.alpha_contribution_threshold", alpha_contribution_threshold,
                          "must be in (0, 1)");
}

NomotoParams NomotoFit::as_params(double speed_m_per_s) const {
  NomotoParams p{K.value, T.value, std::max(alpha.value, 0.0), speed_m_per_s};
  p.validate("NomotoFit.as_params");
  return p;
}

NomotoFit fit_nomoto(const ManoeuvreRecord& record, const NomotoFitOptions& options) {
  record.validate();
  options.validate();
  const std::size_t n = record.yaw_rate.size();
  if (static_cast<std::size_t>(options.equation_error_window) + ManoeuvreRecord::minimum_samples / 2 > n)
    throw_parameter_error("NomotoFitOptions.equation_error_window", options.equation_error_window,
                          "leaves too few equation-error rows for a record of " + std::to_string(n) + " samples");

  Data data;
  data.dt = record.sample_time;
  data.rudder = &record.rudder;
  data.r = &record.yaw_rate;
  data.alpha_fixed = options.fit_alpha ? 0.0 : options.fixed_alpha;
  const bool use_heading = options.output_error && !record.heading.empty() && options.heading_weight > 0.0;
  if (use_heading) {
    // Unwrap: a compass wraps at +-pi, the model's heading does not.
    data.psi.resize(n);
    data.psi[0] = record.heading[0];
    for (std::size_t k = 1; k < n; ++k)
      data.psi[k] = data.psi[k - 1] + std::remainder(record.heading[k] - record.heading[k - 1], 2.0 * pi);
    data.heading_weight = options.heading_weight;
  }

  // ---- equation error (M61): the start, or the answer when !output_error ------------------
  const Layout ee_layout = make_layout(options, false, false);
  const EquationError ee = equation_error(data, ee_layout, options.equation_error_window);

  const Layout l = make_layout(options, options.output_error, use_heading);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(l.count);
  p.head(l.model_count) = ee.theta;
  if (l.r0 >= 0) p[l.r0] = record.yaw_rate[0];
  if (l.psi0 >= 0) p[l.psi0] = data.psi[0];

  double r_max = 0.0;
  for (double r : record.yaw_rate) r_max = std::max(r_max, std::abs(r));

  NomotoFit fit;
  // RK4 steps per sample: h |df/dr| <= 0.05 at the start and the largest recorded |r| keeps
  // RK4's relative error per step near (0.05)^5/120 = 3e-9, far below any measurement noise.
  int substeps = options.substeps;
  if (substeps == 0) {
    const Model start(p, l, data.alpha_fixed);
    const double rate = std::abs(start.a1) * (1.0 + 3.0 * data.alpha_fixed * r_max * r_max) +
                        3.0 * std::abs(start.a3) * r_max * r_max;
    substeps = static_cast<int>(std::clamp(std::ceil(data.dt * rate / 0.05), 1.0, 1000.0));
  }
  fit.substeps = substeps;

  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  Eigen::MatrixXd cov_p;
  std::size_t fitted_count = static_cast<std::size_t>(l.count);

  if (options.output_error) {
    // ---- output error (M63-M64): Levenberg-Marquardt with Marquardt's scaling -------------
    if (!simulate(data, p, l, substeps, e, &J))
      throw ParameterError("ManoeuvreRecord",
                           "the equation-error start " + format_number(p[l.a1]) +
                               " 1/s for 1/T simulates to a non-finite yaw rate; the record does not fit M60");
    double ssr = e.squaredNorm();
    Eigen::VectorXd D = J.colwise().norm().transpose();
    for (Eigen::Index j = 0; j < D.size(); ++j)
      if (!(D[j] > 0.0)) D[j] = 1.0;
    double lambda = 1e-3;
    Eigen::VectorXd e_trial;
    Eigen::MatrixXd J_trial;
    const Eigen::Index rows = J.rows();
    const Eigen::Index m = l.count;
    Eigen::MatrixXd stacked(rows + m, m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(rows + m);
    int iteration = 0;
    for (; iteration < options.max_iterations && !fit.converged; ++iteration) {
      // min ||J dp + e||^2 + lambda ||D dp||^2 as one least-squares problem, by QR of the
      // stacked matrix [J; sqrt(lambda) D] (no normal equations: J^T J squares the condition).
      stacked.topRows(rows) = J;
      stacked.bottomRows(m) = (std::sqrt(lambda) * D).asDiagonal();
      rhs.head(rows) = -e;
      rhs.tail(m).setZero();
      const Eigen::VectorXd step = stacked.colPivHouseholderQr().solve(rhs);
      const Eigen::VectorXd p_trial = p + step;
      const bool finite = step.allFinite() && simulate(data, p_trial, l, substeps, e_trial, &J_trial);
      const double ssr_trial = finite ? e_trial.squaredNorm() : inf;
      if (ssr_trial <= ssr) {
        const double scaled_step = D.cwiseProduct(step).norm();
        const double scaled_p = D.cwiseProduct(p).norm();
        p = p_trial;
        e.swap(e_trial);
        J.swap(J_trial);
        ssr = ssr_trial;
        D = D.cwiseMax(J.colwise().norm().transpose());
        lambda = std::max(lambda / 10.0, 1e-12);
        if (scaled_step <= options.tolerance * (scaled_p + options.tolerance)) fit.converged = true;
      } else {
        lambda *= 10.0;
        // No step of any length lowers the sum any further: a minimum to working precision.
        if (lambda > 1e16) fit.converged = true;
      }
      if (ssr == 0.0) fit.converged = true;
    }
    fit.iterations = iteration;
    const double dof = static_cast<double>(e.size()) - static_cast<double>(m);
    cov_p = covariance(J, ssr / dof);
    fit.residual_count = static_cast<std::size_t>(e.size());
  } else {
    cov_p = ee.covariance;
    fit.converged = true;
    fit.residual_count = ee.rows;
    if (!simulate(data, p, l, substeps, e, nullptr))
      throw ParameterError("ManoeuvreRecord", "the equation-error estimate simulates to a non-finite yaw rate");
  }
  fit.degrees_of_freedom = fit.residual_count - fitted_count;
  const double t = t_quantile_975(static_cast<double>(fit.degrees_of_freedom));

  // ---- results in K, T, alpha, delta_0 (M66) ----------------------------------------------
  const Physical phys = to_physical(p, cov_p, l, data.alpha_fixed);
  fit.K = make_parameter(phys.value[0], phys.covariance(0, 0), true, t);
  fit.T = make_parameter(phys.value[1], phys.covariance(1, 1), true, t);
  fit.alpha = make_parameter(phys.value[2], phys.covariance(2, 2), options.fit_alpha, t);
  fit.rudder_offset = make_parameter(phys.value[3], phys.covariance(3, 3), options.fit_rudder_offset, t);
  fit.initial_yaw_rate = l.r0 >= 0 ? make_parameter(p[l.r0], cov_p(l.r0, l.r0), true, t)
                                   : make_parameter(record.yaw_rate[0], 0.0, false, t);

  // ---- residual statistics (of the simulated model, also for the equation-error fit) -------
  const std::size_t r_first = l.r0 >= 0 ? 0 : 1;
  const std::size_t r_rows = n - r_first;
  double ssr_r = 0.0, lag1 = 0.0;
  for (std::size_t i = 0; i < r_rows; ++i) {
    const double ei = e[static_cast<Eigen::Index>(i)];
    ssr_r += ei * ei;
    if (i + 1 < r_rows) lag1 += ei * e[static_cast<Eigen::Index>(i + 1)];
  }
  fit.residual_rms = std::sqrt(ssr_r / static_cast<double>(r_rows));
  fit.residual_autocorrelation = ssr_r > 0.0 ? lag1 / ssr_r : 0.0;
  if (use_heading) {
    const double ssr_psi = e.tail(static_cast<Eigen::Index>(n)).squaredNorm() / (data.heading_weight * data.heading_weight);
    fit.heading_residual_rms = std::sqrt(ssr_psi / static_cast<double>(n));
  }
  double mean_r = 0.0;
  for (double r : record.yaw_rate) mean_r += r;
  mean_r /= static_cast<double>(n);
  double sst = 0.0;
  for (std::size_t k = r_first; k < n; ++k) sst += (record.yaw_rate[k] - mean_r) * (record.yaw_rate[k] - mean_r);
  fit.r_squared = sst > 0.0 ? 1.0 - ssr_r / sst : nan;

  {
    std::ostringstream f;
    if (options.output_error)
      f << "output error: RK4 (" << substeps << " steps per sample, rudder held over each sample) through the "
        << "recorded rudder, yaw-rate residuals" << (use_heading ? " and heading residuals weighted " : "")
        << (use_heading ? format_short(data.heading_weight, 3) + " 1/s" : "")
        << ", Levenberg-Marquardt with forward sensitivities, started from the equation-error fit (model.md M60-M64)";
    else
      f << "equation error: trapezoidal integral over " << options.equation_error_window
        << "-sample windows, least squares by QR (model.md M61)";
    f << "; fitted: K, T" << (options.fit_alpha ? ", alpha" : "") << (options.fit_rudder_offset ? ", delta_0" : "")
      << (l.r0 >= 0 ? ", r(0)" : "") << (l.psi0 >= 0 ? ", psi(0)" : "");
    if (!options.fit_alpha) f << "; alpha fixed at " << format_number(data.alpha_fixed) << " s^2";
    fit.formulation = f.str();
  }

  // ---- warnings -----------------------------------------------------------------------------
  if (!fit.converged)
    append_warning(fit.warning, "The fit did not converge in " + std::to_string(fit.iterations) +
                                    " iterations; the estimates are the last accepted ones.");
  if (options.fit_alpha) {
    AlphaIdentifiability& id = fit.alpha_identifiability;
    const double alpha = fit.alpha.value;
    id.cubic_contribution = r_max > 0.0 ? std::abs(alpha) * r_max * r_max : 0.0;  // max|a r^3| / max|r|
    id.relative_standard_error = alpha != 0.0 ? fit.alpha.standard_error / std::abs(alpha) : inf;
    const double var1 = cov_p(l.a1, l.a1), var3 = cov_p(l.a3, l.a3);
    id.correlation_with_linear_term = var1 > 0.0 && var3 > 0.0 ? cov_p(l.a1, l.a3) / std::sqrt(var1 * var3) : nan;
    id.yaw_rate_needed = alpha > 0.0 ? std::sqrt(options.alpha_contribution_threshold / alpha) : inf;
    const bool excited = id.cubic_contribution >= options.alpha_contribution_threshold;
    const bool determined = id.relative_standard_error <= 0.5;
    id.identifiable = excited && determined;
    const std::string what_would =
        " To identify alpha, excite the cubic term: larger rudder angles and higher yaw rates, e.g. a 20/20 "
        "zig-zag, a turning circle at full rudder or a spiral test";
    if (!excited) {
      std::string text = "alpha cannot be identified from this record: the manoeuvre cannot excite the cubic term. "
                         "At the largest recorded yaw rate, " +
                         format_short(r_max, 3) + " rad/s, alpha r^3 is only " + percent(id.cubic_contribution) +
                         " of r (below " + percent(options.alpha_contribution_threshold) +
                         "), so the record cannot tell it from noise or from a small change of T.";
      text += what_would;
      if (std::isfinite(id.yaw_rate_needed))
        text += " (with alpha = " + format_short(alpha, 3) + " s^2 the yaw rate must reach about " +
                format_short(id.yaw_rate_needed, 3) + " rad/s)";
      text += ", or fix alpha (fit_alpha = false).";
      append_warning(fit.warning, text);
    } else if (!determined) {
      append_warning(fit.warning, "alpha is poorly determined by this record: its standard error is " +
                                      percent(id.relative_standard_error) +
                                      " of its value (the 95 % interval is wide and may contain 0)." + what_would +
                                      ".");
    }
    if (alpha < 0.0)
      append_warning(fit.warning, "The fitted alpha = " + format_short(alpha, 3) +
                                      " s^2 is negative, which M60 does not allow (r would escape in finite time); "
                                      "as_params and the YAML fragment use alpha = 0.");
  }
  if (std::abs(fit.residual_autocorrelation) > 0.5)
    append_warning(fit.warning,
                   "The yaw-rate residuals are correlated (lag-1 autocorrelation " +
                       format_short(fit.residual_autocorrelation, 2) +
                       "): the 95 % intervals assume white residuals and are too narrow, roughly by " +
                       format_short(std::sqrt((1.0 + std::abs(fit.residual_autocorrelation)) /
                                              std::max(1e-12, 1.0 - std::abs(fit.residual_autocorrelation))),
                                    2) +
                       "x; unmodelled dynamics or coloured disturbances are likely.");
  return fit;
}

std::string nomoto_model_yaml(const NomotoFit& fit, double speed_m_per_s, std::string_view comment,
                              const YawInput& input) {
  const NomotoParams params = fit.as_params(speed_m_per_s);
  std::ostringstream y;
  auto comment_lines = [&](std::string_view text) {
    // Every line of the text becomes a YAML comment, so no text can break the fragment.
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      // A carriage return or another control byte within a line is escaped: YAML would
      // take a CR as a line break, and the rest of the line would be read as YAML.
      y << "# " << io::terminal_text(text.substr(start, end - start)) << '\n';
      if (end == text.size()) break;
      start = end + 1;
    }
  };
  auto interval = [](const FitParameter& p) {
    if (!p.fitted) return std::string("fixed");
    return "95 % CI [" + format_number(p.ci95_low) + ", " + format_number(p.ci95_high) +
           "], SE " + format_number(p.standard_error);
  };
  y << "# controller.model identified by trackline (fit_nomoto, docs/model.md M60-M67)\n";
  if (!comment.empty()) comment_lines(comment);
  comment_lines(fit.formulation);
  y << "# yaw-rate residual RMS " << format_number(fit.residual_rms) << " rad/s, R^2 " << format_number(fit.r_squared)
    << ", " << fit.iterations << " iterations, " << (fit.converged ? "converged" : "NOT converged") << '\n';
  if (fit.rudder_offset.fitted)
    y << "# " << input.short_name << " offset " << (input.is_angle ? "delta_0" : "tau_N0") << " = "
      << format_number(fit.rudder_offset.value) << " " << input.unit << " (" << interval(fit.rudder_offset)
      << "); not part of controller.model\n";
  if (!fit.warning.empty()) comment_lines("warning: " + fit.warning);
  y << "controller:\n  model:\n";
  y << "    K: " << format_number(params.K) << "  # " << (input.is_angle ? std::string("1/s") : "rad/(s " + std::string(input.unit) + ")")
    << ", " << interval(fit.K) << '\n';
  y << "    T: " << format_number(params.T) << "  # s, " << interval(fit.T) << '\n';
  y << "    alpha: " << format_number(params.alpha) << "  # s^2, " << interval(fit.alpha)
    << (fit.alpha.value < 0.0 ? ", fitted " + format_number(fit.alpha.value) + " clipped to 0" : "") << '\n';
  y << "    speed: " << format_number(params.speed) << "  # m/s, given\n";
  return y.str();
}

}  // namespace trackline
