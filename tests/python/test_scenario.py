"""Scenarios from files, dicts and overrides; bad input raises ScenarioError with the CLI's message."""

import math
import pickle

import pytest

import trackline

from conftest import SCENARIOS, cli_error


def test_from_file_reads_every_section():
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case3.yaml")
    assert s.vessel.K == 0.707 and s.controller.type == "fdo-tlc"
    assert [w.amplitude for w in s.disturbance.sine] == [0.2, 0.3]
    assert s.simulation.duration == 520.0 and s.simulation.step == 0.01
    assert s.file.endswith("paper-case3.yaml") and s.overrides == []
    assert set(s.to_dict()) == set(s._fields)


def test_from_dict_equals_file_and_overrides():
    d = {
        "name": "from-dict",
        "disturbance": {"sine": [{"amplitude": 0.2, "frequency": 0.1, "phase": 0}]},
        "controller": {"type": "ndo-tlc"},
        "simulation": {"duration": 30.0, "step": 0.01},
    }
    s = trackline.Scenario.from_dict(d)
    assert s.name == "from-dict" and s.controller.type == "ndo-tlc"
    t = trackline.Scenario.from_file(SCENARIOS / "paper-case2.yaml").with_overrides(
        {"simulation.duration": 30, "controller.type": "ndo-tlc", "name": "from-dict"})
    assert t.overrides == ["simulation.duration=30", "controller.type=ndo-tlc", "name=from-dict"]
    assert trackline.simulate(s).metrics == trackline.simulate(t).metrics
    # Overrides accumulate, and a list of --set texts is taken as it is.
    u = t.with_overrides(["vessel.T=0.4"])
    assert u.overrides[-1] == "vessel.T=0.4" and u.vessel.T == 0.4 and t.vessel.T == 0.332
    # A mapping merges into its section; a list replaces the list; floats keep every bit.
    v = t.with_overrides({"vessel": {"K": 0.1 + 0.2}, "disturbance.sine": [{"amplitude": 0.4, "frequency": 0.2, "phase": 0}]})
    assert v.vessel.K == 0.1 + 0.2 and v.vessel.T == 0.332 and len(v.disturbance.sine) == 1
    assert trackline.Scenario.from_dict({"rudder": {"max_angle": math.inf}}).rudder.max_angle == math.inf


def test_scenario_is_a_value():
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml")
    vessel = s.vessel
    vessel.K = 5.0  # a copy
    assert s.vessel.K == 0.707
    with pytest.raises(AttributeError):
        s.vessel = vessel
    back = pickle.loads(pickle.dumps(s.with_overrides({"vessel.K": 0.5})))
    assert back.vessel.K == 0.5 and back.overrides == ["vessel.K=0.5"]


def test_file_error_is_the_clis(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("vessel:\n  K: 0.7\ncontroller:\n  type: fdo-tlc\n  omgea_n: 3\n")
    with pytest.raises(trackline.ScenarioError) as caught:
        trackline.Scenario.from_file(bad)
    e = caught.value
    assert isinstance(e, ValueError)
    assert str(e) == cli_error(cli("check", bad))
    assert e.file == str(bad) and e.line == 5 and e.column == 3
    assert e.key_path == "controller.omgea_n" and "did you mean" in e.problem
    assert str(e).startswith(f"{bad}:5:3: controller.omgea_n: unknown key")


def test_out_of_range_and_type_errors(cli, tmp_path):
    for text, key in [("vessel:\n  T: -1\n", "vessel.T"), ("simulation:\n  step: fast\n", "simulation.step"),
                      ("disturbance:\n  sine:\n    - {amplitude: 0.2, frequency: .nan, phase: 0}\n",
                       "disturbance.sine[0].frequency")]:
        f = tmp_path / "case.yaml"
        f.write_text(text)
        with pytest.raises(trackline.ScenarioError) as caught:
            trackline.Scenario.from_file(f)
        assert caught.value.key_path == key
        assert str(caught.value) == cli_error(cli("check", f))


def test_several_errors_are_the_clis_lines(cli, tmp_path):
    # Two independent mistakes: the message holds both lines and the count, as `check` prints
    # them; the attributes are the first's.
    f = tmp_path / "two.yaml"
    f.write_text("vessel:\n  T: -1\ncontroller:\n  omgea_n: 3\n")
    with pytest.raises(trackline.ScenarioError) as caught:
        trackline.Scenario.from_file(f)
    e = caught.value
    done = cli("check", f)
    assert done.returncode == 65
    assert str(e).splitlines() == [line[len("trackline: "):] for line in done.stderr.splitlines()]
    assert str(e).splitlines()[1].startswith(f"{f}:4:3: controller.omgea_n: unknown key")
    assert str(e).splitlines()[-1] == "2 errors"
    assert e.key_path == "vessel.T" and e.line == 2 and e.column == 3


def test_dict_error_names_key_and_line(cli, tmp_path):
    d = {"vessel": {"K": 0.7, "T": -1.0}}
    with pytest.raises(trackline.ScenarioError) as caught:
        trackline.Scenario.from_dict(d)
    e = caught.value
    assert e.key_path == "vessel.T" and e.line == 3 and e.file == "<dict>"
    # The same text through the CLI gives the same message, file name aside.
    f = tmp_path / "d.yaml"
    f.write_text(trackline.to_yaml(d))
    assert str(e) == cli_error(cli("check", f)).replace(str(f), "<dict>", 1)
    with pytest.raises(TypeError):
        trackline.Scenario.from_dict({"vessel": {"K": object()}})


def test_override_error_is_the_clis(cli):
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml")
    for overrides, args in [({"controller.omgea_n": 3}, ["--set", "controller.omgea_n=3"]),
                            ({"controller.type": "ndo_tlc"}, ["--set", "controller.type=ndo_tlc"]),
                            ({"disturbance.sine[3].amplitude": 1}, ["--set", "disturbance.sine[3].amplitude=1"])]:
        with pytest.raises(trackline.ScenarioError) as caught:
            s.with_overrides(overrides)
        assert str(caught.value) == cli_error(cli("check", SCENARIOS / "paper-case1.yaml", *args))
        assert caught.value.file.startswith("--set ") and caught.value.line is None


def test_missing_file_is_input_error(tmp_path):
    with pytest.raises(trackline.InputError, match="cannot read scenario"):
        trackline.Scenario.from_file(tmp_path / "missing.yaml")
    with pytest.raises(OSError):
        trackline.Scenario.from_file(tmp_path)


def test_notes_and_warnings():
    s = trackline.Scenario.from_dict({"initial": {"psi": 4}})
    assert any("wrapped to" in w for w in s.warnings)
    assert any("controller.model omitted" in n for n in trackline.Scenario.from_dict({}).notes)


def test_angles_take_degrees():
    """A str with a unit works where a float does, in a dict, an override and a property
    (docs/python.md); a bare number stays rad, and one that cannot be rad is refused."""
    s = trackline.Scenario.from_dict({"rudder": {"max_angle": "35 deg", "max_rate": "5 deg/s"}})
    assert s.rudder.max_angle == math.radians(35) == 0.6108652381980153
    assert s.rudder.max_rate == math.radians(5)
    assert "  max_angle: 35 deg" in s.to_yaml()
    t = trackline.Scenario.from_dict({}).with_overrides({"initial.psi": "-90°"})
    assert t.initial.psi == -math.pi / 2
    r = trackline.RudderLimits(max_angle="35 deg")
    assert r.max_angle == math.radians(35)
    r.max_angle = "0.5 rad"
    assert r.max_angle == 0.5
    r.max_angle = 0.25
    assert r.max_angle == 0.25
    with pytest.raises(ValueError, match="max_angle: '35 m': the unit m does not fit this key, whose unit is rad"):
        r.max_angle = "35 m"
    with pytest.raises(ValueError, match="no number with a unit"):
        r.max_angle = "35"
    with pytest.raises(trackline.ScenarioError, match="35 cannot be radians.*write `35 deg` for degrees"):
        trackline.Scenario.from_dict({"rudder": {"max_angle": 35}})


def test_version_and_revision_are_the_clis(cli):
    """One version (CMakeLists.txt's project()) and one build revision for the CLI and the module."""
    import trackline

    done = cli("--version")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"trackline {trackline.__version__} (git {trackline.__revision__})"


def test_override_keys_cannot_smuggle_a_value_or_comment():
    # Issue 21 item 5: {"vessel.K=0.8 #": "x"} was pasted as "vessel.K=0.8 #=x" and set K.
    s = trackline.Scenario.from_file(SCENARIOS / "paper-case1.yaml")
    for key in ["vessel.K=0.8 #", "vessel.K#", "vessel.K\nvessel.T", "vessel.K\r", "vessel.K\u2028"]:
        with pytest.raises(ValueError, match="override key") as caught:
            s.with_overrides({key: "x"})
        assert repr(key) in str(caught.value)
        assert not isinstance(caught.value, trackline.ScenarioError)
    for text in ["vessel.K=0.8\nvessel.T=0.4", "vessel.K=0.8\r", "vessel.K#x=0.8"]:
        with pytest.raises(ValueError, match="override"):
            s.with_overrides([text])
    # A string value with a line break is quoted, so it stays one value (and is refused as a number).
    with pytest.raises(trackline.ScenarioError, match="vessel.K"):
        s.with_overrides({"vessel.K": "0.8\nvessel.T: 1"})
    # What is legal still is.
    assert s.with_overrides({"vessel.K": 0.5}).overrides[-1] == "vessel.K=0.5"
    assert s.with_overrides(["vessel.K=0.5 # a comment"]).overrides[-1] == "vessel.K=0.5 # a comment"
