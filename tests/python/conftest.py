"""Shared fixtures of the Python tests (run by ctest as python.pytest: PYTHONPATH is the build
tree's python/ directory and TRACKLINE_CLI the CLI built beside it)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
FIXTURES = ROOT / "tests" / "cli" / "fixtures"


@pytest.fixture(scope="session")
def cli():
    """Runs the trackline CLI; returns the CompletedProcess (text)."""
    path = os.environ.get("TRACKLINE_CLI", str(ROOT / "build" / "trackline"))
    if not os.path.exists(path):
        pytest.fail(f"the CLI {path} is not built (set TRACKLINE_CLI)")

    def run(*args):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=False)

    return run


@pytest.fixture(scope="session")
def cli_summary(cli, tmp_path_factory):
    """summary.json of `trackline run SCENARIO --set ...`, as a dict (floats as written)."""

    def run(scenario, *overrides):
        out = tmp_path_factory.mktemp("run")
        args = ["run", scenario, "--out", out, "--no-figures"]
        for o in overrides:
            args += ["--set", o]
        done = cli(*args)
        assert done.returncode == 0, done.stderr
        return json.loads((out / "summary.json").read_text())

    return run


def cli_error(done):
    """The one diagnostic line of a failed CLI run, without the 'trackline: ' prefix."""
    assert done.returncode != 0
    lines = [line for line in done.stderr.splitlines() if line.startswith("trackline: ")]
    assert len(lines) == 1, done.stderr
    return lines[0][len("trackline: "):]
