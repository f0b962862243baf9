"""The exceptions jumplab raises.

Every error is a :class:`JumpLabError`, itself a :class:`ValueError`, so bad input can be
caught with ``except ValueError`` as well. Messages name the bad value and the limit it broke.

>>> import jumplab as jl
>>> issubclass(jl.UnreachableTargetError, jl.JumpLabError), issubclass(jl.RigError, ValueError)
(True, True)
"""

from __future__ import annotations

import numpy as np


class JumpLabError(ValueError):
    """Base class of every error raised by jumplab."""


class RigError(JumpLabError):
    """A rig (skeleton, muscles, contacts) is malformed.

    Parameters
    ----------
    field : str
        The rig field at fault, e.g. ``"joints[3].mass"`` or ``"muscles[0].k"``.
    message : str
        What is wrong with it.
    """

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(f"rig field {field!r}: {message}")


def _metres(v: np.ndarray) -> str:
    """A point in metres, to the millimetre, with no scientific notation or minus zero:
    ``(0.867, 0.000)``."""
    return "(" + ", ".join(f"{x:.3f}" for x in np.round(v, 3) + 0.0) + ")"


class UnreachableTargetError(JumpLabError):
    """The target lies beyond what the character's muscles can reach.

    Attributes
    ----------
    target : ndarray, shape (dim,)
        The target that was asked for.
    farthest : ndarray, shape (dim,)
        The farthest reachable ground point in the direction of the target.
    max_speed : float
        The greatest takeoff speed the rig's muscles can give, m/s.
    """

    def __init__(self, target, farthest, max_speed: float, detail: str = ""):
        self.target = np.asarray(target, dtype=float)
        self.farthest = np.asarray(farthest, dtype=float)
        self.max_speed = float(max_speed)
        t, f = (_metres(v) for v in (self.target, self.farthest))
        msg = (
            f"target {t} is out of reach: with a takeoff speed of at most "
            f"{self.max_speed:.3f} m/s the farthest point in that direction is {f}"
        )
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)
