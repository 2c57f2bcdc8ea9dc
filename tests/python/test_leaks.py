"""No reference cycles or leaks over 10,000 simulate calls (and Controller updates)."""

import gc
import tracemalloc

import trackline

from conftest import SCENARIOS

CALLS = 10_000


def rss_kib():
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    import os
    return pages * os.sysconf("SC_PAGE_SIZE") // 1024


def test_ten_thousand_simulate_calls_leak_nothing():
    short = trackline.Scenario.from_file(SCENARIOS / "paper-case3.yaml").with_overrides(
        {"simulation.duration": 0.2, "output.interval": 0.1})
    for _ in range(200):  # warm up caches and allocator pools
        trackline.simulate(short)
    gc.collect()
    gc.disable()
    try:
        rss_before = rss_kib()
        tracemalloc.start()
        before = tracemalloc.take_snapshot()
        objects_before = len(gc.get_objects())
        itae = None
        for _ in range(CALLS):
            result = trackline.simulate(short)
            if itae is None:
                itae = result.metrics["itae_we"]
            assert result.metrics["itae_we"] == itae
            assert result.trajectory.rows == 3
        del result
        # No reference cycles: with the collector off, nothing is left for it to find.
        unreachable = gc.collect()
        objects_after = len(gc.get_objects())  # before the second snapshot, which adds its own
        after = tracemalloc.take_snapshot()
        tracemalloc.stop()
        rss_after = rss_kib()
    finally:
        gc.enable()
    growth = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    print(f"\n{CALLS} simulate calls: tracemalloc growth {growth} B, gc found {unreachable} unreachable, "
          f"tracked objects {objects_before} -> {objects_after}, RSS {rss_before} -> {rss_after} KiB")
    assert unreachable == 0
    assert objects_after - objects_before < 50
    assert growth < 64 * 1024  # a leak of one small object per call would be > 500 kB
    assert rss_after - rss_before < 4 * 1024  # C++ side: a leaked trajectory per call would be > 10 MB


def test_controller_updates_leak_nothing():
    c = trackline.Controller("fdo-tlc")
    m = trackline.Measurement(20.0, 0.0, 0.0)
    for _ in range(1000):
        c.update(m, 0.01)
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for _ in range(CALLS):
        c.update(m, 0.01)
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    growth = sum(stat.size_diff for stat in after.compare_to(before, "filename"))
    assert growth < 16 * 1024
