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
