// The 2x2 algebraic Lyapunov solver (control/lyapunov.hpp, paper eq. 51 with P' = 0).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "support/test_support.hpp"
#include "trackline/control/fdo_tlc.hpp"
#include "trackline/control/lyapunov.hpp"
#include "trackline/core/error.hpp"

namespace test_lyapunov {

using trackline::Matrix2;

Eigen::Matrix2d to_eigen(const Matrix2& m) {
  Eigen::Matrix2d e;
  e << m[0][0], m[0][1], m[1][0], m[1][1];
  return e;
}

// The paper's A_cl = [[0, 1], [-omega_n^2, -2 zeta omega_n]] with omega_n = 3, zeta = 0.7, Q = I.
// Solving by hand: p12 = 1/18 (entry 1,1), p22 = (1 + 2 p12)/8.4 (entry 2,2),
// p11 = 4.2 p12 + 9 p22 (entry 1,2).
TEST(Lyapunov, PaperGainsGiveTheKnownP) {
  const Matrix2 A{{{0.0, 1.0}, {-9.0, -4.2}}};
  const Matrix2 Q{{{1.0, 0.0}, {0.0, 1.0}}};
  const Matrix2 P = trackline::solve_lyapunov(A, Q);
  const double p12 = 1.0 / 18.0;
  const double p22 = (1.0 + 2.0 * p12) / 8.4;
  const double p11 = 4.2 * p12 + 9.0 * p22;
  EXPECT_NEAR(P[0][1], p12, 1e-15);
  EXPECT_NEAR(P[1][0], p12, 1e-15);
  EXPECT_NEAR(P[1][1], p22, 1e-15);
  EXPECT_NEAR(P[0][0], p11, 1e-14);
  // The values quoted in docs/model.md (M19), to their 4 decimals.
  EXPECT_NEAR(P[0][0], 1.4238, 5e-5);
  EXPECT_NEAR(P[0][1], 0.0556, 5e-5);
  EXPECT_NEAR(P[1][1], 0.1323, 5e-5);
  // FDO-TLC's constructor uses this P (its Xi = [p21 p22] e); its tau2 = 2 zeta omega_n is
  // 4.2 only to rounding, hence a tolerance rather than equality.
  const trackline::FdoTlc fdo{trackline::FdoTlcParams{}};
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) EXPECT_NEAR(fdo.lyapunov_matrix()[i][j], P[i][j], 1e-14);
}

// Random Hurwitz A (eigenvalue real parts <= -0.05, so P stays moderately conditioned) and
// random SPD Q: P A + A^T P + Q = 0 to 1e-12 relative to |Q| |P|-scaled round-off, P SPD.
TEST(Lyapunov, RandomHurwitzAndSpdSolve) {
  SCOPED_TRACE(trackline::test::seed_note());
  auto rng = trackline::test::engine(5);
  std::uniform_real_distribution<double> entry(-5.0, 5.0);
  int solved = 0;
  while (solved < 50 * trackline::test::cases()) {
    Eigen::Matrix2d A;
    A << entry(rng), entry(rng), entry(rng), entry(rng);
    if (A.eigenvalues().real().maxCoeff() > -0.05) continue;
    Eigen::Matrix2d L;
    L << entry(rng), 0.0, entry(rng), entry(rng);
    const Eigen::Matrix2d Q = L * L.transpose() + 0.01 * Eigen::Matrix2d::Identity();
    const Matrix2 P = trackline::solve_lyapunov({{{A(0, 0), A(0, 1)}, {A(1, 0), A(1, 1)}}},
                                                {{{Q(0, 0), Q(0, 1)}, {Q(1, 0), Q(1, 1)}}});
    const Eigen::Matrix2d Pe = to_eigen(P);
    const Eigen::Matrix2d residual = Pe * A + A.transpose() * Pe + Q;
    // Round-off in P A is about eps |P| |A|; the scale makes the bound independent of size.
    const double scale = Q.norm() + 2.0 * Pe.norm() * A.norm();
    EXPECT_LT(residual.norm() / scale, 1e-12) << "A =\n" << A << "\nQ =\n" << Q;
    EXPECT_EQ(P[0][1], P[1][0]);
    const Eigen::Vector2d lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Pe).eigenvalues();
    EXPECT_GT(lambda.minCoeff(), 0.0) << "P must be SPD for Hurwitz A and SPD Q";
    ++solved;
  }
}

TEST(Lyapunov, NonHurwitzThrows) {
  const Matrix2 Q{{{1.0, 0.0}, {0.0, 1.0}}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Matrix2 bad[] = {
      {{{1.0, 0.0}, {0.0, -2.0}}},   // saddle: trace < 0 but det < 0
      {{{0.5, 1.0}, {-1.0, 0.2}}},   // unstable focus
      {{{0.0, 1.0}, {-9.0, 0.0}}},   // undamped oscillator: trace 0
      {{{0.0, 1.0}, {0.0, -4.2}}},   // a zero eigenvalue: det 0
      {{{-1.0, 0.0}, {0.0, nan}}},   // not a matrix of numbers
  };
  for (const Matrix2& A : bad) EXPECT_THROW((void)trackline::solve_lyapunov(A, Q), trackline::ParameterError);
}

}  // namespace test_lyapunov
