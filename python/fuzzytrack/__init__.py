"""fuzzytrack: the exact fuzzy-logic engine (and the tracking experiment) from Python.

    import fuzzytrack as f
    e = f.load("rules/paper/kp.ini")
    e.evaluate([0.0, 0.0])        # array([0.66666667])

See docs/python.md.
"""
from ._core import Engine, Error, load

__all__ = ["Engine", "Error", "load"]
