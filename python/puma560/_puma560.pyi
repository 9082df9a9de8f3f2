# Type stub of the compiled extension puma560._puma560 (python/src/*.cpp), so that editors and
# type checkers complete it. Arrays are numpy float64, C order; SI units (m, rad, s, kg, N).
import os
from typing import Final, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

__version__: str
IK_FLAG_NAMES: List[str]
IK_STATUSES: List[str]
SINGULAR_SHOULDER: int
SINGULAR_ELBOW: int
SINGULAR_WRIST: int

class ModelError(ValueError): ...
class ScenarioError(ValueError): ...

class IkSolution:
    q: Final[FloatArray]  # (6,) rad
    branch: Final[str]  # 'left|right/up|down/no_flip|flip'
    flags: Final[List[str]]
    flags_mask: Final[int]
    residual: Final[float]
    position_error_m: Final[float]
    rotation_error_rad: Final[float]

class IkResult:
    status: Final[str]
    singularities: Final[List[str]]
    solutions: Final[List[IkSolution]]
    rejected_by_limits: Final[int]
    infinitely_many: Final[bool]
    def __len__(self) -> int: ...

class IkBatchResult:
    status: npt.NDArray[np.str_]  # (N,)
    status_code: npt.NDArray[np.uint8]  # (N,)
    singularities: npt.NDArray[np.uint32]  # (N,)
    count: npt.NDArray[np.int32]  # (N,)
    rejected_by_limits: npt.NDArray[np.int32]  # (N,)
    valid: npt.NDArray[np.bool_]  # (N, 8)
    q: FloatArray  # (N, 8, 6) rad
    branch: npt.NDArray[np.str_]  # (N, 8)
    flags: npt.NDArray[np.uint32]  # (N, 8)
    residual: FloatArray  # (N, 8)
    position_error_m: FloatArray  # (N, 8)
    rotation_error_rad: FloatArray  # (N, 8)
    def __len__(self) -> int: ...

class Model:
    @staticmethod
    def default() -> Model: ...
    @staticmethod
    def load(path: Union[str, bytes, "os.PathLike[str]"]) -> Model: ...  # ValueError: NUL byte
    def with_options(
        self,
        *,
        tool_length_m: Optional[float] = None,  # finite, in [-5, 5] m (as puma --tool)
        motor_inertia: Optional[bool] = None,
        friction: Optional[bool] = None,
    ) -> Model: ...
    name: Final[str]
    origin: Final[str]
    tool_length_m: Final[float]
    motor_inertia: Final[bool]
    friction: Final[bool]
    gravity_m_s2: Final[float]
    lower_limits_rad: Final[FloatArray]
    upper_limits_rad: Final[FloatArray]
    torque_limits_N_m: Final[FloatArray]
    # Each joint-vector argument: (6,) or a batch (N, 6); a batch adds a leading N axis.
    def fk(self, q: ArrayLike) -> FloatArray: ...  # (4, 4) | (N, 4, 4)
    def frames(self, q: ArrayLike) -> FloatArray: ...  # (7, 4, 4) | (N, 7, 4, 4)
    def jacobian(self, q: ArrayLike, *, frame: str = "base", point: str = "tool") -> FloatArray: ...
    # One pose T (4, 4) gives an IkResult, a batch T (N, 4, 4) an IkBatchResult: the shape of an
    # ArrayLike is not in its type, so the return type is the union.
    def ik(
        self,
        T: ArrayLike,
        *,
        limits: bool = False,
        seed: Optional[ArrayLike] = None,
        seed_metric: str = "l2",
    ) -> Union[IkResult, IkBatchResult]: ...
    def inverse_dynamics(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, wrench: Optional[ArrayLike] = None
    ) -> FloatArray: ...
    def inertia(self, q: ArrayLike) -> FloatArray: ...
    def coriolis_matrix(self, q: ArrayLike, qd: ArrayLike) -> FloatArray: ...
    def gravity(self, q: ArrayLike) -> FloatArray: ...
    def forward_dynamics(
        self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, wrench: Optional[ArrayLike] = None
    ) -> FloatArray: ...
    # Y @ parameters() == inverse_dynamics for the model's motor_inertia (off: Ia = 0 and the Ia
    # columns zero); a model with friction on raises ValueError (friction is not in chi).
    def regressor(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> FloatArray: ...
    def parameters(self) -> FloatArray: ...  # (66,)

def parameter_names() -> List[str]: ...
def qz() -> FloatArray: ...
def qr() -> FloatArray: ...
def qstretch() -> FloatArray: ...

class _Scenario:
    @staticmethod
    def load(path: str) -> _Scenario: ...
    @staticmethod
    def from_json(text: str, origin: str, base_dir: str) -> _Scenario: ...
    @staticmethod
    def default(task: str, controller: str) -> _Scenario: ...
    def to_json(self) -> str: ...
    name: Final[str]
    origin: Final[str]
    base_dir: Final[str]

def _simulate(scenario: _Scenario) -> Tuple[str, FloatArray]: ...
def _simulate_many(scenarios: Sequence[_Scenario], threads: int) -> List[Tuple[str, FloatArray]]: ...
def _trace_columns() -> List[str]: ...
