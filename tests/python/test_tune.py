"""trackline.tune: the gains searched with NLopt from Python as `trackline tune` does
(docs/tuning.md D18-D22, docs/python.md "Gains"; issue 24 requirement 5)."""

import pytest

import trackline
from conftest import ROOT

FIXTURES = ROOT / "tests" / "cli" / "fixtures"
SHORT = """name: tune-py
disturbance: {sine: [{amplitude: 0.2, frequency: 0.1, phase: 0}]}
initial: {y: -5}
controller: {type: tlc}
simulation: {duration: 20, step: 0.01}
"""
BOUNDS = {"controller.omega_n": (0.5, 6.0), "controller.k": (0.001, 0.05)}


def test_tune_improves_and_its_overrides_replay_exactly():
    s = trackline.Scenario.from_text(SHORT, "short.yaml")
    t = trackline.tune(s, metric="iae_y", bounds=BOUNDS, max_evaluations=10, jobs=1)
    assert t["feasible"]
    assert set(t["gains"]) == set(BOUNDS)
    assert len(t["history"]) == 10
    assert t["history"][0]["value"] == t["start_value"]
    assert t["value"] <= t["start_value"]
    assert t["start_value"] == trackline.simulate(s).metrics["iae_y"]
    # The --set overrides give the tuned value bit for bit.
    replay = trackline.simulate(s._with_override_texts(t["set"]))
    assert replay.metrics["iae_y"] == t["value"]
    assert replay.status != "limit_cycle"
    for key, (lo, hi) in BOUNDS.items():
        assert lo <= t["gains"][key] <= hi
    assert t["summary"]["algorithm"] == "LN_SBPLX"


def test_the_same_for_any_jobs_over_a_spec():
    spec = {"base": str(FIXTURES / "sweep_base.yaml"), "controllers": ["tlc"],
            "set": {"simulation.duration": 5}, "grid": {"vessel.K": [0.5, 0.9]}}
    one = trackline.tune(spec, bounds=BOUNDS, max_evaluations=6, jobs=1, aggregate="max")
    two = trackline.tune(spec, bounds=BOUNDS, max_evaluations=6, jobs=2, aggregate="max")
    assert [h["gains"] for h in one["history"]] == [h["gains"] for h in two["history"]]
    assert one["value"] == two["value"]
    assert one["summary"]["cases"] == 2


def test_mistakes_are_named():
    s = trackline.Scenario.from_text(SHORT, "short.yaml")
    with pytest.raises(trackline.ScenarioError, match="did you mean"):
        trackline.tune(s, bounds={"controller.omega_m": (1, 2)}, max_evaluations=2)
    with pytest.raises(trackline.ScenarioError, match="did you mean 'itae_y'"):
        trackline.tune(s, metric="itae_yy", max_evaluations=2)
    with pytest.raises(trackline.ParameterError, match="algorithm"):
        trackline.tune(s, algorithm="LN_FOO", max_evaluations=2)
    # Nothing feasible under an impossible limit: no gains.
    t = trackline.tune(s, bounds=BOUNDS, constraints={"max_abs_rudder": -1}, max_evaluations=3)
    assert not t["feasible"] and t["gains"] is None and t["set"] is None


def test_tune_is_in_all():
    assert "tune" in trackline.__all__
