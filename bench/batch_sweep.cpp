// A Monte Carlo sweep of paper case 3 through the batch engine or the scalar loop, for the
// throughput of issue 26 requirement 3 (docs/performance.md, "The batch engine"): CASES cases
// of one controller with the vessel's K and T, the guidance gain and the start drawn at
// random (a fixed seed), run in lanes LANES wide (1: each through simulate(), the scalar
// sweep), on the machine's widest instruction set or the one named. Prints the cases per CPU
// second and a digest of every result's bytes, which must be the same for every LANES.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string_view>
#include <vector>

#include "trackline/paper/qiu2018.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// FNV-1a over the bytes of every metric, status and step count.
std::uint64_t digest(const std::vector<trackline::RunResult>& results) {
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const trackline::RunResult& r : results) {
    add(&r.metrics, sizeof r.metrics);
    add(&r.steps, sizeof r.steps);
    const auto status = static_cast<int>(r.status);
    add(&status, sizeof status);
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 6) {
    std::fprintf(stderr, "usage: %s CONTROLLER CASES LANES [DURATION_S [sse2|avx2|avx512]]\n", argv[0]);
    return 64;
  }
  if (argc == 6) {
    const std::string_view isa = argv[5];
    trackline::limit_lane_instruction_set(isa == "sse2"   ? trackline::LaneInstructionSet::sse2
                                          : isa == "avx2" ? trackline::LaneInstructionSet::avx2
                                                          : trackline::LaneInstructionSet::avx512);
  }
  const auto type = trackline::parse_controller_type(argv[1]);
  if (!type) return 64;
  const long cases = std::strtol(argv[2], nullptr, 10);
  const long lanes = std::strtol(argv[3], nullptr, 10);
  std::mt19937_64 random(20261225);
  std::uniform_real_distribution<double> spread(-1.0, 1.0);
  std::vector<trackline::Validated<trackline::Scenario>> scenarios;
  scenarios.reserve(static_cast<std::size_t>(cases));
  for (long i = 0; i < cases; ++i) {
    trackline::Scenario s = trackline::paper::case_scenario(3, *type);
    if (argc >= 5) s.simulation.duration = std::strtod(argv[4], nullptr);
    s.vessel.of<trackline::Nomoto>().K *= 1.0 + 0.1 * spread(random);
    s.vessel.of<trackline::Nomoto>().T *= 1.0 + 0.1 * spread(random);
    s.controller.tlc.k *= 1.0 + 0.2 * spread(random);
    s.initial.y = 300.0 + 200.0 * spread(random);
    scenarios.emplace_back(s);
  }
  std::vector<const trackline::Validated<trackline::Scenario>*> batch;
  for (const auto& s : scenarios) batch.push_back(&s);
  const double start = cpu_seconds();
  const std::vector<trackline::RunResult> results = trackline::simulate_batch(batch, static_cast<std::size_t>(lanes));
  const double seconds = cpu_seconds() - start;
  std::printf("%s cases %ld lanes %ld (%s): %.3f s CPU, %.1f cases/s, digest %016llx\n", argv[1], cases, lanes,
              trackline::to_string(trackline::lane_instruction_set()), seconds, static_cast<double>(cases) / seconds,
              static_cast<unsigned long long>(digest(results)));
  return 0;
}
