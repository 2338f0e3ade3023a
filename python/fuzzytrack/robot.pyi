"""Type stubs of fuzzytrack.robot (python/fuzzytrack/robot.py and fuzzytrack._core.robot)."""
import os
from typing import Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Array = npt.NDArray[np.float64]
_Path = Union[str, os.PathLike[str]]

controller_names: Tuple[str, ...]
"""The controllers a scenario may list: kanayama, samson, pid, fpid, flc."""
metric_names: Tuple[str, ...]
"""The 20 metric names in the order of track's tables: IAE_p, ISE_p, ..., E_fb."""
METRIC_UNITS: dict[str, str]
"""The unit of each metric as track's tables print them."""


class Result:
    """One closed-loop run: the log's columns as read-only float64 arrays of len(result) samples,
    the metrics, the status. v, w, v_ff, w_ff, d_v, d_w and the factors are NaN at the last sample."""

    @property
    def t(self) -> _Array:
        """Sample times t_k = k·Ts [s]."""
    @property
    def x(self) -> _Array:
        """Robot position x_k [m]."""
    @property
    def y(self) -> _Array:
        """Robot position y_k [m]."""
    @property
    def phi(self) -> _Array:
        """Robot heading φ_k [rad], continuous."""
    @property
    def x_r(self) -> _Array:
        """Reference x_r(t_k) [m]."""
    @property
    def y_r(self) -> _Array:
        """Reference y_r(t_k) [m]."""
    @property
    def phi_r(self) -> _Array:
        """Reference heading φ_r(t_k) [rad], in [−π, π]."""
    @property
    def v_r(self) -> _Array:
        """Reference linear velocity [m/s]."""
    @property
    def w_r(self) -> _Array:
        """Reference angular velocity [rad/s]."""
    @property
    def e_x(self) -> _Array:
        """Tracking error along the robot's heading [m]."""
    @property
    def e_y(self) -> _Array:
        """Tracking error to the robot's left [m]."""
    @property
    def e_phi(self) -> _Array:
        """Heading error in [−π, π] [rad]."""
    @property
    def e_p(self) -> _Array:
        """Position error hypot(e_x, e_y) [m] (a new array)."""
    @property
    def v(self) -> _Array:
        """Applied (saturated) linear velocity [m/s]."""
    @property
    def w(self) -> _Array:
        """Applied (saturated) angular velocity [rad/s]."""
    @property
    def v_ff(self) -> _Array:
        """Feedforward part of v [m/s]."""
    @property
    def w_ff(self) -> _Array:
        """Feedforward part of w [rad/s]."""
    @property
    def d_v(self) -> _Array:
        """Input disturbance on v [m/s]."""
    @property
    def d_w(self) -> _Array:
        """Input disturbance on w [rad/s]."""
    @property
    def factors(self) -> Optional[_Array]:
        """Gain factors, shape (3, 3, len(result)): [channel x, y, phi][F_KP, F_KI, F_KD]; None
        for kanayama, samson and flc."""
    @property
    def columns(self) -> list[str]:
        """Column names in the order of track's CSV files (F_kp_x .. F_kd_phi when factors exist)."""
    @property
    def metrics(self) -> dict[str, float]:
        """{metric name: value} in track's order; inf for a settling time never reached, all NaN
        when the run diverged."""
    @property
    def status(self) -> str:
        """'ok' or 'diverged'."""
    @property
    def message(self) -> str:
        """Why and when a diverged run stopped; '' for a completed run."""
    @property
    def case(self) -> str: ...
    @property
    def controller(self) -> str: ...
    @property
    def disturbance(self) -> str:
        """The case's disturbance type: 'none', 'bias_noise', 'sinusoid' or 'step'."""
    @property
    def seed(self) -> Optional[int]:
        """The noise seed of a random case; None for the others."""
    @property
    def step(self) -> float:
        """Ts [s]."""
    def __getitem__(self, name: str) -> _Array:
        """Column `name` (any of .columns); KeyError otherwise."""
    def to_dict(self) -> dict[str, _Array]:
        """{column: array} in .columns order."""
    def __len__(self) -> int: ...


class Scenario:
    """A scenario file with its rule files loaded; fuzzytrack.Error (file, line, column) when bad."""

    def __init__(self, path: _Path) -> None: ...
    @staticmethod
    def from_string(text: str, file: _Path = "scenario.ini") -> "Scenario":
        """A scenario from text; `file` names it and resolves its relative paths."""
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def controllers(self) -> list[str]:
        """The controllers it runs, in its order."""
    @property
    def cases(self) -> list[str]:
        """The case names, in run order."""
    def case(self, name: str) -> dict[str, Union[str, float, int]]:
        """The settings of case `name`: 'name', 'disturbance' and that disturbance's keys."""
    @property
    def step(self) -> float:
        """Ts [s]."""
    @property
    def horizon(self) -> float:
        """T_end [s]."""
    @property
    def steps(self) -> int:
        """N = round(horizon/step)."""
    @property
    def trajectory(self) -> str:
        """'lemniscate', 'circle', 'line' or 'waypoints'."""
    @property
    def trajectory_settings(self) -> dict[str, Union[str, float]]: ...
    @property
    def simulation(self) -> dict[str, float]:
        """step, horizon, max_position_error, x0, y0, phi0, v_max, w_max."""
    @property
    def metrics_settings(self) -> dict[str, float]:
        """steady_from, settle_position, settle_heading."""
    @property
    def warnings(self) -> list[str]: ...
    def reference(self, t: npt.ArrayLike) -> dict[str, _Array]:
        """The reference at times t: 'x', 'y', 'phi', 'v', 'w' arrays of t's shape."""
    def simulate(self, controller: str, case: str, seed: Optional[int] = None) -> Result:
        """One closed-loop run (releases the GIL); ValueError for unknown names."""
    def _check_controller(self, name: str) -> None: ...


def simulate(controller: str, case: str, *, scenario: Union[Scenario, _Path],
             seed: Optional[int] = None) -> Result:
    """Scenario.simulate on a Scenario or a scenario file."""


def run(scenario: Union[Scenario, _Path], *, cases: Optional[Iterable[str]] = None,
        controllers: Optional[Iterable[str]] = None, seed: Optional[int] = None,
        threads: Optional[int] = 1) -> dict[Tuple[str, str], Result]:
    """Every case x controller: {(case, controller): Result}."""


def metrics_table(results: Union[Mapping[Tuple[str, str], Result], Sequence[Result]],
                  case: Optional[str] = None) -> str:
    """One case's metrics as track prints them."""
