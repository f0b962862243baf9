"""From torque to motion: the seed's impulse -> momentum -> acceleration chain, the moment of
inertia of a limb and its angular acceleration."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = [
    "angular_impulse",
    "tangential_momentum",
    "linear_acceleration",
    "moment_of_inertia",
    "angular_acceleration",
]


def _derive_impulse() -> Derived:
    import sympy as sp

    from ._symbols import dt, tau

    L, t = sp.symbols("L t")
    integral = sp.Integral(tau, (t, 0, dt))
    return Derived(
        lhs=L,
        expr=integral.doit(),
        symbols={"tau": tau, "dt": dt},
        steps=[
            ("Torque is the rate of change of angular momentum",
             sp.Eq(tau, sp.Derivative(sp.Function("L")(t), t), evaluate=False)),
            ("Over a step Δt with constant torque the angular impulse is",
             sp.Eq(L, integral, evaluate=False)),
            ("so", sp.Eq(L, integral.doit())),
        ],
    )


@equation(description="angular impulse L = τ Δt of a constant torque over a time step",
          derive=_derive_impulse)
def angular_impulse(tau: ArrayLike, dt: ArrayLike) -> np.ndarray:
    r"""Angular impulse (change of angular momentum) :math:`L = \tau\,\Delta t`.

    Parameters
    ----------
    tau : array_like, shape (...)
        Torque, N m.
    dt : array_like, shape (...)
        Time step, s, > 0.

    Returns
    -------
    ndarray, shape (...)
        Angular impulse, N m s.

    Examples
    --------
    >>> float(angular_impulse(10.0, 0.02))
    0.2
    """
    tau = ck.finite("tau", tau, "N m")
    dt = ck.positive("dt", dt, "s")
    return tau * dt


def _derive_tangential_momentum() -> Derived:
    import sympy as sp

    from ._symbols import r

    L, p = sp.symbols("L p", real=True)
    return Derived(
        lhs=p,
        expr=sp.solve(sp.Eq(L, r * p), p)[0],
        symbols={"L": L, "r": r},
        steps=[
            ("Angular momentum of a point at distance r moving tangentially (p ⟂ r)",
             sp.Eq(L, r * p)),
            ("Solved for the tangential linear momentum",
             sp.Eq(p, sp.solve(sp.Eq(L, r * p), p)[0])),
        ],
    )


@equation(description="tangential linear momentum p = L / r from angular momentum",
          derive=_derive_tangential_momentum)
def tangential_momentum(L: ArrayLike, r: ArrayLike) -> np.ndarray:
    r"""Tangential linear momentum :math:`|p| = L / r` (direction tangent to the limb's circle).

    Parameters
    ----------
    L : array_like, shape (...)
        Angular momentum (or impulse), N m s.
    r : array_like, shape (...)
        Distance from the joint, m, > 0.

    Returns
    -------
    ndarray, shape (...)
        Linear momentum, kg m/s.

    Examples
    --------
    >>> float(tangential_momentum(0.2, 0.4))
    0.5
    """
    L = ck.finite("L", L, "N m s")
    r = ck.positive("r", r, "m")
    return L / r


def _derive_linear_acceleration() -> Derived:
    import sympy as sp

    from ._symbols import dt, m

    a, dp = sp.symbols("a Delta_p", real=True)
    t = sp.Symbol("t")
    p = sp.Function("p")(t)
    return Derived(
        lhs=a,
        expr=sp.solve(sp.Eq(m * a, dp / dt), a)[0],
        symbols={"m": m, "dp": dp, "dt": dt},
        steps=[
            ("Newton's second law: force is the rate of change of momentum, F = m a",
             sp.Eq(m * a, sp.Derivative(p, t), evaluate=False)),
            ("Over a step Δt the momentum changes by Δp", sp.Eq(m * a, dp / dt)),
            ("so the seed's a = (1/m) dp/dt", sp.Eq(a, sp.solve(sp.Eq(m * a, dp / dt), a)[0])),
        ],
    )


@equation(description="linear acceleration a = Δp / (m Δt) from a change of momentum",
          derive=_derive_linear_acceleration)
def linear_acceleration(m: ArrayLike, dp: ArrayLike, dt: ArrayLike) -> np.ndarray:
    r"""Linear acceleration :math:`a = \frac{1}{m}\frac{\Delta p}{\Delta t}`.

    Elementwise: for momentum vectors ``dp`` of shape (..., dim) pass ``m[..., None]``.

    Parameters
    ----------
    m : array_like, shape (...)
        Mass, kg, > 0.
    dp : array_like, shape (...)
        Change of momentum over the step, kg m/s.
    dt : array_like, shape (...)
        Time step, s, > 0.

    Returns
    -------
    ndarray, shape (...)
        Acceleration, m/s².

    Examples
    --------
    >>> float(linear_acceleration(70.0, 14.0, 0.1))
    2.0
    """
    m = ck.positive("m", m, "kg")
    dp = ck.finite("dp", dp, "kg m/s")
    dt = ck.positive("dt", dt, "s")
    return dp / (m * dt)


def _derive_inertia() -> Derived:
    import sympy as sp

    from ._symbols import m, r

    I_, omega = sp.symbols("I omega")
    ke_point = m * (r * omega) ** 2 / 2
    return Derived(
        lhs=I_,
        expr=sp.solve(sp.Eq(ke_point, I_ * omega**2 / 2), I_)[0],
        symbols={"m": m, "r": r},
        steps=[
            ("A limb's mass m taken at its length r moves at speed r ω when it turns at ω",
             sp.Eq(sp.Symbol("E_k"), ke_point)),
            ("Matching the rotational kinetic energy ½ I ω²",
             sp.Eq(ke_point, I_ * omega**2 / 2)),
            ("gives the moment of inertia", sp.Eq(I_, sp.solve(sp.Eq(ke_point, I_ * omega**2 / 2),
                                                               I_)[0])),
        ],
    )


@equation(description="moment of inertia I = m r² of a limb (mass at its length)",
          derive=_derive_inertia)
def moment_of_inertia(m: ArrayLike, r: ArrayLike) -> np.ndarray:
    r"""Moment of inertia of a limb as the seed takes it, :math:`I = m r^2`.

    Parameters
    ----------
    m : array_like, shape (...)
        Mass of the limb, kg, > 0.
    r : array_like, shape (...)
        Length of the limb, m, >= 0.

    Returns
    -------
    ndarray, shape (...)
        Moment of inertia, kg m².

    Examples
    --------
    >>> float(moment_of_inertia(3.0, 0.5))
    0.75
    """
    m = ck.positive("m", m, "kg")
    r = ck.nonnegative("r", r, "m")
    return m * r**2


def _derive_angular_acceleration() -> Derived:
    import sympy as sp

    from ._symbols import m, r, tau

    a, I_ = sp.symbols("a_theta I")
    inertia = _derive_inertia().expr
    return Derived(
        lhs=a,
        expr=sp.solve(sp.Eq(tau, inertia * a), a)[0],
        symbols={"tau": tau, "m": m, "r": r},
        steps=[
            ("Torque is the rate of change of angular momentum, τ = dL/dt = I dω/dt",
             sp.Eq(tau, I_ * a)),
            ("with the limb's moment of inertia I = m r²", sp.Eq(tau, inertia * a)),
            ("so", sp.Eq(a, sp.solve(sp.Eq(tau, inertia * a), a)[0])),
        ],
    )


@equation(description="angular acceleration a_θ = τ / (m r²) of a limb",
          derive=_derive_angular_acceleration)
def angular_acceleration(tau: ArrayLike, m: ArrayLike, r: ArrayLike) -> np.ndarray:
    r"""Angular acceleration of a limb, :math:`a_\theta = \tau / (m r^2)` (τ = I a_θ, I = m r²).

    Parameters
    ----------
    tau : array_like, shape (...)
        Torque, N m.
    m : array_like, shape (...)
        Mass of the limb, kg, > 0.
    r : array_like, shape (...)
        Length of the limb, m, > 0.

    Returns
    -------
    ndarray, shape (...)
        Angular acceleration, rad/s², same sign as τ.

    Examples
    --------
    >>> float(angular_acceleration(6.0, 3.0, 0.5))
    8.0
    """
    tau = ck.finite("tau", tau, "N m")
    m = ck.positive("m", m, "kg")
    r = ck.positive("r", r, "m")
    return tau / (m * r**2)
