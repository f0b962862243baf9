"""The muscle as a linear spring: Hooke's force, the spring length and the compression.

A muscle spans joints a-b-c: it crosses the centre joint b and is anchored on the two limbs at
distances r1, r2 from b. The anchors and b form a triangle whose angle at b is π - θ, with the
hinge's flexion angle θ = 0 when the limb is straight and positive as it bends.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = [
    "hooke_force",
    "seed_spring_length",
    "spring_length",
    "spring_length_general",
    "rest_length",
    "compression",
]

_PI_TEXT = ("-pi", "pi")


def _angle(theta: ArrayLike) -> np.ndarray:
    return ck.in_range("theta", theta, -np.pi, np.pi, "rad", *_PI_TEXT)


# --------------------------------------------------------------------------------------------
def _derive_hooke() -> Derived:
    import sympy as sp

    from ._symbols import delta, k

    E = sp.Symbol("E")
    energy = k * delta**2 / 2
    force = -sp.diff(energy, delta)
    return Derived(
        lhs=sp.Symbol("F"),
        expr=force,
        symbols={"k": k, "displacement": delta},
        steps=[
            ("A linear spring stores the potential energy", sp.Eq(E, energy)),
            ("Its force is minus the energy's gradient, F = -dE/dΔ", sp.Eq(sp.Symbol("F"), force)),
        ],
    )


@equation(description="Hooke's law: the force of a linear spring", derive=_derive_hooke)
def hooke_force(k: ArrayLike, displacement: ArrayLike) -> np.ndarray:
    r"""Spring force :math:`F = -k\,\Delta` (Hooke's law, the seed's F = -k s).

    Parameters
    ----------
    k : array_like, shape (...)
        Stiffness, N/m, >= 0.
    displacement : array_like, shape (...)
        Displacement from rest Δ, m (the compression, positive when shortened).

    Returns
    -------
    ndarray, shape (...)
        Force along the spring, N; negative (pushing back) for a positive displacement.

    Examples
    --------
    >>> float(hooke_force(1000.0, 0.05))
    -50.0
    """
    k = ck.nonnegative("k", k, "N/m")
    d = ck.finite("displacement", displacement, "m")
    return -k * d


# --------------------------------------------------------------------------------------------
def _law_of_sines_steps():
    import sympy as sp

    from ._symbols import r, s, theta

    beta = sp.Symbol("beta")
    apex = sp.pi - theta
    base = sp.solve(sp.Eq(apex + 2 * beta, sp.pi), beta)[0]
    seed = r * sp.sin(sp.pi - theta, evaluate=False) / sp.sin(base)
    simplified = sp.simplify(seed)
    steps = [
        ("The anchors and joint b form an isosceles triangle with legs r and apex angle π - θ",
         sp.Eq(sp.Symbol("alpha"), apex)),
        ("The base angles β follow from the angle sum α + 2β = π",
         sp.Eq(beta, base)),
        ("Law of sines: the side s opposite α over sin α equals a leg r over sin β",
         sp.Eq(s / sp.sin(sp.pi - theta, evaluate=False), r / sp.sin(base), evaluate=False)),
        ("Solved for s: the seed's formula", sp.Eq(s, seed, evaluate=False)),
        ("At θ = 0 (a straight limb) the seed's form is 0/0, which sympy calls nan",
         sp.Eq(sp.Subs(seed, theta, 0), seed.subs(theta, 0), evaluate=False)),
        ("sin(π - θ) = sin θ = 2 sin(θ/2) cos(θ/2) cancels sin(θ/2): sympy simplifies it to",
         sp.Eq(s, simplified)),
        ("finite everywhere; its limit at θ = 0 is the straight chord",
         sp.Eq(sp.Symbol("s(0)"), sp.limit(seed, theta, 0))),
    ]
    return seed, simplified, steps


def _derive_seed_length() -> Derived:
    import sympy as sp

    from ._symbols import r, theta

    seed, _, steps = _law_of_sines_steps()
    return Derived(lhs=sp.Symbol("s"), expr=seed.doit(), symbols={"r": r, "theta": theta},
                   steps=steps)


@equation(
    description="the seed's spring length r sin(π-θ)/sin(θ/2) (law of sines), 0/0 at θ = 0",
    derive=_derive_seed_length,
)
def seed_spring_length(r: ArrayLike, theta: ArrayLike) -> np.ndarray:
    r"""The seed's spring length :math:`s = r\sin(\pi-\theta)/\sin(\theta/2)`.

    Law of sines in the isosceles triangle (legs r, apex angle π - θ). The symbolic form
    (:attr:`expr`) is 0/0 at θ = 0; this numeric call evaluates the identical
    :math:`2 r \cos(\theta/2)`, so it is finite everywhere and gives the limit 2r at θ = 0.

    Parameters
    ----------
    r : array_like, shape (...)
        Anchor distance from the centre joint, m, > 0.
    theta : array_like, shape (...)
        Flexion angle, rad, in [-π, π]; 0 when the limb is straight, positive as it bends.

    Returns
    -------
    ndarray, shape (...)
        Spring length, m.

    Examples
    --------
    >>> float(seed_spring_length(0.2, 0.0))    # the 0/0 point: the limit 2r
    0.4
    >>> float(seed_spring_length(0.2, np.pi / 2))
    0.28284271247461906
    """
    r = ck.positive("r", r, "m")
    theta = _angle(theta)
    return 2.0 * r * np.cos(theta / 2.0)


def _derive_spring_length() -> Derived:
    import sympy as sp

    from ._symbols import r, theta

    _, simplified, steps = _law_of_sines_steps()
    return Derived(lhs=sp.Symbol("s"), expr=simplified, symbols={"r": r, "theta": theta},
                   steps=steps)


@equation(description="spring length 2 r cos(θ/2) of a muscle with equal anchors r",
          derive=_derive_spring_length)
def spring_length(r: ArrayLike, theta: ArrayLike) -> np.ndarray:
    r"""Spring length :math:`s = 2 r \cos(\theta/2)` (the seed's law-of-sines form simplified).

    Parameters
    ----------
    r : array_like, shape (...)
        Anchor distance from the centre joint, m, > 0.
    theta : array_like, shape (...)
        Flexion angle, rad, in [-π, π]; 0 when the limb is straight, positive as it bends.

    Returns
    -------
    ndarray, shape (...)
        Spring length, m; 2r for a straight limb, 0 when folded flat (θ = π).

    Examples
    --------
    >>> spring_length(0.2, [0.0, np.pi / 3, np.pi])
    array([4.00000000e-01, 3.46410162e-01, 2.44929360e-17])
    """
    r = ck.positive("r", r, "m")
    theta = _angle(theta)
    return 2.0 * r * np.cos(theta / 2.0)


# --------------------------------------------------------------------------------------------
def _derive_general_length() -> Derived:
    import sympy as sp

    from ._symbols import r, r1, r2, s, theta

    angle_b = sp.pi - theta
    s2 = r1**2 + r2**2 - 2 * r1 * r2 * sp.cos(angle_b)
    general = sp.sqrt(s2)
    equal = sp.sqrt(s2.subs({r1: r, r2: r}).subs(sp.cos(theta), 2 * sp.cos(theta / 2) ** 2 - 1))
    equal = sp.simplify(equal)
    refined = sp.refine(equal, sp.Q.nonnegative(sp.cos(theta / 2)))
    return Derived(
        lhs=s,
        expr=general,
        symbols={"r1": r1, "r2": r2, "theta": theta},
        steps=[
            ("Law of cosines in the triangle a'-b-c' with sides r1, r2 and angle π - θ at b",
             sp.Eq(s**2, r1**2 + r2**2 - 2 * r1 * r2 * sp.cos(sp.pi - theta, evaluate=False),
                   evaluate=False)),
            ("cos(π - θ) = -cos θ", sp.Eq(s**2, s2)),
            ("The spring length", sp.Eq(s, general)),
            ("Equal anchors r1 = r2 = r, with cos θ = 2cos²(θ/2) - 1", sp.Eq(s, equal)),
            ("For 0 ≤ θ ≤ π, cos(θ/2) ≥ 0, which recovers the isosceles result",
             sp.Eq(s, refined)),
        ],
    )


@equation(description="spring length for unequal anchors r1, r2 (law of cosines)",
          derive=_derive_general_length)
def spring_length_general(r1: ArrayLike, r2: ArrayLike, theta: ArrayLike) -> np.ndarray:
    r"""Spring length :math:`s = \sqrt{r_1^2 + r_2^2 + 2 r_1 r_2 \cos\theta}` (law of cosines).

    Parameters
    ----------
    r1, r2 : array_like, shape (...)
        Anchor distances from the centre joint on the two limbs, m, > 0.
    theta : array_like, shape (...)
        Flexion angle, rad, in [-π, π]; 0 when the limb is straight, positive as it bends.

    Returns
    -------
    ndarray, shape (...)
        Spring length, m; r1 + r2 for a straight limb.

    Examples
    --------
    >>> float(spring_length_general(0.3, 0.4, np.pi / 2))   # a right angle at b: 3-4-5
    0.5
    """
    r1 = ck.positive("r1", r1, "m")
    r2 = ck.positive("r2", r2, "m")
    theta = _angle(theta)
    return general_length_kernel(r1, r2, theta)


def general_length_kernel(r1: np.ndarray, r2: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """The numpy kernel of :func:`spring_length_general`, without argument checks, for hot
    paths that pass validated float arrays (:mod:`jumplab.muscles`).

    The law of cosines s² = r1² + r2² + 2 r1 r2 cos θ, written as
    (r1 - r2)² + 4 r1 r2 cos²(θ/2): no cancellation near θ = π.

    >>> float(general_length_kernel(np.float64(0.3), np.float64(0.4), np.pi / 2))
    0.5
    """
    c = np.cos(0.5 * theta)
    return np.sqrt((r1 - r2) ** 2 + 4.0 * r1 * r2 * c * c)


# --------------------------------------------------------------------------------------------
def _derive_rest_length() -> Derived:
    import sympy as sp

    from ._symbols import r1, r2, theta

    general = _derive_general_length().expr
    at_zero = general.subs(theta, 0)
    square = sp.factor(at_zero.args[0])
    return Derived(
        lhs=sp.Symbol("s_rest"),
        expr=sp.sqrt(square),
        symbols={"r1": r1, "r2": r2},
        steps=[
            ("The rest length is the spring length of the straight limb, θ = 0",
             sp.Eq(sp.Symbol("s_rest"), sp.Subs(general, theta, 0), evaluate=False)),
            ("cos 0 = 1 makes a perfect square", sp.Eq(sp.Symbol("s_rest"), at_zero)),
            ("a perfect square under the root, and r1, r2 > 0",
             sp.Eq(sp.Symbol("s_rest"), sp.sqrt(sp.UnevaluatedExpr(square)), evaluate=False)),
            ("so the rest length is the sum of the anchor distances",
             sp.Eq(sp.Symbol("s_rest"), sp.sqrt(square))),
        ],
    )


@equation(description="rest length of a muscle: its length at full extension, r1 + r2",
          derive=_derive_rest_length)
def rest_length(r1: ArrayLike, r2: ArrayLike) -> np.ndarray:
    r"""Rest length :math:`s_{rest} = s(\theta = 0) = r_1 + r_2` (2r for equal anchors).

    Parameters
    ----------
    r1, r2 : array_like, shape (...)
        Anchor distances, m, > 0.

    Returns
    -------
    ndarray, shape (...)
        The straight limb's spring length, m.

    Examples
    --------
    >>> float(rest_length(0.2, 0.2))
    0.4
    """
    r1 = ck.positive("r1", r1, "m")
    r2 = ck.positive("r2", r2, "m")
    return r1 + r2


# --------------------------------------------------------------------------------------------
def _derive_compression() -> Derived:
    import sympy as sp

    from ._symbols import delta, s, s_rest, theta

    length = _derive_spring_length().expr
    rest = length.subs(theta, 0)
    return Derived(
        lhs=delta,
        expr=s_rest - s,
        symbols={"s_rest": s_rest, "s": s},
        steps=[
            ("The compression is the shortening from the rest length", sp.Eq(delta, s_rest - s)),
            ("With equal anchors the rest length is the straight chord",
             sp.Eq(s_rest, rest)),
            ("so the compression grows from 0 as the joint bends",
             sp.Eq(delta, sp.factor(rest - length))),
        ],
    )


@equation(description="compression Δ = s_rest - s of a muscle from its rest length",
          derive=_derive_compression)
def compression(s_rest: ArrayLike, s: ArrayLike) -> np.ndarray:
    r"""Compression :math:`\Delta = s_{rest} - s` (>= 0 as the joint bends from straight).

    Parameters
    ----------
    s_rest : array_like, shape (...)
        Rest length, m, > 0.
    s : array_like, shape (...)
        Current spring length, m, >= 0.

    Returns
    -------
    ndarray, shape (...)
        Compression, m (negative if the spring is stretched beyond its rest length).

    Examples
    --------
    >>> round(float(compression(0.4, spring_length(0.2, np.pi / 3))), 6)
    0.05359
    """
    s_rest = ck.positive("s_rest", s_rest, "m")
    s = ck.nonnegative("s", s, "m")
    return s_rest - s
