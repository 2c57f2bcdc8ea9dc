#pragma once
/// @file
/// What the controller sources (src/control/*.cpp) share: the key paths of the messages and
/// the 2x2 Lyapunov solver without its Hurwitz check. Private to src/control: not installed.
#include <string>

#include "trackline/control/lyapunov.hpp"

namespace trackline {

namespace control_parts {

/// "where.name", the key path of a section's field in a message.
inline std::string field(const char* where, const char* name) { return std::string(where) + '.' + name; }

/// P of P A + A^T P = -Q for a 2x2 A with det(M) != 0 (M19): the three distinct entries by
/// Cramer's rule; NaN or inf entries when the system is singular or overflows.
Matrix2 lyapunov_2x2(const Matrix2& A, const Matrix2& Q) noexcept;

}  // namespace control_parts

}  // namespace trackline
