#pragma once
// The invariant harness in the test suite (include/trackline/sim/invariants.hpp): on for every
// simulation, off only inside the scope of a test of a deliberately failing run.

#include "trackline/sim/invariants.hpp"

namespace trackline::test {

/// Turns the harness off for its lifetime (a run meant to end non_finite), then restores it.
class InvariantChecksOff {
 public:
  InvariantChecksOff() noexcept : was_(invariant_checks_enabled()) { set_invariant_checks(false); }
  ~InvariantChecksOff() { set_invariant_checks(was_); }
  InvariantChecksOff(const InvariantChecksOff&) = delete;
  InvariantChecksOff& operator=(const InvariantChecksOff&) = delete;

 private:
  bool was_;
};

/// Turns the harness on for its lifetime (a test of the harness itself), then restores it.
class InvariantChecksOn {
 public:
  InvariantChecksOn() noexcept : was_(invariant_checks_enabled()) { set_invariant_checks(true); }
  ~InvariantChecksOn() { set_invariant_checks(was_); }
  InvariantChecksOn(const InvariantChecksOn&) = delete;
  InvariantChecksOn& operator=(const InvariantChecksOn&) = delete;

 private:
  bool was_;
};

}  // namespace trackline::test
