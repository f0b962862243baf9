"""Muscles as linear springs across a joint, batched over poses.

A :class:`Muscle` spans three joints a-b-c: it crosses the centre joint b and is anchored on
the two limbs at distances ``r1`` (toward a) and ``r2`` (toward c) from b. Its angle θ is the
flexion of b measured from the muscle's *straight* configuration (a, b, c on one line):
``θ = theta0 + q`` where ``q`` is the rig's flexion angle of b (0 for the straight, standing
limb, positive as it bends). ``theta0`` lets a joint whose standing pose is not straight (the
ankle) have its own zero.

Equations (design notes, section 3; the hand-written numpy forms of ``jumplab.equations``):

- length, law of cosines: ``s² = r1² + r2² + 2 r1 r2 cos θ`` which for equal anchors is
  ``s = 2 r cos(θ/2)`` (finite at θ = 0, unlike the seed's ``r sin(π-θ)/sin(θ/2)``);
- compression ``Δ = s_rest - s(θ)``, positive as the joint bends past ``theta0``;
- force ``F = k Δ`` (N, positive when the spring is compressed and pushes the joint straight);
- energy ``E = ½ k Δ²``;
- true moment arm ``d = r1 r2 sin θ / s`` (``r sin(θ/2)`` for equal anchors), torque
  ``τ = -∂E/∂θ = -k Δ d``; the seed's torque ``τ = -r F`` with ``r = (r1 + r2)/2``.

Torques are *generalised forces on the flexion angle*: negative values push the joint back
toward straight (extension). A straight-line spring that pushes is the seed's model; a real
extensor pulls over the patella.

>>> m = Muscle("knee", ("hip", "knee", "ankle"), r1=0.1, k=1000.0)
>>> float(m.rest_length)           # straight limb: r1 + r2
0.2
>>> float(spring_length(0.1, 0.1, np.pi / 2)), float(2 * 0.1 * np.cos(np.pi / 4))
(0.1414..., 0.1414...)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal, NamedTuple

import numpy as np

from .equations.muscle import general_length_kernel
from .errors import JumpLabError

if TYPE_CHECKING:  # pragma: no cover
    from .skeleton import Rig

__all__ = [
    "Muscle",
    "MuscleTable",
    "spring_length",
    "moment_arm",
    "muscle_angles",
    "lengths",
    "compressions",
    "forces",
    "torques",
    "joint_torques",
    "energies",
    "total_energy",
]


@dataclass(frozen=True)
class Muscle:
    """One linear-spring muscle crossing joint ``b`` of the chain ``a-b-c``.

    Parameters
    ----------
    name : str
        Unique name, e.g. ``"knee_l"``.
    joints : tuple of 3 str
        ``(a, b, c)``: the joint before, the joint crossed, the joint after.
    dof : int
        Which degree of freedom of ``b`` the muscle acts on (index within ``b``'s dofs;
        0 is flexion).
    r1, r2 : float
        Anchor distances from ``b`` toward ``a`` and toward ``c``, metres. ``r2`` defaults to
        ``r1``.
    k : float
        Stiffness, N/m.
    rest_length : float or None
        Length at which the spring is relaxed, metres; default ``s(theta0)``, the length in
        the rig's standing pose.
    theta0 : float
        Muscle angle (rad) when the joint's flexion angle is 0: the angle between the limbs'
        straight line and the standing pose (0 for hip and knee, larger for the ankle).
    """

    name: str
    joints: tuple[str, str, str]
    dof: int = 0
    r1: float = 0.1
    r2: float | None = None
    k: float = 1.0e4
    rest_length: float | None = None
    theta0: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "joints", tuple(str(j) for j in self.joints))
        object.__setattr__(self, "dof", int(self.dof))
        object.__setattr__(self, "r1", float(self.r1))
        r2 = self.r1 if self.r2 is None else float(self.r2)
        object.__setattr__(self, "r2", r2)
        object.__setattr__(self, "k", float(self.k))
        object.__setattr__(self, "theta0", float(self.theta0))
        if self.rest_length is None:
            rest = float(spring_length(self.r1, r2, self.theta0))
        else:
            rest = float(self.rest_length)
        object.__setattr__(self, "rest_length", rest)

    def to_dict(self) -> dict:
        """Plain-JSON form of the muscle (see :meth:`jumplab.skeleton.Rig.to_json`)."""
        return {
            "name": self.name,
            "joints": list(self.joints),
            "dof": self.dof,
            "r1": self.r1,
            "r2": self.r2,
            "k": self.k,
            "rest_length": self.rest_length,
            "theta0": self.theta0,
        }


class MuscleTable(NamedTuple):
    """The rig's muscles as arrays, shape ``(n_muscles,)`` each, in ``rig.muscles`` order."""

    dof: np.ndarray  #: global dof index (int) of each muscle
    r1: np.ndarray
    r2: np.ndarray
    k: np.ndarray
    rest_length: np.ndarray
    theta0: np.ndarray


def spring_length(r1, r2, theta) -> np.ndarray:
    """Muscle length ``s`` by the law of cosines, ``s² = r1² + r2² + 2 r1 r2 cos θ``.

    This is :data:`jumplab.equations.spring_length_general` (evaluated as
    ``s² = (r1 - r2)² + 4 r1 r2 cos²(θ/2)``, which equals ``2 r cos(θ/2)`` for equal anchors
    and stays accurate at θ = 0 and θ = π).

    Parameters
    ----------
    r1, r2 : array_like
        Anchor distances from the crossed joint, metres (broadcast together).
    theta : array_like
        Muscle angle, rad: 0 for the straight limb, positive as it bends.

    Returns
    -------
    ndarray
        Lengths in metres, the broadcast shape of the inputs.

    >>> float(spring_length(0.1, 0.1, 0.0))
    0.2
    >>> float(spring_length(0.3, 0.4, np.pi / 2))    # right angle: 3-4-5 triangle
    0.5
    """
    return general_length_kernel(np.asarray(r1, dtype=float), np.asarray(r2, dtype=float),
                                 np.asarray(theta, dtype=float))


def moment_arm(r1, r2, theta) -> np.ndarray:
    """True moment arm of the muscle's chord about the crossed joint, ``d = r1 r2 sin θ / s``.

    For equal anchors ``d = r sin(θ/2)``: zero at full extension, so the torque dies as the
    limb straightens.

    Parameters
    ----------
    r1, r2, theta : array_like
        As in :func:`spring_length`.

    Returns
    -------
    ndarray
        Moment arms in metres, broadcast shape.

    >>> float(moment_arm(0.1, 0.1, np.pi / 3)), float(0.1 * np.sin(np.pi / 6))
    (0.05..., 0.05...)
    """
    r1 = np.asarray(r1, dtype=float)
    r2 = np.asarray(r2, dtype=float)
    theta = np.asarray(theta, dtype=float)
    half = 0.5 * theta
    s = spring_length(r1, r2, theta)
    num = 2.0 * r1 * r2 * np.sin(half) * np.cos(half)
    # s = 0 only for equal anchors folded flat (θ = π); the limit there is r sin(θ/2).
    fallback = np.broadcast_to(np.sqrt(np.abs(r1 * r2)) * np.sin(half), s.shape).copy()
    return np.divide(num, s, out=fallback, where=s > 0)


def _table(rig: Rig) -> MuscleTable:
    return rig.muscle_table


def muscle_angles(rig: Rig, angles) -> np.ndarray:
    """Muscle angle ``θ = theta0 + q`` of each muscle, rad.

    Parameters
    ----------
    rig : Rig
    angles : array_like, shape (..., n_dof)
        Joint angles in ``rig.dof_names`` order, rad (flexion positive, 0 straight).

    Returns
    -------
    ndarray, shape (..., n_muscles)

    Raises
    ------
    JumpLabError
        If ``angles`` is not ``(..., n_dof)`` for this rig or not finite.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> q = np.zeros(rig.n_dof); q[rig.dof_index("knee_l")] = 0.5
    >>> float(muscle_angles(rig, q)[[m.name for m in rig.muscles].index("knee_l")])
    0.5
    """
    t = _table(rig)
    q = np.asarray(angles, dtype=float)
    if q.ndim == 0 or q.shape[-1] != rig.n_dof:
        raise JumpLabError(f"angles must have shape (..., {rig.n_dof}) for this rig, got "
                           f"{q.shape}")
    if not np.all(np.isfinite(q)):
        raise JumpLabError("angles must be finite, got NaN or inf")
    return t.theta0 + q[..., t.dof]


def lengths(rig: Rig, angles) -> np.ndarray:
    """Length of every muscle, shape ``(..., n_muscles)``, metres.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> s = lengths(rig, np.zeros(rig.n_dof))
    >>> bool(np.allclose(s, [m.rest_length for m in rig.muscles]))
    True
    """
    t = _table(rig)
    return spring_length(t.r1, t.r2, muscle_angles(rig, angles))


def compressions(rig: Rig, angles) -> np.ndarray:
    """Compression ``Δ = s_rest - s(θ)`` of every muscle, shape ``(..., n_muscles)``, metres.

    Positive when the joint is bent past its standing angle; zero in the rest pose.
    """
    t = _table(rig)
    return t.rest_length - lengths(rig, angles)


def forces(rig: Rig, angles) -> np.ndarray:
    """Spring force ``F = k Δ`` of every muscle, shape ``(..., n_muscles)``, newtons.

    Positive when compressed (the spring pushes its anchors apart, extending the joint).
    """
    return _table(rig).k * compressions(rig, angles)


def torques(rig: Rig, angles, form: Literal["true", "seed"] = "true") -> np.ndarray:
    """Torque of every muscle on its joint's flexion angle, shape ``(..., n_muscles)``, N m.

    ``form="true"``: ``τ = -k Δ d(θ)`` with the true moment arm ``d`` (equal to
    ``-∂E/∂θ``). ``form="seed"``: the seed's ``τ = -r F`` with the constant lever
    ``r = (r1 + r2)/2``, which does not vanish as the limb straightens. Negative values
    extend the joint.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> q = np.zeros(rig.n_dof); q[rig.dof_index("knee_l")] = 1.0
    >>> tau = torques(rig, q)
    >>> bool(tau[[m.name for m in rig.muscles].index("knee_l")] < 0)
    True
    """
    t = _table(rig)
    theta = muscle_angles(rig, angles)
    delta = t.rest_length - spring_length(t.r1, t.r2, theta)
    if form == "true":
        lever = moment_arm(t.r1, t.r2, theta)
    elif form == "seed":
        lever = 0.5 * (t.r1 + t.r2)
    else:
        raise JumpLabError(f"torque form must be 'true' or 'seed', got {form!r}")
    return -t.k * delta * lever


def joint_torques(rig: Rig, angles, form: Literal["true", "seed"] = "true") -> np.ndarray:
    """Muscle torques summed onto the rig's dofs, shape ``(..., n_dof)``, N m.

    Dofs without a muscle get 0. Same sign convention as :func:`torques`.
    """
    t = _table(rig)
    tau = torques(rig, angles, form=form)
    onehot = np.zeros((len(t.dof), rig.n_dof))
    onehot[np.arange(len(t.dof)), t.dof] = 1.0
    return tau @ onehot


def energies(rig: Rig, angles) -> np.ndarray:
    """Elastic energy ``E = ½ k Δ²`` of every muscle, shape ``(..., n_muscles)``, joules."""
    t = _table(rig)
    d = compressions(rig, angles)
    return 0.5 * t.k * d * d


def total_energy(rig: Rig, angles) -> np.ndarray:
    """Total elastic energy of the rig's muscles, shape ``(...,)``, joules.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> float(total_energy(rig, np.zeros(rig.n_dof)))
    0.0
    """
    return energies(rig, angles).sum(axis=-1)
