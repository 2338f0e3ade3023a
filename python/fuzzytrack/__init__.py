"""fuzzytrack: the exact fuzzy-logic engine (and the tracking experiment) from Python.

    import fuzzytrack as f
    e = f.load("rules/paper/kp.ini")
    e.evaluate([0.0, 0.0])                  # array([0.66666667]): the exact centroid, 2/3
    e.evaluate(np.zeros((1000, 2)))         # (1000, 1)
    e(e=0.0, de=0.0)                        # {'kp': 0.6666666666666666}

load() reads .ini/.json/.xml/.fis/.fll/.fcl; loads() reads text; Engine.from_spec() and Builder
make engines in code. See docs/python.md and help(fuzzytrack.Engine.evaluate).
"""
from ._core import Engine, Error, Status, Term, Variable, load, loads
from .spec import (Builder, bell, from_spec, function, gaussian, gaussian2, linear, points, ramp,
                   rectangle, sigmoid, singleton, term, trapezoid, triangle)

Engine.from_spec = staticmethod(from_spec)

__all__ = ["Builder", "Engine", "Error", "Status", "Term", "Variable", "bell", "from_spec", "function",
           "gaussian", "gaussian2", "linear", "load", "loads", "points", "ramp", "rectangle", "sigmoid",
           "singleton", "term", "trapezoid", "triangle"]

try:  # the robot part (python/fuzzytrack/robot.py), when the module was built with it
    from . import robot  # noqa: F401
except ImportError:
    pass
else:
    __all__.append("robot")
