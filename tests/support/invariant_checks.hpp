#pragma once
// The invariant harness in the test suite (include/trackline/sim/invariants.hpp): on for every
// simulation, off only inside the scope of a test of a deliberately failing run.

#include "trackline/sim/invariants.hpp"

namespace trackline::test {

/// Sets the harness for its lifetime, then restores what it was.
class ScopedInvariantChecks {
 public:
  explicit ScopedInvariantChecks(bool enabled) noexcept : was_(invariant_checks_enabled()) {
    set_invariant_checks(enabled);
  }
  ~ScopedInvariantChecks() { set_invariant_checks(was_); }
  ScopedInvariantChecks(const ScopedInvariantChecks&) = delete;
  ScopedInvariantChecks& operator=(const ScopedInvariantChecks&) = delete;

 private:
  bool was_;
};

/// The harness off (a run meant to end non_finite).
struct InvariantChecksOff : ScopedInvariantChecks {
  InvariantChecksOff() noexcept : ScopedInvariantChecks(false) {}
};

/// The harness on (a test of the harness itself, also when run by hand without ctest).
struct InvariantChecksOn : ScopedInvariantChecks {
  InvariantChecksOn() noexcept : ScopedInvariantChecks(true) {}
};

}  // namespace trackline::test
