#pragma once
// The registry's controllers (control/controller.hpp) as a GoogleTest type list, so that a
// typed suite covers every registered controller, including the next one added.

#include <gtest/gtest.h>

#include <bit>
#include <cstddef>
#include <cstdint>

#include "trackline/control/controller.hpp"
#include "trackline/sim/closed_loop.hpp"

namespace trackline::test {

template <class List>
struct AsTestTypes;
template <class... C>
struct AsTestTypes<ControllerList<C...>> {
  using type = ::testing::Types<C...>;
};

/// ::testing::Types of every registered controller class, in registry order.
using RegisteredControllers = AsTestTypes<Controllers>::type;

/// True when two controller states hold the same bits, component by component (whatever
/// the state's type: a std::array, or FDO-TLC's state with its adaptive weights).
template <class State>
bool bitwise_equal_state(const State& a, const State& b) {
  for (std::size_t i = 0; i < state_size_v<State>; ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

}  // namespace trackline::test
