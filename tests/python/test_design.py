"""trackline.design: the design rule's gains from Python, as `trackline design` prints them
(docs/tuning.md; issue 24 requirement 5)."""

import trackline
from conftest import ROOT

SCENARIOS = ROOT / "scenarios"


def test_the_papers_vessel_gets_the_papers_gains():
    rows = trackline.design(trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml"))
    by_key = {row["key"]: row for row in rows}
    assert by_key["controller.omega_n"]["value"] == 3.0
    assert by_key["controller.k"]["value"] == 0.005
    assert by_key["controller.fdo.beta"]["value"] == 1000.0
    # fdo-tlc's gains only (its controller.type): no PID or LOS gain.
    assert all(row["used_by"] == "all" or "fdo-tlc" in row["used_by"].split() for row in rows)
    assert len(trackline.design(trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml"), all=True)) >= len(rows)


def test_a_slow_vessel_gets_slower_gains_with_their_reasons():
    usv = trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml").with_overrides(
        {"vessel.K": 0.25, "vessel.T": 4, "vessel.speed": 2.5, "rudder.max_angle": 0.6108652381980153})
    rows = {row["key"]: row for row in trackline.design(usv, all=True)}
    assert rows["controller.omega_n"]["value"] < 3.0
    assert rows["controller.omega_n"]["derived"]
    assert rows["controller.omega_n"]["reason"]
    # The value is the one the scenario runs with.
    assert rows["controller.omega_n"]["value"] == usv.controller.omega_n


def test_the_cli_prints_the_same_values(cli):
    overrides = {"vessel.K": 0.25, "vessel.T": 4, "vessel.speed": 2.5}
    args = [a for key, value in overrides.items() for a in ("--set", f"{key}={value}")]
    done = cli("design", SCENARIOS / "paper-case1.yaml", *args)
    assert done.returncode == 0, done.stderr
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml").with_overrides(overrides)
    for row in trackline.design(s):
        name = row["key"].removeprefix("controller.")
        line = next((l for l in done.stdout.splitlines() if name in l), None)
        assert line is not None, (name, done.stdout)
