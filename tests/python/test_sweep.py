"""trackline.sweep equals `trackline sweep`: the cases.csv columns and values, summary.json."""

import csv
import json
import math

import numpy as np
import pytest

import trackline

from conftest import FIXTURES


def test_sweep_file_equals_cli(cli, tmp_path):
    spec = FIXTURES / "sweep_grid.yaml"
    done = cli("sweep", spec, "--out", tmp_path, "--no-figures", "--jobs", "2")
    assert done.returncode in (0, 1), done.stderr  # 1: some cases are non-finite by design
    result = trackline.sweep(spec, jobs=2)
    with open(tmp_path / "cases.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(result.cases.dtype.names) == rows[0] == result.columns
    assert len(result.cases) == len(rows) - 1 == 8
    for got, want in zip(result.cases, rows[1:]):
        for name, cell in zip(rows[0], want):
            value = got[name]
            if result.cases.dtype[name].kind == "f":
                expected = float(cell) if cell else math.nan
                assert (math.isnan(value) and math.isnan(expected)) or value.hex() == expected.hex(), (name, cell)
            elif result.cases.dtype[name].kind == "i":
                assert value == int(cell), name
            else:
                assert value == cell, name
    assert result.summary == json.loads((tmp_path / "summary.json").read_text())
    assert result.cases["vessel.K"].dtype == np.float64 and result.cases["controller.sold_start"].dtype.kind == "U"
    assert (result.cases["status"] == "non_finite").sum() == 4


def test_sweep_dict_and_jobs_independent():
    spec = {"base": "sweep_base.yaml", "controllers": ["tlc", "fdo-tlc"], "set": {"simulation.duration": 2},
            "grid": {"vessel.K": [0.5, 0.6, 0.7]}}
    one = trackline.sweep(spec, jobs=1, base_dir=FIXTURES)
    two = trackline.sweep(spec, jobs=2, base_dir=FIXTURES)
    assert len(one.cases) == 6 and list(one.cases["controller"][:2]) == ["tlc", "fdo-tlc"]
    assert one.cases.tobytes() == two.cases.tobytes() and one.summary == two.summary
    # One case at a time and two to a lane group: the same bytes (the batch engine, docs/sweep.md).
    for lanes in ("off", 2):
        other = trackline.sweep(spec, jobs=1, base_dir=FIXTURES, lanes=lanes)
        assert one.cases.tobytes() == other.cases.tobytes() and one.summary == other.summary
    with pytest.raises(trackline.ParameterError) as caught:
        trackline.sweep(spec, base_dir=FIXTURES, lanes=3)
    assert caught.value.key_path == "sweep.lanes" and str(caught.value) == "'3' is not auto, off, 2, 4 or 8"


def test_bad_spec_raises_with_key_path():
    with pytest.raises(trackline.ScenarioError) as caught:
        trackline.sweep({"base": "sweep_base.yaml", "grid": {"vessel.KK": [1]}}, base_dir=FIXTURES)
    assert "vessel.KK" in str(caught.value) and caught.value.file == "<dict>"
    with pytest.raises(trackline.ScenarioError) as caught:
        trackline.sweep(FIXTURES / "sweep_bad_unknown_key.yaml")
    assert str(caught.value) == f"{FIXTURES / 'sweep_bad_unknown_key.yaml'}:3:1: controlers: unknown key (did you mean 'controllers'?)"
    assert caught.value.line == 3 and caught.value.key_path == "controlers"
