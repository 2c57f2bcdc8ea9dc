"""examples/python/ runs and writes its figure."""

import os
import subprocess
import sys

from conftest import ROOT, SCENARIOS


def test_route_example_writes_a_png(tmp_path):
    out = tmp_path / "route.png"
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "route_two_controllers.py"),
         "--scenario", str(SCENARIOS / "route-lawn-mower.yaml"), "--controllers", "fdo-tlc", "los-pid",
         "--out", str(out)],
        capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr
    assert "fdo-tlc: " in done.stdout and "los-pid: " in done.stdout
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 20_000  # two panels with curves, not an empty canvas


def test_own_controller_example_compares_a_python_law_and_writes_a_png(tmp_path):
    out = tmp_path / "own.png"
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "own_controller.py"),
         "--scenario", str(SCENARIOS / "route-lawn-mower-fillets.yaml"), "--out", str(out)],
        capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr + done.stdout
    for name in ("los-pid: ", "fdo-tlc: ", "smc: converged"):
        assert name in done.stdout, done.stdout
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(data) > 20_000
