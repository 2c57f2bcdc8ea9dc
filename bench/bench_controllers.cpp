// Google Benchmark: the cost of one controller update, of one closed-loop RK4 step (on the
// paper's line and on the shipped lawn-mower route), and of a whole paper run, per controller.
// Run pinned to one core: `taskset -c 0 trackline_bench`.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "support/line_plant.hpp"
#include "trackline/paper/qiu2018.hpp"
#include "trackline/scenario/scenario_file.hpp"
#include "trackline/sim/assembly.hpp"

namespace {

using namespace trackline;

// One sampled update(m, dt) along a realistic measurement sequence (case 3 trajectory at
// 100 Hz). The benchmark's time is the mean; each call is also timed on its own (steady_clock,
// whose own cost of about 20 ns is included) into a preallocated buffer, and the counters give
// the median, the 99.9th percentile and the worst call. On a general-purpose OS the worst call
// is set by interrupts and preemption, not by the controller; the 99.9th percentile is the
// honest figure for a real-time budget.
template <class C>
void BM_Update(benchmark::State& state) {
  const Scenario s = paper::case_scenario(3, controller_type_of<C>);
  std::vector<Measurement> trace;
  simulate(s, [&](const Sample& x) { trace.push_back(x.measurement); }, 1);
  Sampled<C> controller(make_controller_of<C>(s.controller));
  std::vector<double> call_ns;
  call_ns.reserve(1 << 22);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const ControlOutput out = controller.update(trace[i], s.simulation.step);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    if (call_ns.size() < call_ns.capacity()) call_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    if (++i == trace.size()) {
      i = 0;
      controller.reset();
    }
  }
  std::sort(call_ns.begin(), call_ns.end());
  const auto at = [&](double q) { return call_ns[static_cast<std::size_t>(q * static_cast<double>(call_ns.size() - 1))]; };
  state.counters["median_ns"] = at(0.5);
  state.counters["p999_ns"] = at(0.999);
  state.counters["worst_ns"] = call_ns.back();
}

// One closed-loop RK4 step (plant + controller in all four stages + metric integrals + the
// runner's bookkeeping), at h = 0.001 s on paper case 3: runs of 1000 steps, setup outside.
template <class C>
void BM_ClosedLoopStep(benchmark::State& state) {
  Scenario s = paper::case_scenario(3, controller_type_of<C>);
  s.simulation.step = 0.001;
  s.simulation.duration = 1.0;
  const trackline::test::LinePlant plant = trackline::test::line_plant(s);
  const C controller = make_controller_of<C>(s.controller);
  for (auto _ : state) benchmark::DoNotOptimize(simulate(plant, controller, s.initial, s.simulation));
  state.SetItemsProcessed(state.iterations() * s.simulation.steps());
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(s.simulation.steps()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

// BM_ClosedLoopStep on the path of scenarios/route-lawn-mower.yaml (read from the source tree,
// so the benchmark follows the shipped route) instead of the line, everything else paper
// case 3. Its first leg is the paper's line and 1000 steps cover 5 m of it, so the difference
// to BM_ClosedLoopStep is the per-step cost of following a route (the active segment's frame,
// the switching function), not that of its switches (docs/performance.md, "Routes").
template <class C>
void BM_ClosedLoopStepRoute(benchmark::State& state) {
  Scenario s = paper::case_scenario(3, controller_type_of<C>);
  s.simulation.step = 0.001;
  s.simulation.duration = 1.0;
  s.path = io::load_scenario(TRACKLINE_SOURCE_DIR "/scenarios/route-lawn-mower.yaml").scenario.path;
  s.validate();
  const auto plant =
      make_plant(s, Nomoto(s.vessel.of<Nomoto>()), WaypointRoute(s.path.of<trackline::WaypointRoute>()));
  const C controller = make_controller_of<C>(s.controller);
  if (simulate(plant, controller, s.initial, s.simulation).path_switches != 0) {
    state.SkipWithError("the run leaves the route's first leg: it would time switches too");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(simulate(plant, controller, s.initial, s.simulation));
  state.SetItemsProcessed(state.iterations() * s.simulation.steps());
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(s.simulation.steps()),
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

// A whole 520 s paper run (case 3) at step h = range(0) microseconds.
template <class C>
void BM_PaperRun(benchmark::State& state) {
  Scenario s = paper::case_scenario(3, controller_type_of<C>);
  s.simulation.step = static_cast<double>(state.range(0)) * 1e-6;
  for (auto _ : state) benchmark::DoNotOptimize(simulate(s));
  state.counters["steps"] = static_cast<double>(s.simulation.steps());
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(s.simulation.steps()), benchmark::Counter::kIsIterationInvariantRate |
                                                                       benchmark::Counter::kInvert);
}

BENCHMARK(BM_Update<Tlc>);
BENCHMARK(BM_Update<NdoTlc>);
BENCHMARK(BM_Update<FdoTlc>);
BENCHMARK(BM_ClosedLoopStep<Tlc>);
BENCHMARK(BM_ClosedLoopStep<NdoTlc>);
BENCHMARK(BM_ClosedLoopStep<FdoTlc>);
BENCHMARK(BM_ClosedLoopStep<LosPid>);
BENCHMARK(BM_ClosedLoopStep<IlosPid>);
BENCHMARK(BM_ClosedLoopStepRoute<Tlc>);
BENCHMARK(BM_ClosedLoopStepRoute<NdoTlc>);
BENCHMARK(BM_ClosedLoopStepRoute<FdoTlc>);
BENCHMARK(BM_ClosedLoopStepRoute<LosPid>);
BENCHMARK(BM_ClosedLoopStepRoute<IlosPid>);
BENCHMARK(BM_PaperRun<Tlc>)->Arg(10000)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperRun<NdoTlc>)->Arg(10000)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperRun<FdoTlc>)->Arg(10000)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
