#pragma once
/// @file
/// The algebraic Lyapunov equation P A + A^T P + Q = 0 for 2x2 systems (paper eq. 51 with
/// P' = 0, model.md M19).

#include <array>

namespace trackline {

using Matrix2 = std::array<std::array<double, 2>, 2>;

/// Solves P A + A^T P + Q = 0 for symmetric P, A Hurwitz, Q symmetric.
/// @throws ParameterError if A is not Hurwitz (the solution would not be positive definite).
[[nodiscard]] Matrix2 solve_lyapunov(const Matrix2& A, const Matrix2& Q);

}  // namespace trackline
