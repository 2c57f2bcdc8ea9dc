#pragma once
/// @file
/// A broken run-time invariant (docs/reliability.md, "Invariant harness"): the type that the
/// checks of sim/invariants.hpp and each model's own checks return.

#include <string_view>

namespace trackline {

/// The first broken invariant: which rule, the offending value and the bound it broke.
struct InvariantViolation {
  std::string_view rule;  ///< e.g. "|rudder| <= rudder.max_angle" (a string literal)
  double value;           ///< what was found
  double bound;           ///< the limit (NaN for "must be finite")
};

/// Relative slack for bounds that round-off may touch (a clamp is exact; a sum of states is not).
inline constexpr double invariant_slack = 1e-9;

}  // namespace trackline
