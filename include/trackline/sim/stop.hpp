#pragma once
/// @file
/// A request from outside to stop the runs under way (Python's Ctrl-C): the runner polls it
/// every stop_poll_steps steps, so that a long run can be interrupted without a cost in its
/// step (one counter test), and simulate(const Scenario&) then throws RunStopped.

#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace trackline {

/// Asked every stop_poll_steps steps, on whichever thread runs: true stops the run. It must
/// be noexcept and must not allocate on the runner's behalf (it may take a lock of its own).
using StopCheck = bool (*)() noexcept;

/// Steps between two polls: 2^16, about 20-50 ms of a run (docs/reliability.md section 17).
inline constexpr std::int64_t stop_poll_steps = std::int64_t{1} << 16;

namespace detail {
inline std::atomic<StopCheck> stop_check{nullptr};
}  // namespace detail

/// Installs `check` (nullptr: none, the default) for every run started or under way; returns
/// the one it replaces.
inline StopCheck set_stop_check(StopCheck check) noexcept { return detail::stop_check.exchange(check); }

/// Whether the installed check asks to stop (false without one). Out of line and cold: the
/// runner's loop calls it once in stop_poll_steps steps, so it has no business in the
/// loop's code.
[[nodiscard]] __attribute__((noinline, cold)) inline bool stop_requested() noexcept {
  const StopCheck check = detail::stop_check.load(std::memory_order_relaxed);
  return check != nullptr && check();
}

/// Thrown by simulate(const Scenario&) for a run that stop_requested() ended: there is no
/// result to report, only that it was stopped.
class RunStopped : public std::runtime_error {
 public:
  RunStopped() : std::runtime_error("the run was stopped before its end") {}
};

}  // namespace trackline
