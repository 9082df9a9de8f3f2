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

    __slots__ = ("_handle",)

    def __init__(self, handle: "_puma560._Scenario") -> None:
        self._handle = handle

    @staticmethod
    def load(path: "os.PathLike[str] | str") -> "Scenario":
        """Reads and validates a scenario file; a relative model path in it is taken relative to
        the file's folder, as `puma sim` does."""
        return Scenario(_puma560._Scenario.load(os.fspath(path)))

    @staticmethod
    def from_dict(d: Mapping[str, Any], origin: str = "<dict>", base_dir: str = "") -> "Scenario":
        """A scenario from a dict of the file's schema (every key required, as in a file).
        `origin` names it in error messages; a relative model path is taken from `base_dir`."""
        try:
            text = json.dumps(d, allow_nan=False)
        except ValueError as e:  # NaN or infinity: JSON has no such numbers
            raise ScenarioError(f"{origin}: not valid JSON: {e}") from None
        except TypeError as e:
            raise TypeError(f"{origin}: a scenario dict holds only JSON values: {e}") from None
        return Scenario(_puma560._Scenario.from_json(text, origin, base_dir))

    @staticmethod
    def default(task: str = "planar", controller: str = "dnl_pid") -> "Scenario":
        """The library defaults: the task's defaults ('planar' or 'sphere'), the SPEC.md gains of
        the controller ('dnl_pid' or 'passive_pid'), environment and simulation defaults."""
        return Scenario(_puma560._Scenario.default(task, controller))

    def to_json(self) -> str:
        """The complete scenario file (every key), as `scenario_to_json` writes it."""
        return self._handle.to_json()

    def to_dict(self) -> Dict[str, Any]:
        """The scenario as a dict of the file's schema (a new dict: edit it freely)."""
        return json.loads(self.to_json())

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
    ScenarioError or ModelError."""
    return SimulationResult(*_puma560._simulate(scenario._handle))


def simulate_many(scenarios: Iterable[Scenario], threads: int = 0) -> List[SimulationResult]:
    """simulate() of each scenario, on `threads` C++ threads (0: one per core), the GIL released;
    results in the order given, the same for any thread count."""
    handles = [s._handle for s in scenarios]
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
