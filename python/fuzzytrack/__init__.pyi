# Type stubs of fuzzytrack (docs/python.md). The compiled part is fuzzytrack._core.
import enum
from typing import Any, Literal, Mapping, NamedTuple, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

from . import spec as spec
from .spec import (Builder as Builder, bell as bell, from_spec as from_spec, function as function,
                   gaussian as gaussian, gaussian2 as gaussian2, linear as linear, points as points,
                   ramp as ramp, rectangle as rectangle, sigmoid as sigmoid, singleton as singleton,
                   term as term, trapezoid as trapezoid, triangle as triangle)

Compat = Literal["fuzzylite", "octave", "exact"]
Format = Literal["ini", "json", "xml", "fis", "fll", "fcl"]
ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
StatusArray = npt.NDArray[np.int8]

class Error(ValueError):
    """An error in an engine file or description: str(e) is 'file:line:column: error: message'."""
    message: Optional[str]
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class Status(enum.IntEnum):
    """The status of one evaluated point (fuzzy::Status)."""
    OK = 0
    NAN_INPUT = 1
    OUT_OF_RANGE = 2

class Term(NamedTuple):
    name: str
    type: str
    parameters: tuple[float, ...]
    formula: Optional[str]

class Variable(NamedTuple):
    name: str
    range: tuple[float, float]
    terms: tuple[Term, ...]

class Engine:
    """An immutable, validated fuzzy engine; load(), loads() or Engine.from_spec() make one."""
    @property
    def name(self) -> str: ...
    @property
    def inputs(self) -> tuple[Variable, ...]: ...
    @property
    def outputs(self) -> tuple[Variable, ...]: ...
    @property
    def rules(self) -> list[str]: ...
    @property
    def stateful(self) -> bool: ...
    def reset(self) -> None: ...
    @overload
    def evaluate(self, x: ArrayLike, threads: int = 1, errors: Literal["nan", "raise"] = "nan",
                 return_status: Literal[False] = False) -> FloatArray: ...
    @overload
    def evaluate(self, x: ArrayLike, threads: int = 1, errors: Literal["nan", "raise"] = "nan", *,
                 return_status: Literal[True]) -> tuple[FloatArray, StatusArray]: ...
    def __call__(self, **inputs: float) -> dict[str, float]: ...
    def explain(self, x: ArrayLike, points: int = 201) -> dict[str, Any]: ...
    def surface(self, output: Optional[str] = None, inputs: Union[str, Sequence[str], None] = None,
                n: int = 41, fixed: Optional[Mapping[str, float]] = None) -> tuple[FloatArray, ...]: ...
    def save(self, path: str) -> list[str]: ...
    @staticmethod
    def from_spec(spec: Mapping[str, Any], compat: Optional[Compat] = None) -> "Engine": ...

def load(path: str, compat: Optional[Compat] = None) -> Engine: ...
def loads(text: str, format: Format, compat: Optional[Compat] = None, file: str = "<string>") -> Engine: ...
