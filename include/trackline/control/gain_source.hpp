#pragma once
/// @file
/// Where the controllers' gains come from: `controller.gains` (docs/tuning.md).

#include <array>
#include <type_traits>

#include "trackline/core/spelling.hpp"

namespace trackline {

/// `controller.gains`: the gains from the design rule D1-D17 (docs/tuning.md), or as written.
enum class GainSource : unsigned char {
  /// Each gain key the scenario does not set is derived from the design model (K, T, alpha,
  /// U) and the yaw input's limits (docs/tuning.md, D1-D17); a key the scenario sets keeps
  /// its value, and the rules after it use that value. On the paper's vessel without rudder
  /// limits the rule gives the paper's gains exactly (default).
  derived,
  /// Every gain as written or, where not written, trackline's defaults (the paper's).
  given,
};

/// The scenario file's spellings, in the docs' order (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<GainSource>) noexcept {
  return std::array{Spelling{GainSource::derived, "derived"}, Spelling{GainSource::given, "given"}};
}

}  // namespace trackline
