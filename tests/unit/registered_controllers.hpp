#pragma once
// The registry's controllers (control/controller.hpp) as a GoogleTest type list, so that a
// typed suite covers every registered controller, including the next one added.

#include <gtest/gtest.h>

#include "trackline/control/controller.hpp"

namespace trackline::test {

template <class List>
struct AsTestTypes;
template <class... C>
struct AsTestTypes<ControllerList<C...>> {
  using type = ::testing::Types<C...>;
};

/// ::testing::Types of every registered controller class, in registry order.
using RegisteredControllers = AsTestTypes<Controllers>::type;

}  // namespace trackline::test
