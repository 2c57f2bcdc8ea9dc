/// @file
/// The CLI's handling of SIGINT, SIGTERM and SIGHUP: process-wide state, so the application's
/// and not the library's (the library offers io::clean_up_after_interrupt, which this calls).

#include <signal.h>

#include <cerrno>

#include "commands.hpp"
#include "trackline/output/atomic_file.hpp"

namespace trackline::cli {

namespace {

extern "C" void clean_up_and_reraise(int signal_number) {
  const int saved_errno = errno;
  io::clean_up_after_interrupt();
  // The default action, taken when the handler returns and the signal is unblocked: the
  // process ends "killed by signal", as the shell expects of an interrupted command.
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
  errno = saved_errno;
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = clean_up_and_reraise;
  sigemptyset(&action.sa_mask);
  // While it runs, the other two wait: one cleanup, then the first signal's default action.
  for (int s : io::interrupt_signals) sigaddset(&action.sa_mask, s);
  for (int s : io::interrupt_signals) {
    // A signal ignored when trackline started (nohup, a background job of a non-interactive
    // shell) stays ignored, as the caller asked.
    struct sigaction previous {};
    if (::sigaction(s, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
    ::sigaction(s, &action, nullptr);
  }
}

}  // namespace trackline::cli
