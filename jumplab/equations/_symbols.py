"""Sympy symbols shared by the derivations (imported only inside sympy builders)."""

from __future__ import annotations

import sympy as sp

AXES = ("x", "y", "z")

# scalars used by several derivations
r = sp.Symbol("r", positive=True)
r1 = sp.Symbol("r_1", positive=True)
r2 = sp.Symbol("r_2", positive=True)
theta = sp.Symbol("theta", real=True)
k = sp.Symbol("k", nonnegative=True)
s = sp.Symbol("s", nonnegative=True)
s_rest = sp.Symbol("s_rest", positive=True)
delta = sp.Symbol("Delta", real=True)
F = sp.Symbol("F", real=True)
tau = sp.Symbol("tau", real=True)
m = sp.Symbol("m", positive=True)
M = sp.Symbol("M", positive=True)
t = sp.Symbol("t", real=True)
dt = sp.Symbol("Delta_t", positive=True)
g = sp.Symbol("g", positive=True)
v = sp.Symbol("v", positive=True)


def vec(base: str, dim: int, **assumptions) -> tuple[sp.Symbol, ...]:
    """Component symbols ``base_x, base_y[, base_z]`` (real unless told otherwise)."""
    assumptions.setdefault("real", True)
    return tuple(sp.Symbol(f"{base}_{a}", **assumptions) for a in AXES[:dim])


def gravity(dim: int, g_sym: sp.Symbol = g) -> sp.Matrix:
    """The gravity vector (0, -g[, 0])."""
    comps = [0, -g_sym, 0][:dim]
    return sp.Matrix(comps)


def col(items) -> sp.Matrix:
    return sp.Matrix(list(items))
