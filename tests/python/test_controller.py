"""Every registered controller step by step from Python (Sampled<C>)."""

import copy
import math

import pytest

import trackline

from conftest import SCENARIOS


@pytest.mark.parametrize("name", trackline.controller_names())
def test_update_steers_back_and_reset_reproduces(name):
    c = trackline.Controller(name)
    assert c.type == name
    m = trackline.Measurement(cross_track=50.0, heading=0.1, yaw_rate=0.0)
    first = [c.update(m, 0.01).rudder for _ in range(20)]
    assert all(math.isfinite(r) for r in first) and any(r != 0.0 for r in first)
    out = c.update(m, 0.01, applied=first[-1])
    assert out.status == trackline.UpdateStatus.ok
    twin = copy.copy(c)
    assert twin.update(m, 0.01).rudder == c.update(m, 0.01).rudder  # copies are independent and equal
    c.reset()
    again = [c.update(m, 0.01).rudder for _ in range(20)]
    assert again == first  # bit for bit


def test_invalid_measurement_is_held():
    c = trackline.Controller("fdo-tlc")
    good = c.update(trackline.Measurement(10.0, 0.0, 0.0), 0.01)
    bad = c.update(trackline.Measurement(math.nan, 0.0, 0.0), 0.01)
    assert bad.status == trackline.UpdateStatus.invalid_measurement and bad.rudder == good.rudder
    assert c.update(trackline.Measurement(10.0, 0.0, 0.0), -1.0).status == trackline.UpdateStatus.invalid_measurement


def test_from_scenario_and_params():
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case3.yaml").with_overrides({"controller.type": "ndo-tlc"})
    c = trackline.Controller.from_scenario(s)
    assert c.type == "ndo-tlc" and c.display_name == "NDO-TLC"
    assert c.params == s.resolved_controller()
    p = s.resolved_controller()
    d = trackline.Controller("tlc", p)
    assert d.type == "tlc" and d.params.fdo == p.fdo
    with pytest.raises(ValueError, match="did you mean 'ndo-tlc'"):
        trackline.Controller("ndo_tlc")


def test_a_python_loop_follows_the_line():
    """A closed loop written in Python with the controller stepping a Nomoto vessel (M1-M4, no
    disturbance) converges to the line, as the library's does."""
    p = trackline.ControllerParams(type="tlc")
    c = trackline.Controller.from_params(p)
    K, T, alpha, U = 0.707, 0.332, 0.001, 5.0
    x = y = psi = r = 0.0
    y = 300.0
    h = 0.01
    for _ in range(30000):
        out = c.update(trackline.Measurement(y, psi, r), h)
        delta = out.rudder
        for _ in range(1):  # explicit Euler on the plant, fine at h = 0.01 for this check
            x, y, psi, r = (x + h * U * math.cos(psi), y + h * U * math.sin(psi), psi + h * r,
                            r + h * (-(r + alpha * r ** 3) / T + K / T * delta))
    assert abs(y) < 1.0 and math.isfinite(delta)
