"""A controller written in Python in trackline's loop (issue 24 requirement 1; docs/python.md,
"Your own controller"): simulate(scenario, controller=obj) and compare(scenario, [..., obj])."""

import math
import traceback

import pytest

import trackline
from conftest import SCENARIOS

ROUTE = SCENARIOS / "route-lawn-mower-fillets.yaml"


def sampled(path, sample_time=0.05, **overrides):
    return trackline.Scenario.from_file(path).with_overrides({"controller.sample_time": sample_time, **overrides})


class WrappedBuiltin:
    """A registered law driven from Python through the protocol: what the loop does with it."""

    def __init__(self, type_, scenario):
        params = scenario.resolved_controller()
        params.type = type_
        self.law = trackline.Controller.from_params(params)
        self.name = "py-" + type_
        self.resets = 0
        self.switches = 0

    def reset(self):
        self.resets += 1
        self.law.reset()

    def update(self, m):
        return self.law.update(m.measurement, m.sample_time, m.applied_rudder).rudder

    def on_path_switch(self, before, after):
        self.switches += 1
        assert after.segment == before.segment + 1
        return self.law.path_switched(before.measurement, after.measurement).rudder


class LosPd:
    """A PD law on the line-of-sight heading error; name as a method."""

    def __init__(self):
        self.calls = 0

    def name(self):
        return "los-pd"

    def update(self, m):
        self.calls += 1
        return -1.2 * (m.heading_error + math.atan(m.cross_track / 60.0)) - 0.9 * m.yaw_rate


@pytest.mark.parametrize("type_", ["tlc", "fdo-tlc"])
def test_python_controller_gives_the_builtin_run_bit_for_bit(type_):
    scenario = sampled(ROUTE, **{"controller.type": type_, "controller.delay": 1})
    builtin = trackline.simulate(scenario)
    mine = WrappedBuiltin(type_, scenario)
    result = trackline.simulate(scenario, controller=mine)
    assert mine.resets == 1
    assert mine.switches == result.metrics["switches"] > 0
    assert result.controller == "py-" + type_
    for key, value in builtin.metrics.items():
        if key != "controller":
            assert result.metrics[key] == value, key
    assert (result.trajectory["y_m"] == builtin.trajectory["y_m"]).all()
    assert (result.trajectory["rudder_rad"] == builtin.trajectory["rudder_rad"]).all()


def test_a_python_pd_converges_on_the_paper_line():
    scenario = sampled(SCENARIOS / "paper-case1.yaml", 0.05)
    pd = LosPd()
    result = trackline.simulate(scenario, controller=pd)
    assert result.status == "converged"
    assert result.controller == "los-pd"
    assert pd.calls == round(scenario.simulation.duration / 0.05) + 1
    assert all(math.isfinite(result.metrics[k]) for k in ("itae_we", "iae_y", "max_abs_rudder"))
    assert abs(result.trajectory["y_m"][-1]) < 1.0


def test_the_input_carries_the_documented_fields():
    seen = []

    class Recorder:
        def update(self, m):
            seen.append(m)
            return 0.0

    trackline.simulate(sampled(SCENARIOS / "paper-case1.yaml", 0.05, **{"simulation.duration": 1}),
                       controller=Recorder())
    assert len(seen) == 21
    first, last = seen[0], seen[-1]
    assert first.time == 0.0 and last.time == pytest.approx(1.0)
    assert first.cross_track == 300.0 and first.x == 0.0 and first.y == 300.0
    assert first.sample_time == pytest.approx(0.05) and first.applied_rudder == 0.0
    assert first.speed == 5.0 and first.path_tangent == 0.0 and first.segment == 0
    assert last.along_track == pytest.approx(5.0, rel=1e-3)  # 1 s at 5 m/s along the line
    assert isinstance(first, trackline.ControllerInput)


def test_an_exception_in_the_callback_ends_the_run_with_its_traceback():
    class Failing:
        calls = 0

        def update(self, m):
            Failing.calls += 1
            if m.time >= 2.0:
                raise ZeroDivisionError(f"my law failed at t = {m.time}")
            return 0.0

    with pytest.raises(ZeroDivisionError, match="my law failed at t = 2") as info:
        trackline.simulate(sampled(SCENARIOS / "paper-case1.yaml", 0.05), controller=Failing())
    assert Failing.calls == 41  # the run ended at that sample
    frames = traceback.extract_tb(info.value.__traceback__)
    assert frames[-1].name == "update"  # the callback's own frame is kept


def test_a_wrong_return_type_is_a_type_error():
    class Wrong:
        def update(self, m):
            return "left"

    with pytest.raises(TypeError, match="update\\(\\) returned str"):
        trackline.simulate(sampled(SCENARIOS / "paper-case1.yaml", 0.05), controller=Wrong())


def test_a_continuous_scenario_is_refused_naming_the_sample_time():
    with pytest.raises(trackline.ParameterError) as info:
        trackline.simulate(trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml"), controller=LosPd())
    assert info.value.key_path == "controller.sample_time"


def test_an_object_without_update_is_a_type_error():
    with pytest.raises(TypeError, match="has no update"):
        trackline.simulate(sampled(SCENARIOS / "paper-case1.yaml"), controller=object())


def test_compare_runs_python_controllers_beside_the_registered_ones():
    scenario = sampled(ROUTE, **{"disturbance.sine": []})  # a PD does not reject the case-3 sines
    pd = LosPd()
    results = trackline.compare(scenario, controllers=["ilos-pid", "fdo-tlc", pd], jobs=2)
    assert list(results) == ["ilos-pid", "fdo-tlc", "los-pd"]
    assert results["los-pd"].display_name == "los-pd"
    assert results["los-pd"].status == "converged"
    assert set(results["los-pd"].metrics) == set(results["fdo-tlc"].metrics)
    assert results["fdo-tlc"].metrics == trackline.simulate(scenario.with_overrides({"controller.type": "fdo-tlc"})).metrics
    with pytest.raises(trackline.ParameterError, match="named twice"):
        trackline.compare(scenario, controllers=[pd, LosPd()])
