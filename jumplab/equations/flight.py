"""In the air: the mechanical energy and the horizontal momentum, both conserved along the
ballistic path (y up, gravity (0, -g[, 0]))."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = ["flight_energy", "horizontal_momentum"]


def _path(dim: int):
    import sympy as sp

    from ._symbols import col, g, gravity, vec

    t = sp.Symbol("t", real=True)
    x0, v0 = vec("x0", dim), vec("v0", dim)
    a = gravity(dim)
    vel = col(v0) + a * t
    pos = col(x0) + col(v0) * t + a * t**2 / 2
    return t, g, x0, v0, vel, pos


def _derive_flight_energy(dim: int) -> Derived:
    import sympy as sp

    from ._symbols import m, vec

    t, g, x0, v0, vel, pos = _path(dim)
    x, v = vec("x", dim), vec("v", dim)
    energy = m * sum(c**2 for c in v) / 2 + m * g * x[1]
    along = energy.subs(dict(zip(x, pos, strict=True))).subs(dict(zip(v, vel, strict=True)))
    E = sp.Symbol("E")
    return Derived(
        lhs=E,
        expr=energy,
        symbols={"m": sp.Symbol("m", positive=True), "x": x, "v": v, "g": g},
        steps=[
            ("Mechanical energy: kinetic plus potential (height y)", sp.Eq(E, energy)),
            ("Along the ballistic path x(t), v(t)", sp.Eq(sp.Symbol("E(t)"), sp.expand(along))),
            ("Its rate of change", sp.Eq(sp.Derivative(sp.Symbol("E"), t),
                                          sp.simplify(sp.diff(along, t)))),
            ("so it keeps its takeoff value", sp.Eq(sp.Symbol("E(t) - E(0)"),
                                                     sp.simplify(along - along.subs(t, 0)))),
        ],
    )


@equation(description="mechanical energy ½ m |v|² + m g y (conserved in flight)",
          derive=_derive_flight_energy, vectors=("x", "v"))
def flight_energy(m: ArrayLike, x: ArrayLike, v: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Mechanical energy :math:`E = \tfrac12 m |v|^2 + m g y`, constant along a ballistic path.

    Parameters
    ----------
    m : array_like, shape (...)
        Mass, kg, > 0.
    x : array_like, shape (..., dim)
        CoM position, m; dim is 2 or 3, y (index 1) up.
    v : array_like, shape (..., dim)
        CoM velocity, m/s.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Energy, J.

    Examples
    --------
    >>> float(flight_energy(70.0, [0.0, 1.0], [1.8, 2.4], g=10.0))   # 315 J + 700 J
    1015.0
    """
    m = ck.positive("m", m, "kg")
    x = ck.vector("x", x, "m")
    v = ck.vector("v", v, "m/s")
    ck.same_dim(x=x, v=v)
    g = ck.positive("g", g, "m/s^2")
    return 0.5 * m * np.sum(v * v, axis=-1) + m * g * x[..., 1]


def _derive_momentum(dim: int) -> Derived:
    import sympy as sp

    from ._symbols import col, m, vec

    t, g, x0, v0, vel, pos = _path(dim)
    v = vec("v", dim)
    ground = [i for i in range(dim) if i != 1]
    p = col(m * v[i] for i in ground)
    along = p.subs(dict(zip(v, vel, strict=True)))
    P = sp.Symbol("p_h")
    return Derived(
        lhs=P,
        expr=p,
        symbols={"m": m, "v": v},
        steps=[
            ("Horizontal momentum: the components other than y", sp.Eq(P, p, evaluate=False)),
            ("Along the ballistic path gravity has no horizontal part",
             sp.Eq(sp.Symbol("p_h(t)"), along, evaluate=False)),
            ("so its rate of change is zero", sp.Eq(sp.Derivative(P, t), sp.diff(along, t),
                                                    evaluate=False)),
        ],
    )


@equation(description="horizontal momentum m (v_x[, v_z]) (conserved in flight)",
          derive=_derive_momentum, vectors=("v",), vector_output=True)
def horizontal_momentum(m: ArrayLike, v: ArrayLike) -> np.ndarray:
    r"""Horizontal momentum :math:`p_h = m\,(v_x[, v_z])`, constant along a ballistic path.

    Parameters
    ----------
    m : array_like, shape (...)
        Mass, kg, > 0.
    v : array_like, shape (..., dim)
        Velocity, m/s; dim is 2 or 3, y (index 1) up.

    Returns
    -------
    ndarray, shape (..., dim - 1)
        Momentum, kg m/s: (p_x,) in 2D, (p_x, p_z) in 3D.

    Examples
    --------
    >>> horizontal_momentum(70.0, [1.8, 2.4, -0.5])
    array([126., -35.])
    """
    m = ck.positive("m", m, "kg")
    v = ck.vector("v", v, "m/s")
    ground = [i for i in range(v.shape[-1]) if i != 1]
    return m[..., None] * v[..., ground]
