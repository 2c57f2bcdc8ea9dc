#include "trackline/sim/invariants.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace trackline {

namespace {
bool enabled_by_environment() noexcept {
  const char* value = std::getenv("TRACKLINE_CHECK_INVARIANTS");
  return value != nullptr && *value != '\0' && std::strcmp(value, "0") != 0;
}

// Atomic so that sweep threads may read it while nothing writes it; relaxed is enough, it is
// set before runs start.
std::atomic<bool>& checks() noexcept {
  static std::atomic<bool> flag{enabled_by_environment()};
  return flag;
}
}  // namespace

bool invariant_checks_enabled() noexcept { return checks().load(std::memory_order_relaxed); }

void set_invariant_checks(bool enabled) noexcept { checks().store(enabled, std::memory_order_relaxed); }

void invariant_failure(const InvariantViolation& violation, std::int64_t step, double time) noexcept {
  std::fprintf(stderr, "trackline: invariant violated at step %lld (t = %.17g s): %.*s: value %.17g, bound %.17g\n",
               static_cast<long long>(step), time, static_cast<int>(violation.rule.size()), violation.rule.data(),
               violation.value, violation.bound);
  std::fflush(stderr);
  std::abort();
}

}  // namespace trackline
