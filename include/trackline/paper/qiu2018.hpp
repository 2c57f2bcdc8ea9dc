#pragma once
/// @file
/// The paper's three cases and its Table 2, as data (Qiu et al., IJICIC 14(6), 2018).

#include <array>
#include <string_view>

#include "trackline/core/spelling.hpp"
#include "trackline/sim/scenario.hpp"

namespace trackline::paper {

/// Which parameter set: the defaults that reproduce Table 2, or the values the paper prints.
enum class ParameterSet { reproduction, printed };

/// Their names in reproduce's outputs (core/spelling.hpp).
[[nodiscard]] constexpr auto spellings(std::type_identity<ParameterSet>) noexcept {
  return std::array{Spelling{ParameterSet::reproduction, "default"}, Spelling{ParameterSet::printed, "printed"}};
}

/// The paper's cases 1-3 (section 5, eq. 65-66).
inline constexpr int case_count = 3;

/// The scenario of `paper_case` (1..3) with `controller`, under parameter set `set`.
/// Printed set: NDO-TLC omega_n = 2 rad/s, FDO epsilon = 4 1/s (paper section 5).
/// @throws ParameterError if paper_case is not 1, 2 or 3.
[[nodiscard]] Scenario case_scenario(int paper_case, ControllerType controller,
                                     ParameterSet set = ParameterSet::reproduction);

/// Table 2 of the paper: ITAE of w_e, by controller and case.
[[nodiscard]] double table2_itae(ControllerType controller, int paper_case);

/// The controllers in the order of Table 2's columns.
inline constexpr std::array<ControllerType, 3> table2_controllers{ControllerType::tlc, ControllerType::ndo_tlc,
                                                                  ControllerType::fdo_tlc};

}  // namespace trackline::paper
