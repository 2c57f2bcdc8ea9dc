"""trackline: path-following control and simulation of underactuated USVs, from Python.

The C++ library behind the ``trackline`` CLI (docs/python.md):

    import trackline
    scenario = trackline.Scenario.from_file("scenarios/paper-case3.yaml")
    result = trackline.simulate(scenario.with_overrides({"controller.type": "ndo-tlc"}))
    result.metrics["itae_we"]          # summary.json's keys
    result.trajectory["y_m"]           # the trajectory CSV's columns, as numpy arrays

Scenarios are read and validated by the CLI's reader, so an invalid one raises
:class:`ScenarioError` (a ValueError) with the CLI's message ``file:line:col: key.path: problem``
(one line per independent error of the file and its overrides, as ``trackline check`` prints them).
The runs release the GIL: threads and process pools run them in parallel.
"""

from __future__ import annotations

import json
import math
import os
import re
import warnings
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, Optional, Union

import numpy as np

from . import _trackline
from ._trackline import (  # noqa: F401  (re-exported)
    ControlOutput,
    Controller,
    ControllerInput,
    InputError,
    Measurement,
    ParameterError,
    Scenario,
    ScenarioError,
    UpdateStatus,
    controller_names,
    defaults_yaml,
    metric_names,
    trajectory_columns,
)

__version__ = _trackline.__version__
__revision__ = _trackline.__revision__

__all__ = [
    "Scenario", "ScenarioError", "ParameterError", "InputError", "simulate", "compare", "sweep", "design", "tune",
    "manoeuvre", "identify", "report", "Result", "ManoeuvreResult", "IdentifiedModel", "Trajectory", "SweepResult",
    "Controller", "ControllerInput", "Measurement", "ControlOutput", "UpdateStatus",
    "controller_names", "metric_names", "trajectory_columns", "defaults_yaml", "parameter_classes",
    "to_yaml",
]

# ---- values as YAML --------------------------------------------------------------------------

# Plain scalars YAML (or yaml-cpp) would read as something other than a string.
_RESERVED = {"null", "Null", "NULL", "~", "true", "True", "TRUE", "false", "False", "FALSE",
             "yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off", "Off", "OFF", "y", "Y", "n", "N"}
_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*\Z")


def _scalar(value: Any) -> str:
    """``value`` as a YAML scalar that reads back as the same value."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)  # the shortest text that reads back to the same double
    if value is None:
        return "null"
    if isinstance(value, str):
        if _PLAIN.match(value) and value not in _RESERVED:
            return value
        return json.dumps(value)  # a YAML double-quoted scalar
    raise TypeError(f"cannot write {type(value).__name__} {value!r} as a scenario value")


def _flow(value: Any) -> str:
    """``value`` in YAML flow style (one line)."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{_key(k)}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_flow(v) for v in value) + "]"
    return _scalar(value)


def _key(key: Any) -> str:
    if not isinstance(key, str):
        raise TypeError(f"scenario keys are strings, not {type(key).__name__} {key!r}")
    return _scalar(key)


def _block(mapping: Mapping, indent: str = "") -> str:
    lines = []
    for k, v in mapping.items():
        if isinstance(v, Mapping) and v:
            lines.append(f"{indent}{_key(k)}:\n" + _block(v, indent + "  "))
        elif isinstance(v, (list, tuple)) and v and all(isinstance(item, Mapping) and item for item in v):
            lines.append(f"{indent}{_key(k)}:")
            for item in v:
                body = _block(item, indent + "    ")
                lines.append(indent + "  - " + body[len(indent) + 4:].rstrip("\n"))
        else:
            lines.append(f"{indent}{_key(k)}: {_flow(v)}")
    return "".join(line + "\n" for line in lines)


def to_yaml(mapping: Mapping) -> str:
    """A dict (nested dicts, lists, numbers, strings) as the YAML text of a scenario file."""
    if not isinstance(mapping, Mapping):
        raise TypeError(f"a scenario is a mapping, not {type(mapping).__name__}")
    return _block(mapping) or "{}\n"  # an empty mapping: every default


def _override_texts(overrides: Union[Mapping[str, Any], Iterable[str]]) -> list[str]:
    """``{"vessel.T": 0.4}`` as the CLI's ``--set`` texts ``["vessel.T=0.4"]``; a list of
    ``"key=value"`` texts is taken as it is."""
    if isinstance(overrides, Mapping):
        for k in overrides:
            if not isinstance(k, str):
                raise TypeError(f"override keys are 'key.path' strs, not {type(k).__name__} {k!r}")
            _check_override_key(k)
        return [f"{k}={_flow(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        raise TypeError("overrides are a dict or a list of 'key.path=value' texts, not one string")
    texts = list(overrides)
    for text in texts:
        if not isinstance(text, str):
            raise TypeError(f"an override text is a 'key.path=value' str, not {type(text).__name__}")
        key, _, _ = text.partition("=")
        _check_override_key(key)
        if _LINE_BREAKS.search(text):
            raise ValueError(f"the override {text!r} has a line break: an override is one 'key.path=value' line")
    return texts


# A key is pasted into the text "key=value" that the CLI's --set reader splits at the first '=':
# an '=' or '#' in it, or a line break, would make the rest of the key a value or a comment
# ({"vessel.K=0.8 #": "x"} set K). YAML breaks lines at CR and LF, and NEL, LS and PS too.
_KEY_BREAKERS = re.compile("[=#\r\n\x85\u2028\u2029]")
_LINE_BREAKS = re.compile("[\r\n\x85\u2028\u2029]")


def _check_override_key(key: str) -> None:
    if _KEY_BREAKERS.search(key):
        raise ValueError(f"the override key {key!r} has '=', '#' or a line break, which no key path has")


# ---- Scenario --------------------------------------------------------------------------------

def _from_dict(d: Mapping, name: str = "<dict>") -> Scenario:
    """A scenario from a dict shaped like the YAML file, written as YAML and read by the same
    reader as a file (so the messages are the file's; ``name`` is the file name they give)."""
    return Scenario.from_text(to_yaml(d), name)


def _with_overrides(self: Scenario, overrides: Union[Mapping[str, Any], Iterable[str]]) -> Scenario:
    """A new scenario: this one's text with its overrides and then ``overrides`` applied, as
    the CLI's ``--set`` does. Keys are dotted key paths (``"controller.type"``,
    ``"disturbance.sine[0].amplitude"``); values are Python values (a dict merges into a
    section, a list replaces a list), or pass a list of ``"key.path=value"`` texts."""
    return self._with_override_texts(_override_texts(overrides))


def _scenario_repr(self: Scenario) -> str:
    extra = f", overrides={self.overrides!r}" if self.overrides else ""
    return f"<trackline.Scenario {self.name!r} from {self.file!r}{extra}>"


Scenario.from_dict = staticmethod(_from_dict)
Scenario.with_overrides = _with_overrides
Scenario.__repr__ = _scenario_repr


# ---- generated parameter classes -----------------------------------------------------------------

def _is_params(cls: Any) -> bool:
    return isinstance(cls, type) and "_fields" in cls.__dict__ and cls is not Scenario


parameter_classes = {name: cls for name, cls in vars(_trackline).items() if _is_params(cls)}
"""Every parameter class generated from the field tables, by name."""


def _to_value(value: Any) -> Any:
    if type(value) in parameter_classes.values():
        return value.to_dict()
    if isinstance(value, list):
        return [_to_value(v) for v in value]
    return value


def _params_init(original):
    def __init__(self, **fields):
        original(self)
        for key, value in fields.items():
            if key not in type(self)._fields:
                raise TypeError(f"{type(self).__name__} has no field {key!r} (fields: {', '.join(type(self)._fields)})")
            setattr(self, key, value)
    __init__.__doc__ = "Defaults, then each keyword argument set as a field."
    return __init__


def _to_dict(self) -> dict:
    """The fields as a dict shaped like the scenario's YAML section."""
    return {key: _to_value(getattr(self, key)) for key in type(self)._fields}


def _params_repr(self) -> str:
    return f"{type(self).__name__}(" + ", ".join(f"{k}={getattr(self, k)!r}" for k in type(self)._fields) + ")"


def _params_eq(self, other) -> bool:
    return type(self) is type(other) and self.to_dict() == other.to_dict()


for _cls in parameter_classes.values():
    _cls.__init__ = _params_init(_cls.__init__)
    _cls.to_dict = _to_dict
    _cls.__repr__ = _params_repr
    _cls.__eq__ = _params_eq
    _cls.__hash__ = None
    _cls.__module__ = "trackline"
Scenario.to_dict = _to_dict
Scenario.__module__ = "trackline"
globals().update(parameter_classes)
__all__ += sorted(parameter_classes)


# ---- results ---------------------------------------------------------------------------------

class Trajectory(Mapping):
    """A run's trajectory: one numpy array per column of the trajectory CSV (``t_s``, ``x_m``,
    ``y_m``, ``psi_rad``, ...; docs/cli.md), by key or attribute, rows every output.interval.
    The yaw-input columns are named for the vessel, as in its CSV: ``rudder_rad`` for the
    ships, ``yaw_moment_n_m`` [N m] for the Otter."""

    def __init__(self, table: np.ndarray, columns: Optional[Sequence[str]] = None):
        names = list(columns) if columns is not None else trajectory_columns()
        self._columns = {name: table[i] for i, name in enumerate(names)}
        for a in self._columns.values():
            a.flags.writeable = False

    def __getitem__(self, name: str) -> np.ndarray:
        return self._columns[name]

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self.__dict__["_columns"][name]
        except KeyError:
            # .get: unpickling looks attributes up before _columns is set.
            columns = self.__dict__.get("_columns", {})
            raise AttributeError(f"no trajectory column {name!r} (columns: {', '.join(columns)})") from None

    def __iter__(self):
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    def __dir__(self):
        return list(super().__dir__()) + list(self._columns)

    @property
    def rows(self) -> int:
        return len(self._columns["t_s"])

    def __repr__(self) -> str:
        return f"<trackline.Trajectory {self.rows} rows x {len(self)} columns>"


class Result:
    """One run: ``metrics`` is summary.json as a dict (null is None), ``trajectory`` the
    trajectory CSV's columns as numpy arrays."""

    def __init__(self, summary: str, table: np.ndarray, columns: Optional[Sequence[str]] = None):
        self.metrics: dict = json.loads(summary)
        self.trajectory = Trajectory(table, columns)

    @property
    def status(self) -> str:
        """converged, not_converged, limit_cycle or non_finite."""
        return self.metrics["status"]

    @property
    def controller(self) -> str:
        return self.metrics["controller"]

    def __repr__(self) -> str:
        return f"<trackline.Result {self.controller} {self.status} itae_we={self.metrics.get('itae_we')!r}>"


def simulate(scenario: Scenario, allow_long: bool = False, controller: Any = None) -> Result:
    """Runs ``scenario`` as ``trackline run`` does: the same validation (ParameterError), the
    same numbers (``metrics`` equals run's summary.json, ``trajectory`` its trajectory.csv).
    The GIL is released while it runs; Ctrl-C stops it (KeyboardInterrupt). A run estimated
    above 10 min of CPU time or 1 GB held in memory raises ParameterError with the estimate
    unless ``allow_long=True`` (then a RuntimeWarning), as ``run --allow-long``.

    ``controller``: a registered name (``"ilos-pid"``: the scenario with that controller.type),
    or your own controller, an object with ``update(m) -> float`` (docs/python.md, "Your own
    controller"): it replaces controller.type's law and is called once every
    ``controller.sample_time`` (required: a continuous scenario raises ParameterError naming
    it) with a :class:`ControllerInput`, the GIL taken for each call. The delay, the rudder
    limits, the metrics and the outputs are a built-in controller's; ``metrics["controller"]``
    is its ``name``. An exception it raises ends the run and is raised here, its traceback kept."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"simulate() takes a trackline.Scenario, not {type(scenario).__name__}")
    if isinstance(controller, str):
        scenario = scenario.with_overrides({"controller.type": controller})
        controller = None
    return Result(*_trackline._simulate(scenario, allow_long, controller))


def design(scenario: Scenario, all: bool = False) -> list[dict]:
    """The gains ``scenario`` runs with and the reason for each, as ``trackline design`` prints
    them (docs/tuning.md): one dict per gain with ``key`` (``controller.omega_n``, ...),
    ``used_by`` ("all" or the controllers' names), ``value`` [SI, the key's unit], ``reason``
    (the design rule with its numbers, or why it is given) and ``derived`` (False: the
    scenario's own value, ``controller.gains: given`` or a key it sets). Only the gains of its
    controller.type unless ``all``."""
    controller, rows = _trackline._design(scenario)
    if all:
        return rows
    return [row for row in rows if row["used_by"] == "all" or controller in row["used_by"].split()]


def tune(scenario: Union[Scenario, str, os.PathLike, Mapping], controller: Optional[str] = None, metric: str = "itae_y",
         bounds: Optional[Mapping[str, Sequence[float]]] = None, max_evaluations: int = 60, seed: int = 1,
         jobs: Optional[int] = None, constraints: Optional[Mapping[str, float]] = None, aggregate: str = "mean",
         algorithm: str = "LN_SBPLX", base_dir: Union[str, os.PathLike, None] = None, allow_long: bool = False,
         lanes: Union[str, int] = "auto") -> dict:
    """The controller's gains tuned as ``trackline tune`` does (docs/tuning.md, D18-D22): NLopt's
    ``algorithm`` searches ln(gain) within ``bounds`` ({"controller.omega_n": (lo, hi), ...};
    default: every gain of the design rule the controller uses, within a factor 4 of the lesser
    and greater of its value and the rule's) for the least ``metric`` (any key of
    :func:`metric_names`), the ``aggregate`` (mean or max) over the cases of ``scenario``: a
    :class:`Scenario`, or a sweep spec (a file, or a dict shaped like one whose ``base`` is
    resolved against ``base_dir``). A candidate with a run limit_cycle, non_finite or invalid,
    or an index above ``constraints`` ({"rms_rudder_rate": 0.02, ...}, the largest over the
    cases), is infeasible. ``max_evaluations`` candidates at most (the start is the first);
    ``seed`` seeds the global algorithm; cases run on ``jobs`` threads (default: every core),
    GIL released, and those of one structure together in SIMD lanes (``lanes``: "auto", "off", 2, 4
    or 8, as ``--lanes``), with results that depend on neither. Ctrl-C and the cost limits as for
    :func:`simulate`.

    Returns a dict: ``gains`` (the tuned gains, key -> value; None if nothing was feasible),
    ``value`` (their metric), ``start_value`` (the scenario's own gains'), ``feasible``,
    ``set`` (the --set overrides that replay the tuned gains), ``history`` (one dict per
    candidate: index, gains, value, constraints, failed_cases, feasible, penalised),
    ``summary`` (tune.json as a dict) and ``notes``."""
    bound_texts = [f"{key}={_scalar(float(lo))}:{_scalar(float(hi))}" for key, (lo, hi) in (bounds or {}).items()]
    constraint_texts = [f"{key}={_scalar(float(value))}" for key, value in (constraints or {}).items()]
    options = dict(controller=controller, metric=metric, bounds=bound_texts, constraints=constraint_texts,
                   aggregate=aggregate, algorithm=algorithm, max_evaluations=int(max_evaluations), seed=int(seed),
                   jobs=jobs, lanes=str(lanes), allow_long=allow_long)
    if isinstance(scenario, Scenario):
        raw = _trackline._tune(scenario, None, "", "", "", **options)
    elif isinstance(scenario, Mapping):
        directory = os.fspath(base_dir) if base_dir is not None else os.getcwd()
        raw = _trackline._tune(None, None, to_yaml(scenario), "<dict>", directory, **options)
    else:
        raw = _trackline._tune(None, os.fspath(scenario), "", "", "", **options)
    summary_text, history, notes = raw
    summary = json.loads(summary_text)
    best = summary["best"]
    return {
        "gains": dict(best["gains"]) if best else None,
        "value": best["value"] if best else None,
        "start_value": summary["start"]["value"],
        "feasible": summary["found_feasible"],
        "set": summary["set"],
        "history": list(history),
        "summary": summary,
        "notes": list(notes),
    }


def compare(scenario: Scenario, controllers: Optional[Sequence[Any]] = None, jobs: Optional[int] = None,
            allow_long: bool = False) -> dict[str, Result]:
    """``scenario`` run with each of ``controllers`` (registered names; default every one), as
    ``trackline compare`` does: every controller's scenario is validated before any runs, the
    runs go on ``jobs`` threads (default: every core) with the GIL released. Returns
    {name: Result} in the order given; each result's ``metrics`` also has ``display_name``.
    Ctrl-C and the cost limits (summed over the controllers) as for :func:`simulate`.

    Your own controllers (objects with ``update(m) -> float``, as for :func:`simulate`) may
    stand beside the names: ``["ilos-pid", "fdo-tlc", mine]``. Each runs the base scenario
    itself (its controller.type left as it is), keyed by its ``name`` (default: its class
    name), after the registered ones have run in parallel. Names must be distinct."""
    if isinstance(controllers, str):
        controllers = [c for c in controllers.split(",")]
    out = {}
    for name, display, raw in _trackline._compare(scenario, list(controllers or []), jobs, allow_long):
        result = Result(*raw)
        result.display_name = display
        out[name] = result
    return out


class SweepResult:
    """A sweep: ``cases`` is cases.csv as a numpy structured array (its columns, numbers as
    float64, the case index and steps as int64, texts as str), ``summary`` summary.json as a
    dict, ``parameters`` the varied key paths."""

    def __init__(self, columns, parameters, numbers, rows, summary):
        self.columns: list[str] = list(columns)
        self.parameters: list[str] = list(parameters)
        self.summary: dict = json.loads(summary)
        metrics = metric_names()

        def text_dtype(values):
            return f"U{max([1] + [len(v) for v in values])}"

        dtype = [("case", np.int64), ("controller", text_dtype([r[1] for r in rows]))]
        for i, (key, number) in enumerate(zip(self.parameters, numbers)):
            dtype.append((key, np.float64) if number else (key, text_dtype([r[2][i] for r in rows])))
        dtype.append(("status", text_dtype([r[3] for r in rows])))
        dtype += [(m, np.float64) for m in metrics]
        dtype += [("steps", np.int64), ("reason", text_dtype([r[6] for r in rows]))]
        if [name for name, _ in dtype] != self.columns:
            raise AssertionError(f"the sweep's columns {self.columns} are not those built {[n for n, _ in dtype]}")
        self.cases = np.array([(r[0], r[1], *r[2], r[3], *r[4], r[5], r[6]) for r in rows], dtype=dtype)

    def __repr__(self) -> str:
        return f"<trackline.SweepResult {len(self.cases)} rows, parameters {self.parameters}>"


def sweep(spec: Union[str, os.PathLike, Mapping], jobs: Optional[int] = None, base_dir: Union[str, os.PathLike, None] = None,
          allow_long: bool = False, lanes: Union[str, int] = "auto") -> SweepResult:
    """Runs a sweep as ``trackline sweep`` does (docs/sweep.md): every case with every
    controller on ``jobs`` threads (default: every core), GIL released. ``spec`` is a spec file
    or a dict shaped like one; a dict's ``base`` scenario path is resolved against
    ``base_dir`` (default: the working directory). ``lanes`` ("auto", "off", 2, 4 or 8) is
    ``--lanes``: the cases of one structure run together in SIMD lanes (docs/sweep.md). The rows
    do not depend on ``jobs`` or ``lanes``. Ctrl-C and the cost limits (over cases x
    controllers) as for :func:`simulate`."""
    if isinstance(spec, Mapping):
        directory = os.fspath(base_dir) if base_dir is not None else os.getcwd()
        raw = _trackline._sweep(None, to_yaml(spec), "<dict>", directory, jobs, str(lanes), allow_long)
    else:
        raw = _trackline._sweep(os.fspath(spec), "", "", "", jobs, str(lanes), allow_long)
    return SweepResult(*raw)


class ManoeuvreResult:
    """A manoeuvring trial: ``summary`` is the CLI's manoeuvre.json as a dict (``indices``, in
    its keys and units: ``advance_m``, ``tactical_diameter_m``, ``first_overshoot_deg``, ...;
    null/None where the trial never reached an index), ``trajectory`` manoeuvre.csv's columns
    as numpy arrays (``t_s``, ``x_m``, ...; rows every output.interval)."""

    def __init__(self, summary: str, table: np.ndarray, columns: Sequence[str]):
        self.summary: dict = json.loads(summary)
        self.trajectory = Trajectory(table, columns)

    @property
    def indices(self) -> dict:
        """The trial's indices: manoeuvre.json's ``indices``."""
        return self.summary["indices"]

    def __repr__(self) -> str:
        return f"<trackline.ManoeuvreResult {self.summary['manoeuvre']} of the {self.summary['vessel']} vessel>"


def _nan(value: Optional[float]) -> float:
    return math.nan if value is None else float(value)


def _vessel_scenario(scenario: Union[Scenario, str, os.PathLike], overrides: Any, function: str) -> tuple:
    """The arguments that read ``scenario`` as the CLI's manoeuvre and identify read one (its
    vessel, environment and step only: no path or controller model needed): a Scenario's text,
    file name and overrides, or a scenario file's path; then ``overrides`` (as --set)."""
    more = _override_texts(overrides) if overrides is not None else []
    if isinstance(scenario, Scenario):
        return None, scenario.text, scenario.file, list(scenario.overrides) + more
    if isinstance(scenario, (str, os.PathLike)):
        return os.fspath(scenario), "", "", more
    raise TypeError(f"{function}() takes a trackline.Scenario or a scenario file's path, not {type(scenario).__name__}")


def manoeuvre(scenario: Union[Scenario, str, os.PathLike], trial: str, rudder: Optional[float] = None, yaw_moment: Optional[float] = None,
              heading: Optional[float] = None, steps: Optional[Sequence[Any]] = None, execute_at: float = 10.0,
              duration: Optional[float] = None, overrides: Any = None, allow_long: bool = False) -> ManoeuvreResult:
    """Runs a manoeuvring trial as ``trackline manoeuvre TRIAL SCENARIO`` does (docs/vessels.md,
    "Manoeuvres"): ``trial`` is ``"turning-circle"``, ``"zigzag"`` or ``"heading-steps"``; the
    options are the CLI's, with its defaults: ``rudder`` [deg] (--rudder), ``yaw_moment`` [N m]
    (--yaw-moment), ``heading`` [deg] (--heading), ``steps`` (--step: ``"T:DEG"`` texts or
    ``(t_s, heading_deg)`` pairs), ``execute_at`` [s] (--execute-at), ``duration`` [s]
    (--duration). ``scenario`` is a Scenario or a scenario file's path, read as the CLI reads it
    (its vessel, environment and step: a ship without a controller.model is fine), with
    ``overrides`` ({key: value} or "key=value" texts, as --set). An option that does not fit the trial or the vessel raises ParameterError
    with the CLI's message, its ``key_path`` the option (``"--rudder"``). Nothing is written.
    GIL released while it runs; Ctrl-C and the cost limits as for :func:`simulate`."""
    where = _vessel_scenario(scenario, overrides, "manoeuvre")
    texts = []
    for step in steps or []:
        texts.append(step if isinstance(step, str) else f"{float(step[0])!r}:{float(step[1])!r}")
    return ManoeuvreResult(*_trackline._manoeuvre(*where, trial, _nan(rudder), _nan(yaw_moment), _nan(heading),
                                                  texts, float(execute_at), _nan(duration), allow_long))


class IdentifiedModel:
    """A Nomoto model fitted to a zig-zag (:func:`identify`): ``fit`` the fit as a dict (``K``,
    ``T``, ``alpha``, ``rudder_offset``: each ``value``, ``standard_error``, ``ci95_low``,
    ``ci95_high``, ``fitted``; ``speed_m_s``, ``residual_rms_rad_s``, ``r_squared``,
    ``converged``, ``iterations``, ``formulation``, ``warning``, ``invalid_model``), ``yaml``
    the controller.model fragment the CLI writes to DIR/model.yaml (empty when the fit is no
    valid design model; ``invalid_model`` says why)."""

    def __init__(self, fit: str, yaml: str):
        self.fit: dict = json.loads(fit)
        self.yaml: str = yaml

    @property
    def K(self) -> float:
        """K [1/s per unit of the yaw input: per rad of rudder, (rad/s)/(N m) for a yaw moment]."""
        return self.fit["K"]["value"]

    @property
    def T(self) -> float:
        """T [s]."""
        return self.fit["T"]["value"]

    @property
    def alpha(self) -> float:
        """alpha [s²]."""
        return self.fit["alpha"]["value"]

    @property
    def speed(self) -> float:
        """The design model's speed: the vessel's at the execute [m/s]."""
        return self.fit["speed_m_s"]

    @property
    def converged(self) -> bool:
        return self.fit["converged"]

    def __repr__(self) -> str:
        return f"<trackline.IdentifiedModel K={self.K!r} T={self.T!r} alpha={self.alpha!r}>"


def identify(scenario: Union[Scenario, str, os.PathLike], manoeuvre: str = "zigzag-10",
             sample_time: Optional[float] = None, duration: float = 600.0, overrides: Any = None,
             allow_long: bool = False) -> IdentifiedModel:
    """Fits the nonlinear Nomoto model (K, T, alpha; model.md section 9) to a zig-zag of the
    scenario's vessel, as ``trackline identify SCENARIO`` does: ``manoeuvre`` ``"zigzag-10"``
    or ``"zigzag-20"`` (--manoeuvre), ``sample_time`` [s] (--sample-time; default every
    step), ``duration`` [s] (--duration); ``scenario`` and ``overrides`` as for
    :func:`manoeuvre`. The same numbers as the CLI's table and the same
    model.yaml text (for a scenario read from the same path). A bad option raises
    ParameterError with the CLI's message, ``key_path`` the option. Nothing is written; a fit
    that did not converge is returned (``converged`` False) where the CLI exits 1.
    GIL released while it runs; Ctrl-C and the cost limits as for :func:`simulate`."""
    return IdentifiedModel(*_trackline._identify(*_vessel_scenario(scenario, overrides, "identify"), manoeuvre, None if sample_time is None else float(sample_time),
                                                 float(duration), allow_long))


def report(directory: Union[str, os.PathLike], out: Union[str, os.PathLike, None] = None,
           no_figures: bool = False) -> str:
    """Writes the HTML page of a run, compare, sweep, manoeuvre or identify directory as
    ``trackline report DIR`` does (the same page, the same checks: the directory is data,
    nothing in it is run, a figure is shown only when its manifest records its SHA-256; the
    scenario in words, each status explained), to ``out`` (default
    DIR/report.html), whole or not at all. Returns the page's path; a figure left out warns
    (UserWarning) with the CLI's note. InputError or ScenarioError as the CLI's exit 66 and 65."""
    file, notes = _trackline._report(os.fspath(directory), None if out is None else os.fspath(out), no_figures)
    for note in notes:
        warnings.warn(note, UserWarning, stacklevel=2)
    return os.fspath(file)


def __dir__() -> list:
    """What ``dir(trackline)`` lists (PEP 562): the public API of ``__all__`` and the version,
    not the modules and typing names this file imports for itself (``np``, ``json``, ``os``,
    ``re``, ...), which ``dir`` listed before."""
    return sorted(set(__all__) | {"__version__", "__revision__"})
