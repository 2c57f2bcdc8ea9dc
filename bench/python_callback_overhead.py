#!/usr/bin/python3
"""The per-call overhead of a controller written in Python (docs/python.md, "Your own controller").

    taskset -c 0 env PYTHONPATH=build/python /usr/bin/python3 bench/python_callback_overhead.py

Runs scenarios/paper-case1.yaml with a trivial Python controller (update returns 0.0) sampled
at every step (controller.sample_time = simulation.step = 0.01 s: 52 001 calls in 520 s) and
every 0.5 s (1 041 calls), each --repeats times. The rudder is 0 in both, so the plant's runs
are the same bit for bit and only the number of calls differs: (median at 0.01 s - median at
0.5 s) / (52 001 - 1 041) is the cost of one call, everything included (the hook, the GIL
taken and released, the ControllerInput object, the Python call and the float returned).
"""

import argparse
import pathlib
import statistics
import time

import trackline

ROOT = pathlib.Path(__file__).resolve().parents[1]


class Trivial:
    name = "trivial"

    def update(self, m):
        return 0.0


def median_seconds(run, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    base = trackline.Scenario.from_file(ROOT / "scenarios" / "paper-case1.yaml").with_overrides(
        {"controller.type": "tlc", "output.interval": 10})
    runs = {}
    for sample_time in (0.01, 0.5):
        scenario = base.with_overrides({"controller.sample_time": sample_time})
        calls = round(scenario.simulation.duration / sample_time) + 1
        seconds = median_seconds(lambda: trackline.simulate(scenario, controller=Trivial()), args.repeats)
        runs[sample_time] = (calls, seconds)
        print(f"sample time {sample_time:4} s: {calls:6} calls, {seconds * 1e3:7.2f} ms (median of {args.repeats})")
    (many, slow), (few, fast) = runs[0.01], runs[0.5]
    print(f"per call: {(slow - fast) / (many - few) * 1e6:.2f} us")

if __name__ == "__main__":
    main()
