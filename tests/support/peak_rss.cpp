// Runs a command and reports its peak resident set size, for the memory bound of the
// readers (docs/reliability.md, section 11; tests/cli/reader_bounds_tests.cmake):
//   trackline_peak_rss LIMIT_MB COMMAND [ARGS...]
// Prints "peak RSS: N kB" on stderr and exits with the command's exit code, or with 99 if
// its peak RSS exceeded LIMIT_MB (a memory check, not a timing). getrusage(RUSAGE_CHILDREN)
// after wait: ru_maxrss is the child's high-water mark in kB on Linux.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: trackline_peak_rss LIMIT_MB COMMAND [ARGS...]\n");
    return 2;
  }
  const long limit_kb = std::atol(argv[1]) * 1024;
  const pid_t child = fork();
  if (child < 0) return 2;
  if (child == 0) {
    execv(argv[2], argv + 2);
    std::perror("execv");
    _exit(127);
  }
  int status = 0;
  if (waitpid(child, &status, 0) != child) return 2;
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  std::fprintf(stderr, "peak RSS: %ld kB (limit %ld kB)\n", usage.ru_maxrss, limit_kb);
  if (usage.ru_maxrss > limit_kb) return 99;
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}
