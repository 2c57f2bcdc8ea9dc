"""Every call bounded and interruptible (issue 21 item 3, docs/reliability.md section 17):
simulate, compare and sweep refuse a job estimated above the CLI's limits unless
allow_long=True, and Ctrl-C (SIGINT) during a long call raises KeyboardInterrupt."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import trackline

from conftest import FIXTURES

HUNDRED_HOURS = {"simulation.duration": 360000.0, "output.interval": 0.1}  # 3.6e6 rows


def short():
    return trackline.Scenario.from_file(FIXTURES / "short.yaml")


def test_simulate_refuses_a_hundred_hours():
    s = short().with_overrides(HUNDRED_HOURS)
    with pytest.raises(trackline.ParameterError) as error:
        trackline.simulate(s)
    message = str(error.value)
    assert "the simulate of 3.6e+07 steps: estimated" in message
    assert "GB held in memory" in message and "allow_long=True" in message


def test_compare_refuses_a_hundred_hours():
    s = short().with_overrides(HUNDRED_HOURS)
    with pytest.raises(trackline.ParameterError, match="the compare of 2 controllers of 7.2e\\+07 steps"):
        trackline.compare(s, ["tlc", "fdo-tlc"])


def test_sweep_refuses_a_hundred_hours_a_case():
    spec = {
        "base": str(FIXTURES / "sweep_base.yaml"),
        "controllers": ["tlc", "fdo-tlc"],
        "set": HUNDRED_HOURS,
        "grid": {"vessel.K": [0.5 + 0.01 * i for i in range(50)]},
    }
    with pytest.raises(trackline.ParameterError, match="the sweep of 3.6e\\+09 steps: estimated .* allow_long=True"):
        trackline.sweep(spec)


def test_allow_long_runs_with_a_warning():
    # Estimated at 3.6e7 steps but non-finite at once: it starts, with the estimate warned.
    s = short().with_overrides({**HUNDRED_HOURS, "disturbance.constant": 1e300})
    with pytest.warns(RuntimeWarning, match="the simulate of 3.6e\\+07 steps"):
        result = trackline.simulate(s, allow_long=True)
    assert result.status == "non_finite"


# A child that starts a call of about 10 min and reports how it ended: SIGINT must end it with
# KeyboardInterrupt (exit 3), not after the call returns.
CHILD = textwrap.dedent(
    """
    import signal, sys
    import trackline
    signal.signal(signal.SIGINT, signal.default_int_handler)
    s = trackline.Scenario.from_file(sys.argv[2]).with_overrides(
        {"simulation.duration": 1e7, "output.interval": 1e6})
    print("started", flush=True)
    try:
        if sys.argv[1] == "simulate":
            trackline.simulate(s, allow_long=True)
        elif sys.argv[1] == "compare":
            trackline.compare(s, ["tlc", "fdo-tlc"], jobs=2, allow_long=True)
        else:
            trackline.sweep({"base": sys.argv[2], "controllers": ["tlc"],
                             "set": {"simulation.duration": 1e7, "output.interval": 1e6},
                             "grid": {"vessel.K": [0.6, 0.7]}}, jobs=2, allow_long=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(3)
    print("returned", flush=True)
    """
)


@pytest.mark.parametrize("call", ["simulate", "compare", "sweep"])
def test_ctrl_c_interrupts_a_long_call(call):
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD, call, str(FIXTURES / "short.yaml")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(1.0)  # inside the call (it runs for minutes)
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 3, (out, err)
    assert out.strip() == "interrupted", (out, err)
