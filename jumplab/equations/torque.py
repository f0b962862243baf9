"""Torque of a muscle about its centre joint: the moment arm, the seed's τ = rF and the true
torque τ = -∂E/∂θ.

Sign convention: a torque is positive in the direction of increasing flexion θ (bending).
A compressed muscle (Δ > 0) pushes the joint back toward straight, so its torque is negative;
its magnitude is k Δ r sin(θ/2) (true) or r k Δ (seed). θ = 0 when the limb is straight,
positive as it bends.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation
from .muscle import _angle

__all__ = ["moment_arm", "seed_torque", "muscle_torque"]


def _derive_moment_arm() -> Derived:
    import sympy as sp

    from ._symbols import r, theta

    d = sp.Symbol("d")
    half_apex = (sp.pi - theta) / 2
    s = 2 * r * sp.cos(theta / 2)
    altitude = r * sp.cos(half_apex)
    return Derived(
        lhs=d,
        expr=sp.simplify(altitude),
        symbols={"r": r, "theta": theta},
        steps=[
            ("The chord's moment arm about b is the isosceles triangle's altitude from b; "
             "it bisects the apex angle π - θ",
             sp.Eq(d, r * sp.cos(sp.UnevaluatedExpr(half_apex)), evaluate=False)),
            ("cos(π/2 - θ/2) = sin(θ/2)", sp.Eq(d, sp.simplify(altitude))),
            ("Check by virtual work: the chord shortens at the rate d as θ grows",
             sp.Eq(-sp.Derivative(sp.Symbol("s"), theta), -sp.diff(s, theta), evaluate=False)),
            ("It vanishes for a straight limb", sp.Eq(sp.Subs(d, theta, 0), altitude.subs(theta, 0),
                                                       evaluate=False)),
        ],
    )


@equation(description="moment arm r sin(θ/2) of a muscle chord about its centre joint",
          derive=_derive_moment_arm)
def moment_arm(r: ArrayLike, theta: ArrayLike) -> np.ndarray:
    r"""Moment arm of the muscle chord about the centre joint, :math:`d = r \sin(\theta/2)`.

    Parameters
    ----------
    r : array_like, shape (...)
        Anchor distance from the centre joint, m, > 0.
    theta : array_like, shape (...)
        Flexion angle, rad, in [-π, π]; 0 when the limb is straight, positive as it bends.

    Returns
    -------
    ndarray, shape (...)
        Moment arm, m; 0 at full extension, r when folded flat.

    Examples
    --------
    >>> moment_arm(0.2, [0.0, np.pi])
    array([0. , 0.2])
    """
    r = ck.positive("r", r, "m")
    theta = _angle(theta)
    return r * np.sin(theta / 2.0)


def _derive_seed_torque() -> Derived:
    import sympy as sp

    from ._symbols import F, r

    phi = sp.Symbol("phi")
    tau = sp.Symbol("tau")
    general = r * F * sp.sin(phi)
    return Derived(
        lhs=tau,
        expr=general.subs(phi, sp.pi / 2),
        symbols={"r": r, "F": F},
        steps=[
            ("Torque of a force F applied at distance r along the limb, at angle φ to it",
             sp.Eq(tau, general)),
            ("The seed takes the force perpendicular to the limb, φ = π/2",
             sp.Eq(tau, general.subs(phi, sp.pi / 2))),
        ],
    )


@equation(description="the seed's muscle torque τ = r F", derive=_derive_seed_torque)
def seed_torque(r: ArrayLike, F: ArrayLike) -> np.ndarray:
    r"""The seed's torque :math:`\tau = r F` (force taken perpendicular to the limb).

    It overstates the true torque by 1/sin(θ/2); see :func:`muscle_torque`.

    Parameters
    ----------
    r : array_like, shape (...)
        Anchor distance, m, > 0.
    F : array_like, shape (...)
        Muscle force, N (Hooke's -k Δ: negative when compressed).

    Returns
    -------
    ndarray, shape (...)
        Torque, N m, positive toward flexion.

    Examples
    --------
    >>> float(seed_torque(0.2, -50.0))    # F = -k Δ = -1000 N/m * 0.05 m
    -10.0
    """
    r = ck.positive("r", r, "m")
    F = ck.finite("F", F, "N")
    return r * F


def _derive_muscle_torque() -> Derived:
    import sympy as sp

    from ._symbols import k, r, s_rest, theta

    tau, E, delta, d, F = sp.symbols("tau E Delta d F")
    s = 2 * r * sp.cos(theta / 2)
    comp = s_rest - s
    energy = k * comp**2 / 2
    torque = sp.factor(-sp.diff(energy, theta))
    via_arm = (-k * comp) * (r * sp.sin(theta / 2))
    ratio = sp.simplify((r * (-k * comp)) / via_arm)
    return Derived(
        lhs=tau,
        expr=torque,
        symbols={"k": k, "r": r, "theta": theta, "s_rest": s_rest},
        steps=[
            ("Elastic energy of the muscle as a function of the joint angle, "
             "with Δ = s_rest - 2 r cos(θ/2)",
             sp.Eq(E, energy)),
            ("The generalised torque about the joint is minus its gradient",
             sp.Eq(tau, -sp.Derivative(E, theta), evaluate=False)),
            ("Differentiating", sp.Eq(tau, torque)),
            ("which is the Hooke force F = -kΔ times the moment arm d = r sin(θ/2)",
             sp.Eq(tau, sp.Mul(F, d, evaluate=False), evaluate=False)),
            ("Check: τ - F d", sp.Eq(sp.Symbol(r"\tau - F d"), sp.simplify(torque - via_arm))),
            ("The seed's τ = r F over the true torque",
             sp.Eq(sp.Symbol(r"\tau_{seed} / \tau"), ratio)),
            ("The true torque dies as the leg straightens", sp.Eq(sp.Subs(tau, theta, 0),
                                                              torque.subs(theta, 0),
                                                              evaluate=False)),
        ],
    )


@equation(description="true muscle torque -k Δ r sin(θ/2) = -∂E/∂θ",
          derive=_derive_muscle_torque)
def muscle_torque(k: ArrayLike, r: ArrayLike, theta: ArrayLike, s_rest: ArrayLike) -> np.ndarray:
    r"""True muscle torque :math:`\tau = -\partial E/\partial\theta = -k\Delta\,r\sin(\theta/2)`.

    With :math:`E = \tfrac12 k \Delta^2` and :math:`\Delta = s_{rest} - 2r\cos(\theta/2)`.
    Positive toward flexion, so a compressed muscle gives a negative (extending) torque of
    magnitude :math:`k\Delta\, r \sin(\theta/2)`.

    Parameters
    ----------
    k : array_like, shape (...)
        Stiffness, N/m, >= 0.
    r : array_like, shape (...)
        Anchor distance, m, > 0.
    theta : array_like, shape (...)
        Flexion angle, rad, in [-π, π]; 0 when the limb is straight, positive as it bends.
    s_rest : array_like, shape (...)
        Rest length, m, > 0 (2r for the straight limb).

    Returns
    -------
    ndarray, shape (...)
        Torque, N m.

    Examples
    --------
    >>> round(float(muscle_torque(1000.0, 0.2, np.pi / 2, 0.4)), 4)   # Δ = 0.117 m, d = 0.141 m
    -16.5685
    """
    k = ck.nonnegative("k", k, "N/m")
    r = ck.positive("r", r, "m")
    theta = _angle(theta)
    s_rest = ck.positive("s_rest", s_rest, "m")
    half = theta / 2.0
    return -k * (s_rest - 2.0 * r * np.cos(half)) * r * np.sin(half)
