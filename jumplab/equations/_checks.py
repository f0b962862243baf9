"""Argument validation shared by the numeric equations.

Every check returns the argument as a float ndarray and raises
:class:`~jumplab.errors.JumpLabError` with a message naming the argument, the bad value and
the limit it broke.

>>> positive("t_air", [0.5, 0.7], "s")
array([0.5, 0.7])
>>> positive("t_air", -0.2, "s")
Traceback (most recent call last):
...
jumplab.errors.JumpLabError: t_air must be > 0 s, got -0.2
"""

from __future__ import annotations

import numpy as np

from ..errors import JumpLabError

__all__ = [
    "finite",
    "positive",
    "nonnegative",
    "in_range",
    "vector",
    "same_dim",
    "gravity_vector",
]


def _fmt(value: float) -> str:
    return f"{float(value):.6g}"


def _describe(a: np.ndarray, bad: np.ndarray) -> str:
    """The first offending value of ``a`` (where ``bad``), with its index for arrays."""
    if a.ndim == 0:
        return _fmt(a)
    idx = tuple(int(i) for i in np.argwhere(bad)[0])
    n = int(np.count_nonzero(bad))
    return f"{_fmt(a[idx])} at index {idx} ({n} of {a.size} values)"


def _unit(unit: str) -> str:
    return f" {unit}" if unit else ""


def finite(name: str, x, unit: str = "") -> np.ndarray:
    """``x`` as a float array; NaN, inf and non-numbers are refused."""
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise JumpLabError(f"{name} must be a real number or an array of them, got {x!r}") from None
    bad = ~np.isfinite(a)
    if bad.any():
        raise JumpLabError(f"{name} must be finite{_unit(unit)}, got {_describe(a, bad)}")
    return a


def positive(name: str, x, unit: str = "") -> np.ndarray:
    """``x`` as a finite float array with every element > 0."""
    a = finite(name, x, unit)
    bad = a <= 0
    if bad.any():
        raise JumpLabError(f"{name} must be > 0{_unit(unit)}, got {_describe(a, bad)}")
    return a


def nonnegative(name: str, x, unit: str = "") -> np.ndarray:
    """``x`` as a finite float array with every element >= 0."""
    a = finite(name, x, unit)
    bad = a < 0
    if bad.any():
        raise JumpLabError(f"{name} must be >= 0{_unit(unit)}, got {_describe(a, bad)}")
    return a


def in_range(name: str, x, lo: float, hi: float, unit: str = "", lo_text: str = "",
             hi_text: str = "") -> np.ndarray:
    """``x`` as a finite float array with ``lo <= x <= hi`` everywhere."""
    a = finite(name, x, unit)
    bad = (a < lo) | (a > hi)
    if bad.any():
        lo_s = lo_text or _fmt(lo)
        hi_s = hi_text or _fmt(hi)
        raise JumpLabError(
            f"{name} must lie in [{lo_s}, {hi_s}]{_unit(unit)}, got {_describe(a, bad)}"
        )
    return a


def vector(name: str, x, unit: str = "", dims: tuple[int, ...] = (2, 3)) -> np.ndarray:
    """``x`` as a finite float array whose last axis (the components) has length in ``dims``."""
    a = finite(name, x, unit)
    if a.ndim == 0 or a.shape[-1] not in dims:
        want = " or ".join(str(d) for d in dims)
        raise JumpLabError(
            f"{name} must be a vector with a last axis of length {want} "
            f"((x, y) or (x, y, z)), got shape {a.shape}"
        )
    return a


def same_dim(**vectors: np.ndarray) -> int:
    """The common last-axis length of already checked vectors; a mismatch is refused."""
    dims = {name: v.shape[-1] for name, v in vectors.items()}
    if len(set(dims.values())) > 1:
        text = ", ".join(f"{n} has {d}" for n, d in dims.items())
        raise JumpLabError(f"vectors must have the same dimension, but {text} components")
    return next(iter(dims.values()))


def gravity_vector(g: np.ndarray, dim: int) -> np.ndarray:
    """The gravity vector (0, -g[, 0]) with shape ``g.shape + (dim,)``.

    >>> gravity_vector(np.asarray(9.81), 3)
    array([ 0.  , -9.81,  0.  ])
    """
    down = np.zeros(dim)
    down[1] = -1.0
    return np.asarray(g, dtype=float)[..., None] * down
