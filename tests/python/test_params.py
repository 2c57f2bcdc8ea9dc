"""The parameter classes are generated from the field tables: names, docs, defaults and checks."""

import pathlib
import subprocess
import sys

import pytest

import trackline

from conftest import ROOT


def yaml_keys(section_yaml):
    """The keys of a section of `trackline defaults`'s YAML (top level of the text given)."""
    keys = []
    for line in section_yaml.splitlines():
        if line and not line.startswith((" ", "#")) and ":" in line:
            keys.append(line.split(":", 1)[0])
    return keys


def test_scenario_properties_are_the_yaml_top_level_keys():
    assert list(trackline.Scenario._fields) == yaml_keys(trackline.defaults_yaml("tlc"))


def test_every_class_comes_from_a_table():
    classes = trackline.parameter_classes
    assert {"ControllerParams", "NdoParams", "NomotoParams", "FdoParams", "VesselParams", "SimulationParams", "SineComponent"} <= set(classes)
    for name, cls in classes.items():
        assert cls._fields, name
        for key in cls._fields:
            prop = getattr(cls, key)
            assert isinstance(prop, property) and prop.__doc__, (name, key)
            assert key in cls._field_types


def test_attributes_are_the_keys_and_so_the_cxx_members():
    """The module names each property by its field's key (python/src/module.cpp, bind_fields:
    `cls.def_property(key, ...)`, key = f.key), and the keys are the C++ members (the naming
    rule of core/fields.hpp, checked by tests/tools/check_field_names.py, whose reading of the
    tables this compares with): a Python attribute, a YAML key and a C++ member are one name."""
    sys.path.insert(0, str(ROOT / "tests" / "tools"))
    try:
        import check_field_names
    finally:
        sys.path.pop(0)
    tables = check_field_names.tables(ROOT)
    assert check_field_names.problems(tables, {}) == []
    classes = {name: cls for name, cls in trackline.parameter_classes.items()}
    classes["Scenario"] = trackline.Scenario
    assert len(classes) > 20
    for name, cls in classes.items():
        assert name in tables, f"{name}: a Python class without a field table"
        expected = check_field_names.keys_of(tables, name)
        if expected is None:  # a registry's section (vessel, path): its parts' keys follow its own
            own = [row["key"] for row in tables[name] if row["key"] is not None]
            assert list(cls._fields[: len(own)]) == own, name
        else:
            assert list(cls._fields) == expected, name
    # The C++ spelling of an example from docs/scenario-format.md, through Python.
    assert trackline.ControllerParams(omega_n=2.0, zeta=0.9, k=0.01, sold_time_constant=2.0).omega_n == 2.0
    assert "max_rudder" in trackline.MarinerParams._fields and "sine" in trackline.DisturbanceParams._fields


def test_docstrings_carry_unit_range_and_doc():
    doc = trackline.NomotoParams.T.__doc__
    assert "[s]" in doc and "finite, in (0, 10000]" in doc
    # Embedded structs' keys are at the YAML's level: controller.k is TlcParams' guidance gain.
    assert list(trackline.ControllerParams._fields[:5]) == ["type", "gains", "k", "zeta", "omega_n"]
    assert "[1/m]" in trackline.ControllerParams.k.__doc__ and "paper" in trackline.ControllerParams.k.__doc__
    assert "one of: tlc, ndo-tlc, fdo-tlc, los-pid, ilos-pid" in trackline.ControllerParams.type.__doc__
    assert "Parameters NomotoParams" in trackline.NomotoParams.__doc__
    text = subprocess.run([sys.executable, "-c", "import trackline; help(trackline.NomotoParams)"],
                          capture_output=True, text=True, check=True).stdout
    assert "T\n" in text and "[s]" in text


def test_defaults_edit_and_validation():
    p = trackline.ControllerParams()
    assert p.type == "fdo-tlc"
    p.fdo.beta = 2.5  # sections are references into their owner
    assert p.fdo.beta == 2.5
    q = trackline.ControllerParams(type="tlc")
    assert q.type == "tlc" and q != p and trackline.ControllerParams() == trackline.ControllerParams()
    with pytest.raises(ValueError, match="'pid' is not one of"):
        p.type = "pid"
    with pytest.raises(TypeError, match="has no field 'omgea_n'"):
        trackline.ControllerParams(omgea_n=3)
    p.fdo.beta = -1.0
    with pytest.raises(trackline.ParameterError) as caught:
        trackline.Controller("fdo-tlc", p)
    assert caught.value.key_path.endswith("beta") and "must be" in str(caught.value)
    assert isinstance(caught.value, trackline.ScenarioError) and isinstance(caught.value, ValueError)
    d = trackline.Scenario.from_dict({}).to_dict()
    assert d["controller"]["type"] == "fdo-tlc" and isinstance(d["disturbance"]["sine"], list)


def test_stubs_are_up_to_date(tmp_path):
    """python/trackline/_trackline.pyi is what generate_stubs.py writes from the tables."""
    out = tmp_path / "_trackline.pyi"
    subprocess.run([sys.executable, str(ROOT / "python" / "generate_stubs.py"), str(out)], check=True)
    committed = (ROOT / "python" / "trackline" / "_trackline.pyi").read_text()
    assert out.read_text() == committed, (
        "python/trackline/_trackline.pyi is stale: regenerate it with "
        "PYTHONPATH=build/python /usr/bin/python3 python/generate_stubs.py python/trackline/_trackline.pyi")
    # The build tree's copy was generated by the build from the same module.
    built = pathlib.Path(trackline.__file__).with_name("_trackline.pyi")
    assert built.read_text() == committed
    # Every table field appears in the stubs, typed.
    for name, cls in trackline.parameter_classes.items():
        assert f"\nclass {name}:" in committed
        for key in cls._fields:
            assert f"def {key}(self) -> {cls._field_types[key]}:" in committed
    compile(committed, "_trackline.pyi", "exec")


def test_dir_lists_the_public_api_only():
    """dir(trackline) is __all__ and the version: not the modules the package imports itself."""
    listed = dir(trackline)
    for private in ("np", "json", "os", "re", "math", "Any", "Mapping"):
        assert private not in listed, private
    assert set(trackline.__all__) <= set(listed)
    for name in trackline.__all__:
        assert hasattr(trackline, name), name
    assert "__version__" in listed and "Scenario" in listed and "simulate" in listed
