"""trackline.manoeuvre, trackline.identify and trackline.report: the CLI's manoeuvre, identify
and report commands from Python (issue 24 requirement 5). Each result is compared with the
CLI's output for the same scenario, number for number; errors with the CLI's message."""

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import trackline
from conftest import FIXTURES, SCENARIOS


SHORT = FIXTURES / "short.yaml"
OTTER = SCENARIOS / "otter-simotter-alos.yaml"


def cli_error(done):
    """The CLI's error line, without the 'trackline: ' prefix and its notes and warnings."""
    assert done.returncode != 0
    lines = [line[len("trackline: "):] for line in done.stderr.splitlines() if line.startswith("trackline: ")
             and not line.startswith(("trackline: note: ", "trackline: warning: "))]
    assert len(lines) == 1, done.stderr
    return lines[0]


def cli_manoeuvre(cli, out, *args):
    done = cli("manoeuvre", *args, "--no-figures", "--out", out)
    assert done.returncode == 0, done.stderr
    header = (out / "manoeuvre.csv").read_text().splitlines()[0].split(",")
    table = np.loadtxt(out / "manoeuvre.csv", delimiter=",", skiprows=1, ndmin=2)
    return json.loads((out / "manoeuvre.json").read_text()), header, table


@pytest.mark.parametrize("args, kwargs", [
    (["zigzag", SHORT, "--set", "vessel.type=container", "--set", "disturbance.sine=[]", "--rudder", "10",
      "--duration", "200"],
     dict(trial="zigzag", rudder=10, duration=200, overrides={"vessel.type": "container", "disturbance.sine": []})),
    (["turning-circle", SHORT, "--rudder", "-20", "--duration", "60", "--execute-at", "5"],
     dict(trial="turning-circle", rudder=-20, duration=60, execute_at=5)),
    (["heading-steps", OTTER, "--step", "10:20", "--step", "40:-10", "--duration", "80"],
     dict(trial="heading-steps", steps=["10:20", (40, -10)], duration=80)),
], ids=["zigzag-container", "turning-circle-port", "heading-steps-otter"])
def test_manoeuvre_is_the_clis(cli, tmp_path, args, kwargs):
    summary, header, table = cli_manoeuvre(cli, tmp_path / "out", *args)
    path = args[1]
    result = trackline.manoeuvre(path, **kwargs)
    # The same dict, every number exactly (both are the one manoeuvre_summary's JSON text).
    assert result.summary == summary
    assert result.indices == summary["indices"]
    assert list(result.trajectory) == header
    for i, name in enumerate(header):
        np.testing.assert_array_equal(result.trajectory[name], table[:, i], err_msg=name)


def test_manoeuvre_takes_a_scenario_object_and_its_overrides(cli, tmp_path):
    summary, _, _ = cli_manoeuvre(cli, tmp_path / "out", "turning-circle", SHORT, "--set", "vessel.speed=4",
                                  "--duration", "100")
    scenario = trackline.Scenario.from_file(SHORT).with_overrides({"vessel.speed": 4})
    assert trackline.manoeuvre(scenario, "turning-circle", duration=100).summary == summary
    # A different scenario gives different indices: the comparison can fail.
    assert trackline.manoeuvre(SHORT, "turning-circle", duration=100).summary != summary


@pytest.mark.parametrize("args, kwargs", [
    (["heading-steps", SHORT, "--rudder", "3"], dict(trial="heading-steps", rudder=3)),
    (["zigzag", SHORT, "--step", "10:5"], dict(trial="zigzag", steps=["10:5"])),
    (["heading-steps", SHORT, "--step", "ten"], dict(trial="heading-steps", steps=["ten"])),
    (["turning-circle", OTTER, "--rudder", "10"], dict(trial="turning-circle", rudder=10)),
], ids=["rudder-in-heading-steps", "step-in-zigzag", "bad-step", "rudder-on-otter"])
def test_manoeuvre_option_errors_are_the_clis(cli, tmp_path, args, kwargs):
    done = cli("manoeuvre", *args, "--no-figures", "--out", tmp_path / "out")
    assert done.returncode == 64, done.stderr
    with pytest.raises(trackline.ParameterError) as error:
        trackline.manoeuvre(args[1], **kwargs)
    assert cli_error(done) == str(error.value) + " (see trackline --help)"
    assert error.value.key_path == args[2 if args[2].startswith("--") else 3]
    assert not (tmp_path / "out").exists()


def test_manoeuvre_refuses_a_bad_scenario_value_as_the_cli():
    with pytest.raises(trackline.ParameterError, match="duration"):
        trackline.manoeuvre(SHORT, "zigzag", duration=-1)
    with pytest.raises(trackline.ParameterError, match="not a trial"):
        trackline.manoeuvre(SHORT, "spiral")


def test_identify_is_the_clis(cli, tmp_path):
    out = tmp_path / "out"
    done = cli("identify", OTTER, "--set", "environment.current.speed=0", "--sample-time", "0.1", "--out", out)
    assert done.returncode == 0, done.stderr
    model = trackline.identify(OTTER, sample_time=0.1, overrides={"environment.current.speed": 0})
    # The same fragment, byte for byte (the numbers by format_number, which round-trips).
    assert model.yaml == (out / "model.yaml").read_text()
    fragment = {line.split(":")[0].strip(): line.split(":", 1)[1].split("#")[0].strip()
                for line in model.yaml.splitlines() if ":" in line and not line.lstrip().startswith("#")}
    assert float(fragment["K"]) == model.K
    assert float(fragment["T"]) == model.T
    assert float(fragment["speed"]) == model.speed
    # The CLI's table: each fitted number as it prints it.
    stdout = done.stdout
    for key in ("K", "T", "alpha", "rudder_offset"):
        p = model.fit[key]
        assert p["fitted"]
        assert f"95 % CI [{p['ci95_low']!r}, {p['ci95_high']!r}], standard error {p['standard_error']!r}" in stdout
    assert f"{model.fit['residual_rms_rad_s']!r} rad/s RMS (R² {model.fit['r_squared']!r})" in stdout
    assert f"converged in {model.fit['iterations']} iterations" in stdout and model.converged
    assert f"{model.speed!r} m/s (at the execute)" in stdout
    assert f"({model.fit['steps_after_execute']} steps after the execute, sampled every 0.1 s)" in stdout
    assert model.fit["invalid_model"] is None


def test_identify_option_errors_are_the_clis(cli, tmp_path):
    done = cli("identify", SHORT, "--sample-time", "0.015", "--out", tmp_path / "out")
    assert done.returncode == 64
    with pytest.raises(trackline.ParameterError) as error:
        trackline.identify(SHORT, sample_time=0.015)
    assert cli_error(done) == str(error.value) + " (see trackline --help)"
    assert error.value.key_path == "--sample-time"
    with pytest.raises(trackline.ParameterError, match="--manoeuvre"):
        trackline.identify(SHORT, manoeuvre="zigzag-30")


def test_report_writes_the_clis_page(cli, tmp_path):
    run = tmp_path / "run"
    done = cli("run", SHORT, "--out", run, "--no-figures")
    assert done.returncode == 0, done.stderr
    done = cli("report", run)
    assert done.returncode == 0, done.stderr
    page = (run / "report.html").read_bytes()
    (run / "report.html").unlink()
    with pytest.warns(UserWarning, match="route: no figure: route.svg is missing"):
        path = trackline.report(run)
    assert pathlib.Path(path) == run / "report.html"
    assert (run / "report.html").read_bytes() == page
    other = tmp_path / "page.html"
    with pytest.warns(UserWarning):
        assert pathlib.Path(trackline.report(run, out=other)) == other
    assert other.read_bytes() == page
    assert b"Content-Security-Policy" in page


def test_report_errors_are_the_clis(cli, tmp_path):
    for directory, error in [(tmp_path / "missing", trackline.InputError), (tmp_path, trackline.InputError)]:
        done = cli("report", directory)
        assert done.returncode == 66
        with pytest.raises(error) as raised:
            trackline.report(directory)
        assert cli_error(done) == str(raised.value)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "summary.json").write_text('{"controller": 1, "controller": 2}')
    done = cli("report", bad)
    assert done.returncode == 65
    with pytest.raises(trackline.ScenarioError) as raised:
        trackline.report(bad)
    assert cli_error(done).endswith(str(raised.value)) or str(raised.value) in cli_error(done)
    assert not (bad / "report.html").exists()


def test_the_functions_are_public():
    for name in ("manoeuvre", "identify", "report", "ManoeuvreResult", "IdentifiedModel"):
        assert name in trackline.__all__


# A child in a trial of 3e6 steps (about 1.5 s, every step's sample kept: 260 MB): SIGINT must
# end it with KeyboardInterrupt (exit 3) through run_manoeuvre's stop check, not after it.
CHILD = """
import signal, sys
import trackline
signal.signal(signal.SIGINT, signal.default_int_handler)
print("started", flush=True)
try:
    trackline.manoeuvre(sys.argv[1], "turning-circle", duration=30000, overrides={"output.interval": 1000},
                        allow_long=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("returned", flush=True)
"""


def test_ctrl_c_interrupts_a_manoeuvre():
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(SHORT)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert child.stdout.readline().strip() == "started"
        time.sleep(0.3)  # inside the trial
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 3, (out, err)
    assert out.strip() == "interrupted", (out, err)
