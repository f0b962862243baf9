"""Path estimation: the ballistic flight, the takeoff velocity for an air time, the windup
acceleration, and the air time that needs the least takeoff speed.

Points and vectors carry their components on the last axis: (x, y) in 2D, (x, y, z) in 3D,
y up; gravity is (0, -g) / (0, -g, 0).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = [
    "ballistic_position",
    "ballistic_velocity",
    "takeoff_velocity",
    "windup_acceleration",
    "min_speed_air_time",
    "min_takeoff_speed",
]


def _ballistic(dim: int):
    """Symbols and the integrated ballistic motion x(t), v(t) with the steps."""
    import sympy as sp

    from ._symbols import col, g, gravity, vec

    t, u = sp.symbols("t u", real=True)
    x0, v0 = vec("x0", dim), vec("v0", dim)
    a = gravity(dim)
    vel = col(v0) + sp.integrate(a, (u, 0, t))
    pos = col(x0) + sp.integrate(vel.subs(t, u), (u, 0, t))
    xs, vs, as_ = sp.Symbol("x"), sp.Symbol("v"), sp.Symbol("a")
    steps = [
        ("In the air the only force is gravity: constant acceleration (y up)",
         sp.Eq(as_, a, evaluate=False)),
        ("Integrating once from the takeoff velocity v0", sp.Eq(vs, vel, evaluate=False)),
        ("Integrating again from the takeoff point x0: x = x0 + v0 t + ½ a t²",
         sp.Eq(xs, pos, evaluate=False)),
    ]
    return {"t": t, "x0": x0, "v0": v0, "g": g, "a": a, "vel": vel, "pos": pos, "steps": steps}


def _derive_ballistic_position(dim: int) -> Derived:
    import sympy as sp

    b = _ballistic(dim)
    return Derived(lhs=sp.Symbol("x"), expr=b["pos"],
                   symbols={"x0": b["x0"], "v0": b["v0"], "t": b["t"], "g": b["g"]},
                   steps=b["steps"])


def _derive_ballistic_velocity(dim: int) -> Derived:
    import sympy as sp

    b = _ballistic(dim)
    return Derived(lhs=sp.Symbol("v"), expr=b["vel"],
                   symbols={"v0": b["v0"], "t": b["t"], "g": b["g"]}, steps=b["steps"][:2])


def _points(**named) -> tuple[list[np.ndarray], int]:
    arrays = [ck.vector(n, v, "m") for n, v in named.items()]
    dim = ck.same_dim(**dict(zip(named, arrays, strict=True)))
    return arrays, dim


@equation(description="ballistic position x0 + v0 t + ½ a t² under gravity",
          derive=_derive_ballistic_position, vectors=("x0", "v0"), vector_output=True)
def ballistic_position(x0: ArrayLike, v0: ArrayLike, t: ArrayLike, g: ArrayLike = 9.81
                       ) -> np.ndarray:
    r"""Ballistic position :math:`x(t) = x_0 + v_0 t + \tfrac12 a t^2`, a = (0, -g[, 0]).

    Parameters
    ----------
    x0 : array_like, shape (..., dim)
        Takeoff point, m; dim is 2 (x, y) or 3 (x, y, z).
    v0 : array_like, shape (..., dim)
        Takeoff velocity, m/s.
    t : array_like, shape (...)
        Time since takeoff, s.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (..., dim)
        Position at time t.

    Examples
    --------
    >>> ballistic_position([0.0, 1.0], [2.0, 3.0], 0.5, g=10.0)
    array([1.  , 1.25])
    """
    x0 = ck.vector("x0", x0, "m")
    v0 = ck.vector("v0", v0, "m/s")
    dim = ck.same_dim(x0=x0, v0=v0)
    t = ck.finite("t", t, "s")[..., None]
    a = ck.gravity_vector(ck.positive("g", g, "m/s^2"), dim)
    return x0 + v0 * t + 0.5 * a * t**2


@equation(description="ballistic velocity v0 + a t under gravity",
          derive=_derive_ballistic_velocity, vectors=("v0",), vector_output=True)
def ballistic_velocity(v0: ArrayLike, t: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Ballistic velocity :math:`v(t) = v_0 + a t`, a = (0, -g[, 0]).

    Parameters
    ----------
    v0 : array_like, shape (..., dim)
        Takeoff velocity, m/s; dim is 2 or 3.
    t : array_like, shape (...)
        Time since takeoff, s.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (..., dim)
        Velocity at time t.

    Examples
    --------
    >>> ballistic_velocity([2.0, 3.0, 0.0], 0.5, g=10.0)
    array([ 2., -2.,  0.])
    """
    v0 = ck.vector("v0", v0, "m/s")
    t = ck.finite("t", t, "s")[..., None]
    a = ck.gravity_vector(ck.positive("g", g, "m/s^2"), v0.shape[-1])
    return v0 + a * t


# --------------------------------------------------------------------------------------------
def _takeoff(dim: int):
    import sympy as sp

    from ._symbols import col, g, gravity, vec

    t = sp.Symbol("t_air", positive=True)
    x0, x, v0 = vec("x0", dim), vec("x", dim), vec("v0", dim)
    a = gravity(dim)
    kin = [sp.Eq(x[i], x0[i] + v0[i] * t + a[i] * t**2 / 2) for i in range(dim)]
    sol = sp.solve(kin, v0, dict=True)[0]
    expr = col(sp.collect(sp.expand(sol[c]), t) for c in v0)
    xs = sp.Symbol("x")
    steps = [
        ("Ballistic flight over the air time (a = gravity)",
         sp.Eq(xs, sp.Symbol("x_0") + sp.Symbol("v_0") * t
               + sp.Symbol("a") * t**2 / 2, evaluate=False)),
        ("Component by component", sp.Eq(col(x), col(e.rhs for e in kin), evaluate=False)),
        ("Solved for the takeoff velocity: v0 = (x - x0)/t_air - a t_air/2",
         sp.Eq(sp.Symbol("v_0"), expr, evaluate=False)),
    ]
    return {"t": t, "x0": x0, "x": x, "v0": v0, "g": g, "expr": expr, "steps": steps}


def _derive_takeoff_velocity(dim: int) -> Derived:
    import sympy as sp

    d = _takeoff(dim)
    return Derived(lhs=sp.Symbol("v_0"), expr=d["expr"],
                   symbols={"x0": d["x0"], "x": d["x"], "t_air": d["t"], "g": d["g"]},
                   steps=d["steps"])


@equation(description="takeoff velocity (x - x0)/t_air - a t_air/2 to land on x after t_air",
          derive=_derive_takeoff_velocity, vectors=("x0", "x"), vector_output=True)
def takeoff_velocity(x0: ArrayLike, x: ArrayLike, t_air: ArrayLike, g: ArrayLike = 9.81
                     ) -> np.ndarray:
    r"""Takeoff velocity :math:`v_0 = (x - x_0)/t_{air} - a\,t_{air}/2`, a = (0, -g[, 0]).

    Solved from the kinematic equation :math:`x = x_0 + v_0 t + \tfrac12 a t^2`.

    Parameters
    ----------
    x0 : array_like, shape (..., dim)
        Takeoff point, m; dim is 2 (x, y) or 3 (x, y, z), y up.
    x : array_like, shape (..., dim)
        Landing point, m.
    t_air : array_like, shape (...)
        Air time, s, > 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (..., dim)
        Takeoff velocity, m/s.

    Examples
    --------
    >>> takeoff_velocity([0.0, 0.0], [1.2, 0.0], 0.5, g=10.0)
    array([2.4, 2.5])
    """
    x0 = ck.vector("x0", x0, "m")
    x = ck.vector("x", x, "m")
    dim = ck.same_dim(x0=x0, x=x)
    t = ck.positive("t_air", t_air, "s")[..., None]
    a = ck.gravity_vector(ck.positive("g", g, "m/s^2"), dim)
    return (x - x0) / t - 0.5 * a * t


def _derive_windup_acceleration(dim: int) -> Derived:
    import sympy as sp

    from ._symbols import col, vec

    tw = sp.Symbol("t_windup", positive=True)
    v0, vi, a = vec("v0", dim), vec("v_initial", dim), vec("a", dim)
    eqs = [sp.Eq(v0[i], vi[i] + a[i] * tw) for i in range(dim)]
    sol = sp.solve(eqs, a, dict=True)[0]
    expr = col(sol[c] for c in a)
    A, V0, VI = sp.symbols("a v_0 v_initial")
    return Derived(
        lhs=A,
        expr=expr,
        symbols={"v0": v0, "v_initial": vi, "t_windup": tw},
        steps=[
            ("Constant acceleration over the windup takes the CoM from v_initial to v0",
             sp.Eq(V0, VI + A * tw)),
            ("Solved for the acceleration", sp.Eq(A, (V0 - VI) / tw)),
            ("Component by component", sp.Eq(A, expr, evaluate=False)),
            ("From rest (v_initial = 0): a = v0 / t_windup",
             sp.Eq(A, expr.subs(dict.fromkeys(vi, 0)), evaluate=False)),
        ],
    )


@equation(description="windup acceleration (v0 - v_initial) / t_windup",
          derive=_derive_windup_acceleration, vectors=("v0", "v_initial"), vector_output=True)
def windup_acceleration(v0: ArrayLike, v_initial: ArrayLike | None, t_windup: ArrayLike
                        ) -> np.ndarray:
    r"""Windup acceleration :math:`a = (v_0 - v_{initial}) / t_{windup}` (v0 / t_windup from rest).

    Parameters
    ----------
    v0 : array_like, shape (..., dim)
        Takeoff velocity to reach, m/s; dim is 2 or 3.
    v_initial : array_like, shape (..., dim), or None
        Velocity at the start of the windup, m/s; None means at rest.
    t_windup : array_like, shape (...)
        Windup time, s, > 0.

    Returns
    -------
    ndarray, shape (..., dim)
        Constant acceleration, m/s².

    Examples
    --------
    >>> windup_acceleration([2.4, 2.5], None, 0.5)
    array([4.8, 5. ])
    >>> windup_acceleration([2.4, 2.5], [0.4, 0.0], 0.5)
    array([4., 5.])
    """
    v0 = ck.vector("v0", v0, "m/s")
    if v_initial is None:
        vi = np.zeros(v0.shape[-1])
    else:
        vi = ck.vector("v_initial", v_initial, "m/s")
        ck.same_dim(v0=v0, v_initial=vi)
    t = ck.positive("t_windup", t_windup, "s")[..., None]
    return (v0 - vi) / t


# --------------------------------------------------------------------------------------------
def _least_speed(dim: int):
    """The least-speed derivation: |v0(t)|², its stationary point and the speed there."""
    import sympy as sp

    from ._symbols import col, g, gravity, vec

    t = sp.Symbol("t", positive=True)
    D = sp.Symbol(r"\left|\Delta\right|", positive=True)
    delta = vec("Delta", dim)
    x0, x = vec("x0", dim), vec("x", dim)
    a = gravity(dim)
    v0 = col(delta) / t - a * t / 2
    speed2 = sp.expand(v0.dot(v0))
    sumsq = sum(c**2 for c in delta)
    dspeed = sp.diff(speed2, t)
    roots = sp.solve(sp.Eq(dspeed, 0), t)
    sample = {**{c: 1 for c in delta}, g: 10}
    t_star = [s for s in roots if complex(s.subs(sample)).imag == 0 and s.subs(sample) > 0]
    if len(t_star) != 1:
        raise RuntimeError(f"expected one positive stationary air time, got {t_star}")
    t_star = t_star[0]
    second = sp.simplify(sp.diff(speed2, t, 2).subs(t, t_star))
    at_star = sp.simplify(speed2.subs(t, t_star))
    # name |Δ| = sqrt(ΣΔ²) to read the result
    others = sum(c**2 for c in delta if c is not delta[0])
    in_norm = sp.simplify(at_star.subs(delta[0] ** 2, D**2 - others))
    t_norm = sp.simplify(t_star.subs(delta[0] ** 2, D**2 - others))
    to_points = {delta[i]: x[i] - x0[i] for i in range(dim)}
    V2 = sp.Symbol(r"\left|v_0\right|^{2}")
    steps = [
        ("The takeoff velocity for air time t, with Δ = x - x0", sp.Eq(sp.Symbol("v_0"), v0,
                                                                      evaluate=False)),
        ("Its squared speed", sp.Eq(V2, speed2)),
        ("Stationary where the derivative vanishes", sp.Eq(sp.Derivative(V2, t), dspeed)),
        ("Solving d|v0|²/dt = 0 for t > 0", sp.Eq(sp.Symbol("t^*"), t_star)),
        ("In terms of |Δ|", sp.Eq(sp.Symbol("t^*"), t_norm)),
        ("A minimum: the second derivative there is positive",
         sp.Eq(sp.Derivative(V2, (t, 2)), second)),
        ("The least squared speed", sp.Eq(V2, in_norm)),
    ]
    return {"t": t, "x0": x0, "x": x, "g": g, "delta": delta, "D": D, "sumsq": sumsq,
            "speed2": speed2, "t_star": t_star, "at_star": at_star, "in_norm": in_norm,
            "to_points": to_points, "steps": steps}


def _derive_min_speed_air_time(dim: int) -> Derived:
    import sympy as sp

    d = _least_speed(dim)
    # the readable form sqrt(2 |Δ| / g), checked equal to sympy's root of d|v0|²/dt = 0
    readable = sp.sqrt(2 * sp.sqrt(d["sumsq"]) / d["g"])
    if sp.simplify(readable**4 - d["t_star"] ** 4) != 0:
        raise RuntimeError("the least-speed air time does not simplify to sqrt(2|Δ|/g)")
    return Derived(lhs=sp.Symbol("t^*"), expr=readable.subs(d["to_points"]),
                   symbols={"x0": d["x0"], "x": d["x"], "g": d["g"]}, steps=d["steps"][:6])


def _derive_min_takeoff_speed(dim: int) -> Derived:
    import sympy as sp

    d = _least_speed(dim)
    speed = sp.sqrt(d["in_norm"])
    expr = speed.subs(d["D"], sp.sqrt(d["sumsq"])).subs(d["to_points"])
    steps = [*d["steps"], ("so the least takeoff speed", sp.Eq(sp.Symbol("v_min"), speed))]
    return Derived(lhs=sp.Symbol("v_min"), expr=expr,
                   symbols={"x0": d["x0"], "x": d["x"], "g": d["g"]}, steps=steps)


def _delta_norm(x0: ArrayLike, x: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    x0 = ck.vector("x0", x0, "m")
    x = ck.vector("x", x, "m")
    ck.same_dim(x0=x0, x=x)
    delta = x - x0
    return delta, np.linalg.norm(delta, axis=-1)


@equation(description="the air time t* = sqrt(2|Δ|/g) that needs the least takeoff speed",
          derive=_derive_min_speed_air_time, vectors=("x0", "x"))
def min_speed_air_time(x0: ArrayLike, x: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Least-speed air time :math:`t^* = \sqrt{2|\Delta|/g}`, Δ = x - x0.

    From :math:`d|v_0|^2/dt = 0` with :math:`v_0(t) = \Delta/t - a t/2`. It is 0 when
    x = x0 (no jump needed), which :func:`takeoff_velocity` then refuses.

    Parameters
    ----------
    x0 : array_like, shape (..., dim)
        Takeoff point, m; dim is 2 or 3, y up.
    x : array_like, shape (..., dim)
        Landing point, m.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Air time, s.

    Examples
    --------
    >>> float(min_speed_air_time([0.0, 0.0], [1.25, 0.0], g=10.0))
    0.5
    """
    _, norm = _delta_norm(x0, x)
    g = ck.positive("g", g, "m/s^2")
    return np.sqrt(2.0 * norm / g)


@equation(description="least takeoff speed sqrt(g(|Δ| + Δy)) to land on x",
          derive=_derive_min_takeoff_speed, vectors=("x0", "x"))
def min_takeoff_speed(x0: ArrayLike, x: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Least takeoff speed :math:`v_{min} = \sqrt{g(|\Delta| + \Delta_y)}`, at air time t*.

    Parameters
    ----------
    x0 : array_like, shape (..., dim)
        Takeoff point, m; dim is 2 or 3, y up.
    x : array_like, shape (..., dim)
        Landing point, m.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Speed, m/s.

    Examples
    --------
    >>> float(min_takeoff_speed([0.0, 0.0], [1.0, 0.0], g=9.0))   # flat: sqrt(g d)
    3.0

    For a target below (Δy < 0), ``|Δ| + Δy`` cancels: a drop straight down by 0.75 m with
    1e-7 m to the side leaves 1e-14 of two numbers near 0.75, and the float sum keeps three
    digits of it. The same quantity as ``h² / (|Δ| − Δy)``, with ``h`` the horizontal distance, has
    no cancellation, so the function uses that form below:

    >>> v = float(min_takeoff_speed([0.0, 0.0], [1e-7, -0.75], g=10.0))
    >>> round(float(v / np.sqrt(10.0 * 1e-14 / 1.5)), 12)   # h²/(|Δ| − Δy) = 1e-14/1.5
    1.0
    """
    delta, norm = _delta_norm(x0, x)
    g = ck.positive("g", g, "m/s^2")
    dy = delta[..., 1]
    h2 = np.sum(np.delete(delta, 1, axis=-1) ** 2, axis=-1)
    below = dy < 0
    rise = np.where(below, h2 / np.where(below, norm - dy, 1.0), norm + dy)
    return np.sqrt(g * np.maximum(rise, 0.0))
