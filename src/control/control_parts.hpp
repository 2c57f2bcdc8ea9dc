#pragma once
/// @file
/// What the controller sources (src/control/*.cpp) share: the key paths of the messages and
/// the 2x2 Lyapunov solver without its Hurwitz check. Private to src/control: not installed.
#include <cmath>
#include <limits>
#include <string>

#include "trackline/core/error.hpp"

#include "trackline/control/lyapunov.hpp"

namespace trackline {

namespace control_parts {

/// "where.name", the key path of a section's field in a message.
inline std::string field(const char* where, const char* name) { return std::string(where) + '.' + name; }

/// The one derived rule of a value `symbol` whose square the law forms (`square`, e.g.
/// "tau1 = omega_n^2"): the square must be a finite, nonzero double, which holds for about
/// sqrt(DBL_MIN) < |value| < sqrt(DBL_MAX). Not a table range: the limits are the double's,
/// not the model's, and the exact edge is where the square rounds to 0 or inf.
inline std::string finite_square_rule(const char* square, const char* symbol) {
  return std::string("must have a finite, nonzero ") + square + " (about " +
         format_short(std::sqrt(std::numeric_limits<double>::min()), 2) + " < " + symbol + " < " +
         format_short(std::sqrt(std::numeric_limits<double>::max()), 2) + ")";
}

/// P of P A + A^T P = -Q for a 2x2 A with det(M) != 0 (M19): the three distinct entries by
/// Cramer's rule; NaN or inf entries when the system is singular or overflows.
Matrix2 lyapunov_2x2(const Matrix2& A, const Matrix2& Q) noexcept;

}  // namespace control_parts

}  // namespace trackline
