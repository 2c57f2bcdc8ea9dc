"""The GIL is released while C++ runs: threads run simulations concurrently, results equal serial."""

import concurrent.futures
import threading
import time

import numpy as np

import trackline

from conftest import SCENARIOS


def scenarios():
    base = trackline.Scenario.from_file(SCENARIOS / "paper-case3.yaml").with_overrides({"simulation.duration": 200})
    return [base.with_overrides({"controller.type": "fdo-tlc"}), base.with_overrides({"controller.type": "ndo-tlc"})]


def test_two_threads_equal_serial():
    cases = scenarios()
    serial = [trackline.simulate(s) for s in cases]
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(trackline.simulate, cases))
    for a, b in zip(serial, threaded):
        assert a.metrics == b.metrics
        for name in a.trajectory:
            assert np.array_equal(a.trajectory[name], b.trajectory[name])


def test_python_runs_while_simulate_runs():
    """Another Python thread makes progress during the middle of a simulate call, which it
    could not if the call held the GIL."""
    long = trackline.Scenario.from_file(SCENARIOS / "paper-case3.yaml").with_overrides({"simulation.step": 0.002})
    ticks = []
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)

    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        t0 = time.perf_counter()
        trackline.simulate(long)
        t1 = time.perf_counter()
    finally:
        stop.set()
        spinner.join()
    assert t1 - t0 > 0.05, "the run is too short to tell"
    middle = [t for t in ticks if t0 + 0.25 * (t1 - t0) < t < t0 + 0.75 * (t1 - t0)]
    assert len(middle) >= 5, f"{len(middle)} ticks of the other thread during the middle half of {t1 - t0:.3f} s"


def test_process_pool_runs_scenarios():
    cases = scenarios()
    serial = [trackline.simulate(s).metrics for s in cases]
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        assert [r.metrics for r in pool.map(trackline.simulate, cases)] == serial
