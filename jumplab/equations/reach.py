"""What a takeoff speed can reach: the safety parabola, the flat and vertical limits and their
inverses, and planning a jump by its apex height (the seed's future work).

Distances are relative to the takeoff point: dx horizontal (the horizontal distance in 3D),
dy up.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = [
    "reach_height",
    "max_flat_distance",
    "max_vertical_height",
    "speed_for_flat_distance",
    "speed_for_vertical_height",
    "apex_vertical_speed",
    "apex_air_time",
    "apex_takeoff_velocity",
]


def _envelope():
    import sympy as sp

    from ._symbols import g, v

    dx, dy = sp.symbols("Delta_x Delta_y", real=True)
    least = sp.Eq(v**2, g * (sp.sqrt(dx**2 + dy**2) + dy))
    sols = sp.solve(least, dy)
    if len(sols) != 1:
        raise RuntimeError(f"expected one boundary height, got {sols}")
    boundary = sp.expand(sols[0])
    steps = [
        ("The least takeoff speed to reach Δ = (Δx, Δy) is v² = g(|Δ| + Δy); "
         "on the boundary of the reachable region it equals the available speed v",
         least),
        ("Solved for Δy: the safety parabola", sp.Eq(sp.Symbol("Delta_y,max"), boundary)),
    ]
    return {"dx": dx, "dy": dy, "v": v, "g": g, "boundary": boundary, "steps": steps}


def _derive_reach_height() -> Derived:
    import sympy as sp

    e = _envelope()
    return Derived(lhs=sp.Symbol("Delta_y,max"), expr=e["boundary"],
                   symbols={"dx": e["dx"], "v": e["v"], "g": e["g"]}, steps=e["steps"])


@equation(description="safety parabola: the highest Δy reachable at horizontal distance Δx",
          derive=_derive_reach_height)
def reach_height(dx: ArrayLike, v: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Reach envelope :math:`\Delta y_{max} = v^2/(2g) - g\,\Delta x^2/(2 v^2)`.

    A character whose takeoff speed is at most v reaches exactly the points on or under this
    parabola.

    Parameters
    ----------
    dx : array_like, shape (...)
        Horizontal distance from the takeoff point, m.
    v : array_like, shape (...)
        Available takeoff speed, m/s, > 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Highest reachable height relative to takeoff, m.

    Examples
    --------
    >>> reach_height([0.0, 1.0], 3.0, g=9.0)    # v²/2g, and 0 at the flat range v²/g
    array([0.5, 0. ])
    """
    dx = ck.finite("dx", dx, "m")
    v = ck.positive("v", v, "m/s")
    g = ck.positive("g", g, "m/s^2")
    return v**2 / (2.0 * g) - g * dx**2 / (2.0 * v**2)


def _derive_flat() -> Derived:
    import sympy as sp

    e = _envelope()
    d = sp.Symbol("d", positive=True)
    roots = sp.solve(sp.Eq(e["boundary"].subs(e["dx"], d), 0), d)
    return Derived(
        lhs=sp.Symbol("d_max"), expr=roots[0], symbols={"v": e["v"], "g": e["g"]},
        steps=[*e["steps"],
               ("A flat jump lands where the parabola crosses Δy = 0",
                sp.Eq(e["boundary"].subs(e["dx"], d), 0)),
               ("so", sp.Eq(sp.Symbol("d_max"), roots[0]))],
    )


@equation(description="longest flat jump v²/g for takeoff speed v", derive=_derive_flat)
def max_flat_distance(v: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Longest flat jump :math:`d_{max} = v^2 / g` (the 45° takeoff).

    Parameters
    ----------
    v : array_like, shape (...)
        Takeoff speed, m/s, >= 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Distance, m.

    Examples
    --------
    >>> float(max_flat_distance(3.0, g=9.0))
    1.0
    """
    v = ck.nonnegative("v", v, "m/s")
    g = ck.positive("g", g, "m/s^2")
    return v**2 / g


def _derive_vertical() -> Derived:
    import sympy as sp

    e = _envelope()
    h = e["boundary"].subs(e["dx"], 0)
    return Derived(
        lhs=sp.Symbol("h_max"), expr=h, symbols={"v": e["v"], "g": e["g"]},
        steps=[*e["steps"], ("A vertical jump: the parabola at Δx = 0",
                             sp.Eq(sp.Symbol("h_max"), h))],
    )


@equation(description="highest vertical jump v²/(2g) for takeoff speed v",
          derive=_derive_vertical)
def max_vertical_height(v: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Highest vertical jump :math:`h_{max} = v^2 / (2g)`.

    Parameters
    ----------
    v : array_like, shape (...)
        Takeoff speed, m/s, >= 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Rise of the CoM, m.

    Examples
    --------
    >>> float(max_vertical_height(3.0, g=9.0))
    0.5
    """
    v = ck.nonnegative("v", v, "m/s")
    g = ck.positive("g", g, "m/s^2")
    return v**2 / (2.0 * g)


def _derive_inverse(forward: Derived, quantity: str, lhs: str, text: str) -> Derived:
    import sympy as sp

    from ._symbols import g, v

    q = sp.Symbol(quantity, nonnegative=True)
    sols = [s for s in sp.solve(sp.Eq(forward.expr, q), v) if s.subs({q: 1, g: 10}) > 0]
    return Derived(
        lhs=sp.Symbol(lhs), expr=sols[0], symbols={quantity: q, "g": g},
        steps=[(text, sp.Eq(q, forward.expr)),
               ("Solved for the speed", sp.Eq(sp.Symbol(lhs), sols[0]))],
    )


def _derive_speed_flat() -> Derived:
    return _derive_inverse(_derive_flat(), "d", "v", "The longest flat jump for speed v")


def _derive_speed_vertical() -> Derived:
    return _derive_inverse(_derive_vertical(), "h", "v", "The highest vertical jump for speed v")


@equation(description="takeoff speed sqrt(g d) whose longest flat jump is d",
          derive=_derive_speed_flat)
def speed_for_flat_distance(d: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Takeoff speed for a longest flat jump d, :math:`v = \sqrt{g d}`.

    Parameters
    ----------
    d : array_like, shape (...)
        Flat jump distance, m, >= 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Speed, m/s.

    Examples
    --------
    >>> speed_for_flat_distance([1.0, 1.5]).round(2)     # the seed's long-jump range
    array([3.13, 3.84])
    """
    d = ck.nonnegative("d", d, "m")
    g = ck.positive("g", g, "m/s^2")
    return np.sqrt(g * d)


@equation(description="takeoff speed sqrt(2 g h) whose highest vertical jump is h",
          derive=_derive_speed_vertical)
def speed_for_vertical_height(h: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Takeoff speed for a vertical jump of height h, :math:`v = \sqrt{2 g h}`.

    Parameters
    ----------
    h : array_like, shape (...)
        CoM rise, m, >= 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Speed, m/s.

    Examples
    --------
    >>> speed_for_vertical_height([0.5, 0.75]).round(2)  # the seed's vertical range
    array([3.13, 3.84])
    """
    h = ck.nonnegative("h", h, "m")
    g = ck.positive("g", g, "m/s^2")
    return np.sqrt(2.0 * g * h)


# --------------------------------------------------------------------------------------------
def _apex():
    import sympy as sp

    from ._symbols import g

    H = sp.Symbol("H", positive=True)
    dy = sp.Symbol("Delta_y", real=True)
    t = sp.Symbol("t", positive=True)
    vy, v0y = sp.Symbol("v_y"), sp.Symbol("v_0y", positive=True)
    t_apex = sp.solve(sp.Eq(v0y - g * t, 0), t)[0]
    height = sp.simplify(v0y * t_apex - g * t_apex**2 / 2)
    v0y_sol = [s for s in sp.solve(sp.Eq(height, H), v0y) if s.is_positive is not False][0]
    roots = sp.solve(sp.Eq(dy, v0y_sol * t - g * t**2 / 2), t)
    sample = {H: 2, dy: 1, g: 10}
    later = max(roots, key=lambda r: float(r.subs(sample)))
    steps = [
        ("Vertical motion after takeoff", sp.Eq(vy, v0y - g * t)),
        ("The apex is where v_y = 0", sp.Eq(sp.Symbol("t_apex"), t_apex)),
        ("Its height above takeoff", sp.Eq(H, height)),
        ("Solved for the vertical takeoff speed", sp.Eq(v0y, v0y_sol)),
        ("Landing at height Δy: Δy = v0y t - ½ g t²",
         sp.Eq(dy, v0y_sol * t - g * t**2 / 2)),
        ("Its two roots (rising through Δy, and falling onto it)",
         sp.Eq(sp.Symbol("t"), sp.FiniteSet(*roots), evaluate=False)),
        ("The landing is the later root, real only for H ≥ Δy",
         sp.Eq(sp.Symbol("t_air"), later)),
    ]
    return {"H": H, "dy": dy, "g": g, "v0y": v0y_sol, "t_air": later, "steps": steps}


def _derive_apex_speed() -> Derived:
    import sympy as sp

    a = _apex()
    return Derived(lhs=sp.Symbol("v_0y"), expr=a["v0y"], symbols={"H": a["H"], "g": a["g"]},
                   steps=a["steps"][:4])


def _derive_apex_time() -> Derived:
    import sympy as sp

    a = _apex()
    return Derived(lhs=sp.Symbol("t_air"), expr=a["t_air"],
                   symbols={"H": a["H"], "dy": a["dy"], "g": a["g"]}, steps=a["steps"])


def _check_apex(H: ArrayLike, dy: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    from ..errors import JumpLabError

    H = ck.positive("apex height H", H, "m")
    dy = ck.finite("dy", dy, "m")
    H, dy = np.broadcast_arrays(H, dy)
    bad = H < dy
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0]) if bad.ndim else ()
        raise JumpLabError(
            f"apex height H = {float(H[idx]):.6g} m is below the landing height "
            f"dy = {float(dy[idx]):.6g} m: the apex must be at least as high as the landing"
        )
    return H, dy


@equation(description="vertical takeoff speed sqrt(2 g H) for an apex H above takeoff",
          derive=_derive_apex_speed)
def apex_vertical_speed(H: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Vertical takeoff speed for apex height H, :math:`v_{0y} = \sqrt{2 g H}`.

    Parameters
    ----------
    H : array_like, shape (...)
        Apex height above the takeoff point, m, > 0.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Vertical speed, m/s.

    Examples
    --------
    >>> float(apex_vertical_speed(0.45, g=10.0))
    3.0
    """
    H = ck.positive("apex height H", H, "m")
    g = ck.positive("g", g, "m/s^2")
    return np.sqrt(2.0 * g * H)


@equation(description="air time (later root of Δy = v0y t - ½ g t²) for apex height H",
          derive=_derive_apex_time)
def apex_air_time(H: ArrayLike, dy: ArrayLike, g: ArrayLike = 9.81) -> np.ndarray:
    r"""Air time for apex height H landing at height Δy, the later root of the flight:
    :math:`t_{air} = \left(\sqrt{2 g H} + \sqrt{2 g (H - \Delta y)}\right) / g`.

    Parameters
    ----------
    H : array_like, shape (...)
        Apex height above the takeoff point, m, > 0 and >= dy.
    dy : array_like, shape (...)
        Landing height relative to takeoff, m.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (...)
        Air time, s.

    Examples
    --------
    >>> float(apex_air_time(0.45, 0.0, g=10.0))    # up 0.3 s, down 0.3 s
    0.6
    >>> apex_air_time(0.2, 0.5)
    Traceback (most recent call last):
    ...
    jumplab.errors.JumpLabError: apex height H = 0.2 m is below the landing height dy = 0.5 m: ...
    """
    H, dy = _check_apex(H, dy)
    g = ck.positive("g", g, "m/s^2")
    return (np.sqrt(2.0 * g * H) + np.sqrt(2.0 * g * (H - dy))) / g


def _derive_apex_velocity(dim: int) -> Derived:
    import sympy as sp

    from ._symbols import col, vec

    a = _apex()
    H, g = a["H"], a["g"]
    x0, x = vec("x0", dim), vec("x", dim)
    t_air = a["t_air"].subs(a["dy"], x[1] - x0[1])
    comps = [(x[i] - x0[i]) / t_air if i != 1 else a["v0y"] for i in range(dim)]
    T = sp.Symbol("t_air")
    return Derived(
        lhs=sp.Symbol("v_0"), expr=col(comps), symbols={"x0": x0, "x": x, "H": H, "g": g},
        steps=[*a["steps"],
               ("Horizontally the speed is constant: v0x = Δx / t_air",
                sp.Eq(sp.Symbol("v_0"), col((x[i] - x0[i]) / T if i != 1 else a["v0y"]
                                            for i in range(dim)), evaluate=False))],
    )


@equation(description="takeoff velocity that lands on x with its apex H above takeoff",
          derive=_derive_apex_velocity, vectors=("x0", "x"), vector_output=True)
def apex_takeoff_velocity(x0: ArrayLike, x: ArrayLike, H: ArrayLike, g: ArrayLike = 9.81
                          ) -> np.ndarray:
    r"""Takeoff velocity for an apex height: :math:`v_{0y} = \sqrt{2gH}`, horizontal
    components :math:`\Delta_{x,z} / t_{air}` with t_air from :func:`apex_air_time`.

    Parameters
    ----------
    x0 : array_like, shape (..., dim)
        Takeoff point, m; dim is 2 or 3, y up.
    x : array_like, shape (..., dim)
        Landing point, m.
    H : array_like, shape (...)
        Apex height above the takeoff point, m, > 0 and >= the landing height x_y - x0_y.
    g : array_like, shape (...)
        Gravitational acceleration, m/s², > 0.

    Returns
    -------
    ndarray, shape (..., dim)
        Takeoff velocity, m/s.

    Examples
    --------
    >>> apex_takeoff_velocity([0.0, 0.0], [1.2, 0.0], 0.45, g=10.0)
    array([2., 3.])
    """
    x0 = ck.vector("x0", x0, "m")
    x = ck.vector("x", x, "m")
    ck.same_dim(x0=x0, x=x)
    delta = x - x0
    H, dy = _check_apex(H, delta[..., 1])
    g = ck.positive("g", g, "m/s^2")
    vy = np.sqrt(2.0 * g * H)
    t_air = (vy + np.sqrt(2.0 * g * (H - dy))) / g
    v0 = delta / t_air[..., None]
    v0[..., 1] = vy
    return v0
