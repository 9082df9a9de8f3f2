"""The PUMA 560 from Python: the model, kinematics, dynamics, analytic inverse kinematics and
the hybrid force/position simulator of the puma560 C++ library (pybind11), on numpy float64
arrays in SI units (m, rad, s, kg, N). Frames: 0 the base (z0 up, gravity along -z0), E the tool
frame (frame 6 moved by l6 along z6).

    import numpy as np, puma560
    robot = puma560.Model.default()
    T = robot.fk([0, -0.5, 1.2, 0, 0.4, 0])       # X_0E, 4x4
    for s in robot.ik(T).solutions:               # the eight solutions, labelled
        print(s.branch, s.q, s.residual)
    run = puma560.simulate(puma560.load_scenario("scenarios/planar_dnl_case1.json"))
    print(run.summary["simulation"]["status"], run.trace["F_measured_N"].max())

Every function taking joint vectors (6,) also takes a batch (N, 6) and then loops in C++ with
the GIL released. Bad input raises TypeError (not numbers) or ValueError (shape, NaN, range).
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional

import numpy as np

from ._puma560 import (  # noqa: F401  (the public API of the extension)
    IK_FLAG_NAMES,
    IK_STATUSES,
    SINGULAR_ELBOW,
    SINGULAR_SHOULDER,
    SINGULAR_WRIST,
    IkBatchResult,
    IkResult,
    IkSolution,
    Model,
    ModelError,
    ScenarioError,
    __version__,
    parameter_names,
    qr,
    qstretch,
    qz,
)
from . import _puma560

#: The columns of a simulation trace, in the order of `puma sim`'s trace.csv.
TRACE_COLUMNS: List[str] = list(_puma560._trace_columns())


class Scenario:
    """A scenario file (format puma560-scenario/1, see scenarios/): the task, the controller and
    its gains, the environment and the simulation options, validated by the library's loader.

    Edit it as a dict: ``d = s.to_dict(); d["controller"]["gains"]["K_f"] = 50.0;
    s2 = Scenario.from_dict(d)``. Errors raise ScenarioError with the message `puma sim` prints
    (the origin, the key path such as controller.gains.Kp[2], the expected range).
    """

    __slots__ = ("_handle", "_model_dir")

    def __init__(self, handle: "_puma560._Scenario", model_dir: str = "") -> None:
        if not isinstance(handle, _puma560._Scenario):
            raise TypeError(
                "Scenario() is built by load_scenario(path), Scenario.from_dict(d) or "
                f"Scenario.default(), got {type(handle).__name__}"
            )
        self._handle = handle
        # The absolute folder a relative "model" path is taken from ("" when there is none):
        # to_dict() writes the model path resolved against it.
        self._model_dir = model_dir

    @staticmethod
    def load(path: "os.PathLike[str] | str") -> "Scenario":
        """Reads and validates a scenario file; a relative model path in it is taken relative to
        the file's folder, as `puma sim` does. ValueError for a path with a NUL byte."""
        p = os.fspath(path)
        if (b"\0" if isinstance(p, bytes) else "\0") in p:
            raise ValueError(f"path: embedded null byte in {p!r}")
        handle = _puma560._Scenario.load(p)
        return Scenario(handle, os.fsdecode(os.path.dirname(os.path.abspath(p))))

    @staticmethod
    def from_dict(
        d: Mapping[str, Any], origin: str = "<dict>", base_dir: "os.PathLike[str] | str" = ""
    ) -> "Scenario":
        """A scenario from a dict of the file's schema (every key required, as in a file).
        `origin` names it in error messages. A relative "model" path is taken from `base_dir`
        ("" : the current directory when simulated); a dict from to_dict() already holds the
        model path made absolute, so ``Scenario.from_dict(s.to_dict())`` uses the same model
        file as `s`. numpy scalars and arrays are taken as the numbers and lists they hold; NaN
        or an infinity raises ScenarioError naming the key."""
        _reject_non_finite(d, origin, "")
        try:
            text = json.dumps(d, allow_nan=False, default=_json_value)
        except ValueError as e:  # NaN or infinity inside a numpy array
            raise ScenarioError(f"{origin}: not valid JSON: {e}") from None
        except TypeError as e:
            raise TypeError(f"{origin}: a scenario dict holds only JSON values: {e}") from None
        base = os.fsdecode(os.fspath(base_dir))
        handle = _puma560._Scenario.from_json(text, origin, base)
        return Scenario(handle, os.path.abspath(base) if base else "")

    @staticmethod
    def default(task: str = "planar", controller: str = "dnl_pid") -> "Scenario":
        """The library defaults: the task's defaults ('planar' or 'sphere'), the SPEC.md gains of
        the controller ('dnl_pid' or 'passive_pid'), environment and simulation defaults."""
        return Scenario(_puma560._Scenario.default(task, controller))

    def to_json(self) -> str:
        """The complete scenario file (every key), as `scenario_to_json` writes it."""
        return self._handle.to_json()

    def to_dict(self) -> Dict[str, Any]:
        """The scenario as a dict of the file's schema (a new dict: edit it freely). A relative
        "model" path is written resolved against the scenario file's folder (an absolute path),
        so that from_dict() of the dict reads the same model file from any current directory;
        to_json() keeps the path as the file has it."""
        d = json.loads(self.to_json())
        model = d.get("model")
        if isinstance(model, str) and self._model_dir and not os.path.isabs(model):
            d["model"] = os.path.join(self._model_dir, model)
        return d

    @property
    def name(self) -> str:
        return self._handle.name

    @property
    def origin(self) -> str:
        """The file it was read from, or the origin given to from_dict."""
        return self._handle.origin

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, origin={self.origin!r})"


def load_scenario(path: "os.PathLike[str] | str") -> Scenario:
    """Scenario.load(path)."""
    return Scenario.load(path)


def _json_value(x: Any) -> Any:
    """json.dumps' fallback: numpy scalars and arrays as the Python numbers and lists they hold
    (sweeps build gains with np.arange / np.linspace)."""
    if isinstance(x, (np.generic, np.ndarray)):
        return x.tolist()
    raise TypeError(f"Object of type {type(x).__name__} is not JSON serializable")


def _reject_non_finite(x: Any, origin: str, key: str) -> None:
    """ScenarioError naming the key path (controller.gains.Kp[2]) of a NaN or an infinity:
    JSON has no such numbers, so the file loader could never see them."""
    if isinstance(x, Mapping):
        for k, v in x.items():
            _reject_non_finite(v, origin, f"{key}.{k}" if key else str(k))
    elif isinstance(x, (list, tuple)) or (isinstance(x, np.ndarray) and x.ndim > 0):
        for i, v in enumerate(x):
            _reject_non_finite(v, origin, f"{key}[{i}]")
    elif isinstance(x, (float, np.floating)) and not np.isfinite(x):
        raise ScenarioError(f"{origin}: key '{key}': {x!r} is not a finite number")


def _handle_of(scenario: Any, what: str) -> "_puma560._Scenario":
    if not isinstance(scenario, Scenario):
        raise TypeError(
            f"{what} takes a Scenario (load_scenario(path), Scenario.from_dict(d) or "
            f"Scenario.default()), got {type(scenario).__name__}"
        )
    return scenario._handle


class SimulationResult:
    """One run: `summary`, the dict of `puma sim`'s summary.json, and `trace`, its trace.csv as
    named float64 columns (TRACE_COLUMNS; rotation errors in degrees, mode and in_contact 0/1)."""

    __slots__ = ("summary", "trace")

    def __init__(self, summary_json: str, trace: np.ndarray) -> None:
        self.summary: Dict[str, Any] = json.loads(summary_json)
        self.trace: Dict[str, np.ndarray] = {name: trace[k] for k, name in enumerate(TRACE_COLUMNS)}

    @property
    def status(self) -> str:
        """'completed', 'diverged' or 'failed' (the summary says when and why)."""
        return self.summary["simulation"]["status"]

    def __repr__(self) -> str:
        n = len(self.trace["t_s"])
        return f"SimulationResult(status={self.status!r}, samples={n})"


def simulate(scenario: Scenario) -> SimulationResult:
    """Runs the closed-loop simulation of a scenario, as `puma sim` does (the same numbers, to
    the last bit), in C++ with the GIL released. A run that diverges is a result (its status),
    not an exception; a scenario that cannot run (unreachable task, bad model file) raises
    ScenarioError or ModelError. TypeError for anything but a Scenario."""
    return SimulationResult(*_puma560._simulate(_handle_of(scenario, "simulate()")))


def simulate_many(scenarios: Iterable[Scenario], threads: int = 0) -> List[SimulationResult]:
    """simulate() of each scenario, on `threads` C++ threads (0: one per core), the GIL released;
    results in the order given, the same for any thread count.

    Every scenario is checked before any runs (the model file, the controller, the task's
    reachability: what `puma sim` checks before it simulates). When one cannot run, none is
    simulated and the error of the first such scenario is raised (ScenarioError or ModelError)
    with its index and name, e.g. "scenarios[1] ('far_away'): <dict>: the task is not reachable
    ...". A run that diverges is a result (its status), as in simulate()."""
    handles = [_handle_of(s, f"simulate_many(): scenarios[{i}]") for i, s in enumerate(scenarios)]
    return [SimulationResult(*r) for r in _puma560._simulate_many(handles, threads)]


__all__ = [
    "IK_FLAG_NAMES",
    "IK_STATUSES",
    "SINGULAR_ELBOW",
    "SINGULAR_SHOULDER",
    "SINGULAR_WRIST",
    "TRACE_COLUMNS",
    "IkBatchResult",
    "IkResult",
    "IkSolution",
    "Model",
    "ModelError",
    "Scenario",
    "ScenarioError",
    "SimulationResult",
    "load_scenario",
    "parameter_names",
    "qr",
    "qstretch",
    "qz",
    "simulate",
    "simulate_many",
]
