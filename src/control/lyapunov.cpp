// The algebraic Lyapunov equation P A + A^T P + Q = 0 for 2x2 systems (M19).
#include "control_parts.hpp"
#include "trackline/control/lyapunov.hpp"
#include "trackline/core/error.hpp"

namespace trackline {

using control_parts::lyapunov_2x2;

Matrix2 solve_lyapunov(const Matrix2& A, const Matrix2& Q) {
  // Hurwitz test for 2x2: trace < 0 and det > 0.
  const double trace = A[0][0] + A[1][1];
  const double det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  if (!(trace < 0.0 && det > 0.0)) throw_parameter_error("solve_lyapunov: trace(A)", trace, "with det(A) > 0 required (A must be Hurwitz)");
  return lyapunov_2x2(A, Q);
}

namespace control_parts {

Matrix2 lyapunov_2x2(const Matrix2& A, const Matrix2& Q) noexcept {
  // Unknowns p = (p11, p12, p22); the three distinct entries of P A + A^T P = -Q:
  //   (1,1): 2 a11 p11 + 2 a21 p12                 = -q11
  //   (1,2): a12 p11 + (a11 + a22) p12 + a21 p22   = -q12
  //   (2,2): 2 a12 p12 + 2 a22 p22                 = -q22
  const double a11 = A[0][0], a12 = A[0][1], a21 = A[1][0], a22 = A[1][1];
  const double M[3][3] = {{2 * a11, 2 * a21, 0.0}, {a12, a11 + a22, a21}, {0.0, 2 * a12, 2 * a22}};
  const double rhs[3] = {-Q[0][0], -Q[0][1], -Q[1][1]};
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(M);
  double p[3];
  for (int k = 0; k < 3; ++k) {  // Cramer's rule: well conditioned for the 3x3 of a Hurwitz 2x2
    double Mk[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Mk[i][j] = (j == k) ? rhs[i] : M[i][j];
    p[k] = det3(Mk) / d;
  }
  return {{{p[0], p[1]}, {p[1], p[2]}}};
}

}  // namespace control_parts

}  // namespace trackline
