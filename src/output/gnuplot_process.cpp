// The gnuplot process manager (output/gnuplot.hpp): spawning, waiting, the timeout and the
// kill. The scripts it runs are written by plot_scripts.cpp.
#include "trackline/output/gnuplot.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <new>
#include <system_error>
#include <thread>

#include "trackline/core/error.hpp"
#include "trackline/output/atomic_file.hpp"
#include "trackline/output/plot.hpp"  // gnuplot_string: the -e assignments are gnuplot text

extern char** environ;

namespace trackline::io {
namespace fs = std::filesystem;

std::optional<fs::path> find_program(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    // An empty PATH entry means the current directory (POSIX).
    const fs::path candidate = (entry.empty() ? fs::path(".") : fs::path(entry)) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

namespace {

/// posix_spawn's attributes for gnuplot: its own process group (so that a timeout or an
/// interrupt can kill it and anything it started), the signals trackline ignores or handles
/// back at their defaults, and nothing blocked.
class SpawnAttributes {
 public:
  SpawnAttributes() {
    if (::posix_spawnattr_init(&attributes_) != 0) throw std::bad_alloc();
    sigset_t defaults;
    sigemptyset(&defaults);
    for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
    sigset_t none;
    sigemptyset(&none);
    ::posix_spawnattr_setsigdefault(&attributes_, &defaults);
    ::posix_spawnattr_setsigmask(&attributes_, &none);
    ::posix_spawnattr_setpgroup(&attributes_, 0);
    ::posix_spawnattr_setflags(&attributes_, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  }
  ~SpawnAttributes() { ::posix_spawnattr_destroy(&attributes_); }
  SpawnAttributes(const SpawnAttributes&) = delete;
  SpawnAttributes& operator=(const SpawnAttributes&) = delete;
  const posix_spawnattr_t* get() const noexcept { return &attributes_; }

 private:
  posix_spawnattr_t attributes_;
};

}  // namespace

std::vector<std::string> run_gnuplot(const fs::path& gnuplot, const std::vector<GnuplotJob>& jobs, double timeout_s) {
  using clock = std::chrono::steady_clock;
  const double timeout = timeout_s;
  std::vector<std::string> failures(jobs.size());
  std::vector<pid_t> children(jobs.size(), 0);
  const SpawnAttributes attributes;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const GnuplotJob& job = jobs[i];
    std::string assignments;
    for (const auto& [name, value] : job.variables) assignments += name + " = " + gnuplot_string(value) + "; ";
    std::string program = gnuplot.string(), flag = "-e", script = job.script.string();
    std::array<char*, 5> argv{program.data(), flag.data(), assignments.data(), script.data(), nullptr};
    pid_t pid = 0;
    int error = 0;
    {
      // No interrupt between the spawn and the registration: the handler must know the child.
      const InterruptsBlocked quiet;
      error = ::posix_spawn(&pid, program.c_str(), nullptr, attributes.get(), argv.data(), environ);
      if (error == 0) (void)register_child_group(pid);
    }
    if (error != 0) {
      failures[i] = "cannot run " + program + " on " + job.label + ": " + std::strerror(error);
      continue;
    }
    children[i] = pid;
  }
  // Reap every child started, even after a failure, so none outlives the batch it writes;
  // past the deadline the rest are killed with their process groups.
  const auto deadline = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(timeout));
  const auto judge = [&](std::size_t i, int status) {
    unregister_child_group(children[i]);
    children[i] = 0;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    failures[i] = "gnuplot failed on " + jobs[i].label +
                  (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                     : " (killed by signal " + std::to_string(WTERMSIG(status)) + ")");
  };
  while (true) {
    bool running = false;
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (children[i] == 0) continue;
      int status = 0;
      const pid_t done = ::waitpid(children[i], &status, WNOHANG);
      if (done == children[i]) {
        judge(i, status);
      } else if (done < 0 && errno != EINTR) {
        failures[i] = "cannot wait for gnuplot on " + jobs[i].label + ": " + std::strerror(errno);
        unregister_child_group(children[i]);
        children[i] = 0;
      } else {
        running = true;
      }
    }
    if (!running) break;
    if (clock::now() >= deadline) {
      for (std::size_t i = 0; i < children.size(); ++i) {
        if (children[i] == 0) continue;
        ::kill(-children[i], SIGKILL);
        int status = 0;
        while (::waitpid(children[i], &status, 0) < 0 && errno == EINTR) {
        }
        unregister_child_group(children[i]);
        children[i] = 0;
        failures[i] = "gnuplot did not finish " + jobs[i].label + " within " + format_short(timeout, 6) +
                      " s (--figure-timeout); killed";
      }
      break;
    }
    // 10 ms: a figure takes 50 ms to seconds; polling costs nothing measurable.
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return failures;
}

}  // namespace trackline::io
