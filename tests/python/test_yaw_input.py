"""The vessel's yaw input names the Python results as it names the files (docs/vessels.md,
"The yaw input"): the Otter's yaw moment [N m], a ship's rudder [rad]."""

import trackline

from conftest import SCENARIOS


def test_otter_trajectory_and_metrics_name_the_yaw_moment():
    s = trackline.Scenario.from_file(SCENARIOS / "otter-simotter-alos.yaml").with_overrides(
        {"simulation.duration": 5})
    r = trackline.simulate(s)
    assert list(r.trajectory) == trackline.trajectory_columns("otter")
    assert "yaw_moment_n_m" in r.trajectory and "rudder_rad" not in r.trajectory
    assert r.trajectory.yaw_moment_command_n_m.shape == r.trajectory.t_s.shape
    assert "max_abs_yaw_moment" in r.metrics and "max_abs_rudder" not in r.metrics
    assert r.metrics["max_abs_yaw_moment"] > 0


def test_ship_trajectory_keeps_the_rudder():
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case2.yaml").with_overrides({"simulation.duration": 5})
    r = trackline.simulate(s)
    assert list(r.trajectory) == trackline.trajectory_columns() == trackline.trajectory_columns("mariner")
    assert "rudder_rad" in r.trajectory and "max_abs_rudder" in r.metrics
    assert trackline.trajectory_columns("otter")[6] == "yaw_moment_n_m"
