"""Whole-body linear and angular momentum of a rig from a pose and its velocities, batched.

Newton-Euler's ingredients: each limb's world centre of mass ``c_i``, its velocity ``v_i``,
its world rotation ``R_i`` and angular velocity ``ω_i``; from them the body's momenta

    p = Σ m_i v_i = M v                                   (linear, kg m/s)
    L = Σ m_i (c_i − c) × (v_i − v) + R_i I_i R_iᵀ ω_i    (angular about the CoM c, kg m²/s)

with ``I_i`` the limb's inertia about its own CoM in its joint's frame
(:attr:`jumplab.skeleton.Rig.inertias`; 2D a scalar about z, 3D a 3x3 tensor). In 2D the
angular momentum is its z component, a scalar (counter-clockwise positive, seen with x
forward and y up). A rig with zero inertias is a set of point masses: the formulas hold, the
second term vanishes.

The velocities are **exact**: the tree is differentiated analytically (every joint's world
angular velocity is its parent's plus its own hinge rates about their world axes; every
point fixed to a limb moves as ``v_joint + ω × (x − x_joint)``). Both momenta are linear in
the velocities ``(angle_rates, root_velocity, root rate)``, so the root rate that gives a
wanted angular momentum is one linear solve (:func:`root_rate_for_momentum`, the "falling
cat": in flight L is constant and the legs' swing turns the trunk).

Pose and velocity arrays share a leading batch shape ``...`` (any, broadcast):

- ``angles (..., n_dof)`` rad (a hinge's flexion angle is 0 when the limb is straight,
  positive as it bends), ``angle_rates (..., n_dof)`` rad/s;
- ``root_position (..., dim)`` m, ``root_velocity (..., dim)`` m/s;
- ``root_rotation`` 2D ``(...,)`` angle about +z, 3D ``(..., 3)`` rotation vector; its rate
  ``root_rotation_rate`` (2D rad/s; 3D the time derivative of the rotation vector) **or**
  ``root_angular_velocity`` (the world angular velocity ω; in 2D the same number).

>>> import numpy as np, jumplab as jl
>>> rig = jl.humanoid_2d()
>>> q, rp, rr = rig.rest_pose()
>>> m = momentum(rig, q, rp, rr, root_velocity=[1.0, 0.0])
>>> bool(np.allclose(m.linear, [rig.mass, 0.0])), float(m.angular)   # p = M v, L = 0
(True, 0.0)
>>> m = momentum(rig, q, rp, rr, root_rotation_rate=2.0)
>>> bool(np.isclose(m.angular, 2.0 * locked_inertia(rig, q, rp, rr)))  # rigid: L = I ω
True
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ..errors import JumpLabError
from ..skeleton import rotvec_to_matrix

__all__ = [
    "SegmentKinematics",
    "Momentum",
    "MotionVelocities",
    "segment_kinematics",
    "momentum",
    "linear_momentum",
    "angular_momentum",
    "locked_inertia",
    "motion_velocities",
    "motion_momentum",
    "motion_midpoint_momentum",
    "root_rate_for_momentum",
    "angular_velocity_from_rotvec_rate",
    "rotvec_rate_from_angular_velocity",
]


class SegmentKinematics(NamedTuple):
    """Every limb's CoM, rotation and their velocities for a batch of poses.

    Attributes
    ----------
    coms : ndarray, shape (..., n_joints, dim)
        World centre of mass of each limb (``rig.names`` order), m.
    com_velocities : ndarray, shape (..., n_joints, dim)
        Their velocities, m/s.
    rotations : ndarray, shape (..., n_joints, dim, dim)
        World rotation of each joint's frame.
    angular_velocities : ndarray, shape (..., n_joints) in 2D, (..., n_joints, 3) in 3D
        World angular velocity of each limb, rad/s (2D: about +z).
    positions : ndarray, shape (..., n_joints, dim)
        World position of each joint, m.
    velocities : ndarray, shape (..., n_joints, dim)
        Their velocities, m/s.
    """

    coms: np.ndarray
    com_velocities: np.ndarray
    rotations: np.ndarray
    angular_velocities: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray


class Momentum(NamedTuple):
    """Whole-body momenta of a batch of poses.

    Attributes
    ----------
    com : ndarray, shape (..., dim)
        Centre of mass, m.
    com_velocity : ndarray, shape (..., dim)
        Its velocity ``p / M``, m/s.
    linear : ndarray, shape (..., dim)
        Linear momentum ``p = Σ m_i v_i``, kg m/s.
    angular : ndarray, shape (...,) in 2D (z component), (..., 3) in 3D
        Angular momentum about the CoM, kg m²/s.
    """

    com: np.ndarray
    com_velocity: np.ndarray
    linear: np.ndarray
    angular: np.ndarray


class MotionVelocities(NamedTuple):
    """A motion's velocities by central differences of its frames (second-order one-sided
    differences at the first and last frame).

    Attributes
    ----------
    angle_rates : ndarray, shape (n, n_dof)
        rad/s.
    root_velocity : ndarray, shape (n, dim)
        m/s.
    root_angular_velocity : ndarray, shape (n,) in 2D, (n, 3) in 3D
        World angular velocity of the root, rad/s (3D: from the relative rotations of
        neighbouring frames, so a rotation vector wrapping at π does no harm).
    """

    angle_rates: np.ndarray
    root_velocity: np.ndarray
    root_angular_velocity: np.ndarray


# ---------------------------------------------------------------------- rotation vectors


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b over the last axis (length 3), broadcast; faster than np.cross on small arrays."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], -1)


def angular_velocity_from_rotvec_rate(rotvec, rotvec_rate) -> np.ndarray:
    """World angular velocity ω of ``R = exp([r])`` from the rotation vector's rate ṙ.

    ``ω = J(r) ṙ`` with the left Jacobian ``J = I + (1 − cos θ)/θ² K + (θ − sin θ)/θ³ K²``,
    ``K = [r]×``, ``θ = |r|`` (series near θ = 0), so that ``Ṙ Rᵀ = [ω]×``.

    Parameters
    ----------
    rotvec, rotvec_rate : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3), rad/s

    >>> angular_velocity_from_rotvec_rate([0.0, 0.0, 1.0], [0.0, 0.0, 2.0]).tolist()
    [0.0, 0.0, 2.0]
    """
    r = np.asarray(rotvec, dtype=float)
    rd = np.asarray(rotvec_rate, dtype=float)
    th2 = np.sum(r * r, -1)
    th = np.sqrt(th2)
    small = th < 1e-4
    safe = np.where(small, 1.0, th)
    a = np.where(small, 0.5 - th2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    b = np.where(small, 1.0 / 6.0 - th2 / 120.0, (safe - np.sin(safe)) / safe**3)
    kr = _cross(r, rd)
    return rd + a[..., None] * kr + b[..., None] * _cross(r, kr)


def rotvec_rate_from_angular_velocity(rotvec, angular_velocity) -> np.ndarray:
    """The rotation vector's rate ṙ that gives world angular velocity ω (inverse of
    :func:`angular_velocity_from_rotvec_rate`): ``ṙ = ω − ½ K ω + c K² ω`` with
    ``c = 1/θ² − (1 + cos θ) / (2 θ sin θ)`` (series near θ = 0; singular at θ = π, where a
    rotation vector has no smooth rate).

    Parameters
    ----------
    rotvec, angular_velocity : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3)

    >>> r = np.array([0.3, -0.2, 0.5]); w = np.array([1.0, 2.0, -0.5])
    >>> bool(np.allclose(angular_velocity_from_rotvec_rate(r,
    ...      rotvec_rate_from_angular_velocity(r, w)), w))
    True
    """
    r = np.asarray(rotvec, dtype=float)
    w = np.asarray(angular_velocity, dtype=float)
    th2 = np.sum(r * r, -1)
    th = np.sqrt(th2)
    small = th < 1e-4
    safe = np.where(small, 1.0, th)
    c = np.where(
        small, 1.0 / 12.0 + th2 / 720.0,
        1.0 / safe**2 - (1.0 + np.cos(safe)) / (2.0 * safe * np.sin(safe)),
    )
    kw = _cross(r, w)
    return w - 0.5 * kw + c[..., None] * _cross(r, kw)


def _rotation_log(rot: np.ndarray) -> np.ndarray:
    """Rotation vectors of rotation matrices (..., 3, 3) → (..., 3)."""
    from scipy.spatial.transform import Rotation

    shape = rot.shape[:-2]
    out = Rotation.from_matrix(rot.reshape(-1, 3, 3)).as_rotvec()
    return out.reshape(shape + (3,))


# ---------------------------------------------------------------------- inputs


def _root_omega(rig: Any, batch_rr: np.ndarray, root_rotation_rate, root_angular_velocity):
    if root_rotation_rate is not None and root_angular_velocity is not None:
        raise JumpLabError(
            "give root_rotation_rate or root_angular_velocity, not both"
        )
    shape = () if rig.dim == 2 else (3,)
    if root_angular_velocity is not None:
        w = np.asarray(root_angular_velocity, dtype=float)
    elif root_rotation_rate is not None:
        w = np.asarray(root_rotation_rate, dtype=float)
        if rig.dim == 3:
            _check_shape(w, 3, "root_rotation_rate")
            w = angular_velocity_from_rotvec_rate(batch_rr, w)
    else:
        w = np.zeros(shape)
    if rig.dim == 3:
        _check_shape(w, 3, "root_angular_velocity")
    return w


def _check_shape(a: np.ndarray, width: int, name: str) -> None:
    if a.ndim == 0 or a.shape[-1] != width:
        raise JumpLabError(f"{name} must have shape (..., {width}), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise JumpLabError(f"{name} must be finite, got NaN or inf")


def _prepare(rig, angles, root_position, root_rotation, angle_rates, root_velocity,
             root_rotation_rate, root_angular_velocity):
    """Flat batch arrays: q, rp, rr, qd, vr, wr with a common batch shape."""
    rp0 = rig.root.offset if root_position is None else root_position
    q = np.asarray(np.zeros(rig.n_dof) if angles is None else angles, dtype=float)
    rp = np.asarray(rp0, dtype=float)
    rr = np.asarray(np.zeros(() if rig.dim == 2 else 3) if root_rotation is None
                    else root_rotation, dtype=float)
    qd = np.asarray(np.zeros(rig.n_dof) if angle_rates is None else angle_rates, dtype=float)
    vr = np.asarray(np.zeros(rig.dim) if root_velocity is None else root_velocity, dtype=float)
    _check_shape(qd, rig.n_dof, "angle_rates")
    _check_shape(vr, rig.dim, "root_velocity")
    batch, qf, rpf, rrf = rig._prepare(q, rp, rr)
    wr = _root_omega(rig, rr, root_rotation_rate, root_angular_velocity)
    if not np.all(np.isfinite(wr)):
        raise JumpLabError("the root's rotation rate must be finite, got NaN or inf")
    w_batch = wr.shape if rig.dim == 2 else wr.shape[:-1]
    try:
        batch = np.broadcast_shapes(batch, qd.shape[:-1], vr.shape[:-1], w_batch)
    except ValueError as exc:
        raise JumpLabError(
            f"velocity batch shapes do not broadcast with the pose: angle_rates {qd.shape}, "
            f"root_velocity {vr.shape}, root rate {wr.shape}, pose batch {batch}"
        ) from exc
    n = int(np.prod(batch, dtype=int))
    if qf.shape[0] != n:  # the velocities widen the batch: prepare the pose again
        q = np.broadcast_to(q, batch + (rig.n_dof,))
        rp = np.broadcast_to(rp, batch + (rig.dim,))
        rr = np.broadcast_to(rr, batch + (() if rig.dim == 2 else (3,)))
        _, qf, rpf, rrf = rig._prepare(q, rp, rr)
    qd = np.broadcast_to(qd, batch + (rig.n_dof,)).reshape(n, rig.n_dof)
    vr = np.broadcast_to(vr, batch + (rig.dim,)).reshape(n, rig.dim)
    wshape = () if rig.dim == 2 else (3,)
    wr = np.broadcast_to(wr, batch + wshape).reshape((n,) + wshape)
    return batch, qf, rpf, rrf, qd, vr, wr


# ---------------------------------------------------------------------- kinematics


def _kin_2d(rig, q, rp, rr, qd, vr, wr, rotations=True):
    w, rest = rig._angle_map
    phi = q @ w + rest + rr[:, None]
    omega = qd @ w + wr[:, None]
    cs, sn = np.cos(phi), np.sin(phi)
    p = np.maximum(rig.parent_index, 0)
    off = rig._offsets * rig._parent_scale[:, None]
    cp, sp, wp = cs[:, p], sn[:, p], omega[:, p]
    tx = cp * off[:, 0] - sp * off[:, 1]          # each joint's offset in world axes
    ty = sp * off[:, 0] + cp * off[:, 1]
    dtx, dty = -wp * ty, wp * tx                   # ω_parent × offset
    tx[:, 0], ty[:, 0] = rp[:, 0], rp[:, 1]
    dtx[:, 0], dty[:, 0] = vr[:, 0], vr[:, 1]
    anc = rig._ancestors
    z = np.stack([tx @ anc, ty @ anc], -1)
    dz = np.stack([dtx @ anc, dty @ anc], -1)
    com = rig._coms * rig._cum_scale[:, None]
    lx = cs * com[:, 0] - sn * com[:, 1]
    ly = sn * com[:, 0] + cs * com[:, 1]
    c = z + np.stack([lx, ly], -1)
    dc = dz + np.stack([-omega * ly, omega * lx], -1)
    rot = np.stack([np.stack([cs, -sn], -1), np.stack([sn, cs], -1)], -2) if rotations else None
    return c, dc, rot, omega, z, dz


def _kin_3d(rig, q, rp, rr, qd, vr, wr):
    b = q.shape[0]
    n = rig.n_joints
    pos = np.empty((n, b, 3))
    vel = np.empty((n, b, 3))
    rot = np.empty((n, b, 3, 3))
    om = np.empty((n, b, 3))
    rroot = rr if rr.ndim == 3 else rotvec_to_matrix(rr)   # rotation vectors or matrices
    start = rig.dof_start
    axes = rig.axes
    for i, j in enumerate(rig.joints):
        p = rig.parent_index[i]
        if p < 0:
            r, w = rroot, wr
            pos[i], vel[i] = rp, vr
        else:
            r, w = rot[p], om[p]
            arm = r @ (rig._parent_scale[i] * rig._offsets[i])
            pos[i] = pos[p] + arm
            vel[i] = vel[p] + _cross(w, arm)
        if j.rotation:
            r = r @ rotvec_to_matrix(np.array(j.rotation))
        for d in range(j.n_dof):
            g = start[i] + d
            w = w + qd[:, g, None] * (r @ axes[g])
            k1, k2 = rig._axis_k[g]
            qg = q[:, g]
            flat = r.reshape(-1, 3)
            r = (r + np.sin(qg)[:, None, None] * (flat @ k1).reshape(b, 3, 3)
                 + (1.0 - np.cos(qg))[:, None, None] * (flat @ k2).reshape(b, 3, 3))
        rot[i] = r
        om[i] = w
    local = np.einsum("nbij,nj->nbi", rot, rig._coms * rig._cum_scale[:, None])
    c = pos + local
    dc = vel + _cross(om, local)
    t = (1, 0, 2)
    return (c.transpose(t), dc.transpose(t), rot.transpose(1, 0, 2, 3), om.transpose(t),
            pos.transpose(t), vel.transpose(t))


def _flat_kinematics(rig, q, rp, rr, qd, vr, wr, rotations=False):
    """Flat-batch segment kinematics; 2D builds the rotation matrices only if asked (the
    momenta need only the angles)."""
    if rig.dim == 2:
        return _kin_2d(rig, q, rp, rr, qd, vr, wr, rotations)
    return _kin_3d(rig, q, rp, rr, qd, vr, wr)


def segment_kinematics(
    rig: Any,
    angles: Any = None,
    root_position: Any = None,
    root_rotation: Any = None,
    angle_rates: Any = None,
    root_velocity: Any = None,
    root_rotation_rate: Any = None,
    *,
    root_angular_velocity: Any = None,
) -> SegmentKinematics:
    """Each limb's world CoM, CoM velocity, rotation and angular velocity.

    Parameters
    ----------
    rig : Rig
    angles : array_like, shape (..., n_dof)
        Joint angles, rad (0 straight, positive flexion). Default: the rest pose.
    root_position : array_like, shape (..., dim)
        Pelvis position, m. Default: its rest offset.
    root_rotation : array_like, shape (...,) in 2D, (..., 3) in 3D
        Angle about +z, or rotation vector. Default: none.
    angle_rates : array_like, shape (..., n_dof), optional
        dθ/dt, rad/s (default 0).
    root_velocity : array_like, shape (..., dim), optional
        Pelvis velocity, m/s (default 0).
    root_rotation_rate : array_like, shape (...,) in 2D, (..., 3) in 3D, optional
        Time derivative of ``root_rotation`` (default 0).
    root_angular_velocity : array_like, shape (...,) in 2D, (..., 3) in 3D, optional
        The root's world angular velocity instead of ``root_rotation_rate`` (not both).

    Returns
    -------
    SegmentKinematics
        ``coms``, ``com_velocities`` ``(..., n_joints, dim)``; ``rotations``
        ``(..., n_joints, dim, dim)``; ``angular_velocities`` ``(..., n_joints)`` (2D) or
        ``(..., n_joints, 3)``; joint ``positions``, ``velocities`` ``(..., n_joints, dim)``.

    Raises
    ------
    JumpLabError
        On a wrong shape, a non-finite value or both root rates given.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> k = segment_kinematics(rig, root_velocity=[0.0, 1.0])
    >>> bool(np.allclose(k.com_velocities, [0.0, 1.0])), bool(np.allclose(
    ...     k.coms, rig.segment_coms()))
    (True, True)
    """
    batch, *flat = _prepare(rig, angles, root_position, root_rotation, angle_rates,
                            root_velocity, root_rotation_rate, root_angular_velocity)
    c, dc, rot, om, pos, vel = _flat_kinematics(rig, *flat, rotations=True)
    n, d = rig.n_joints, rig.dim
    wshape = (n,) if d == 2 else (n, 3)
    return SegmentKinematics(
        c.reshape(batch + (n, d)),
        dc.reshape(batch + (n, d)),
        rot.reshape(batch + (n, d, d)),
        om.reshape(batch + wshape),
        pos.reshape(batch + (n, d)),
        vel.reshape(batch + (n, d)),
    )


# ---------------------------------------------------------------------- momenta


def _momenta(rig, c, dc, rot, om):
    """Flat-batch momenta from segment arrays (B, n, ...)."""
    m = rig.masses
    mass = m.sum()
    com = np.einsum("bnd,n->bd", c, m) / mass
    p = np.einsum("bnd,n->bd", dc, m)
    v = p / mass
    r = c - com[:, None]
    u = dc - v[:, None]
    inertia = rig.inertias
    if rig.dim == 2:
        orbital = (r[..., 0] * u[..., 1] - r[..., 1] * u[..., 0]) @ m
        spin = om @ inertia
        return com, v, p, orbital + spin
    orbital = np.einsum("bnd,n->bd", _cross(r, u), m)
    local = np.einsum("bnji,bnj->bni", rot, om)        # Rᵀ ω
    spin = np.einsum("bnij,njk,bnk->bi", rot, inertia, local)
    return com, v, p, orbital + spin


def momentum(
    rig: Any,
    angles: Any = None,
    root_position: Any = None,
    root_rotation: Any = None,
    angle_rates: Any = None,
    root_velocity: Any = None,
    root_rotation_rate: Any = None,
    *,
    root_angular_velocity: Any = None,
) -> Momentum:
    """Whole-body CoM, its velocity, linear momentum and angular momentum about the CoM.

    ``p = Σ m_i v_i``; ``L = Σ m_i (c_i − c) × (v_i − v) + R_i I_i R_iᵀ ω_i`` (2D: the z
    component, a scalar).

    Parameters
    ----------
    rig, angles, root_position, root_rotation, angle_rates, root_velocity,
    root_rotation_rate, root_angular_velocity
        As for :func:`segment_kinematics`.

    Returns
    -------
    Momentum
        ``com``, ``com_velocity``, ``linear`` ``(..., dim)``; ``angular`` ``(...,)`` in 2D,
        ``(..., 3)`` in 3D.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_3d()
    >>> q, rp, rr = rig.rest_pose()
    >>> m = momentum(rig, q, rp, rr, root_angular_velocity=[0.0, 1.0, 0.0])
    >>> bool(np.allclose(m.angular, locked_inertia(rig, q, rp, rr) @ [0.0, 1.0, 0.0]))
    True
    """
    batch, *flat = _prepare(rig, angles, root_position, root_rotation, angle_rates,
                            root_velocity, root_rotation_rate, root_angular_velocity)
    c, dc, rot, om, _, _ = _flat_kinematics(rig, *flat)
    com, v, p, ang = _momenta(rig, c, dc, rot, om)
    d = rig.dim
    return Momentum(
        com.reshape(batch + (d,)),
        v.reshape(batch + (d,)),
        p.reshape(batch + (d,)),
        ang.reshape(batch + (() if d == 2 else (3,))),
    )


def linear_momentum(rig: Any, *args: Any, **kwargs: Any) -> np.ndarray:
    """Linear momentum ``Σ m_i v_i``, shape (..., dim), kg m/s (arguments of
    :func:`momentum`)."""
    return momentum(rig, *args, **kwargs).linear


def angular_momentum(rig: Any, *args: Any, **kwargs: Any) -> np.ndarray:
    """Angular momentum about the CoM, shape (...,) in 2D, (..., 3) in 3D, kg m²/s
    (arguments of :func:`momentum`).

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> q = np.zeros(rig.n_dof); qd = np.zeros(rig.n_dof)
    >>> qd[rig.dof_index("hip_l")] = 1.0          # swing the left leg forward
    >>> bool(angular_momentum(rig, q, None, None, qd) > 0)   # counter-clockwise
    True
    """
    return momentum(rig, *args, **kwargs).angular


def locked_inertia(rig: Any, angles: Any = None, root_position: Any = None,
                   root_rotation: Any = None) -> np.ndarray:
    """The body's inertia about its CoM with the joints locked, kg m².

    ``Σ R_i I_i R_iᵀ + m_i (|r_i|² 1 − r_i r_iᵀ)``, ``r_i = c_i − c``: 2D ``Σ I_i + m_i |r_i|²``
    (shape (...,)); 3D shape (..., 3, 3) in world axes. Turning the whole body at ω gives
    ``L = locked_inertia · ω``.

    >>> import jumplab as jl
    >>> bool(9.0 < locked_inertia(jl.humanoid_2d()) < 16.0)   # standing, about z
    True
    """
    batch, q, rp, rr = rig._prepare(angles, root_position, root_rotation)
    zeros_q = np.zeros_like(q)
    zeros_v = np.zeros_like(rp)
    w0 = np.zeros(q.shape[0]) if rig.dim == 2 else np.zeros((q.shape[0], 3))
    c, _, rot, _, _, _ = _flat_kinematics(rig, q, rp, rr, zeros_q, zeros_v, w0)
    out = _locked(rig, c, rot)
    return out.reshape(batch + (() if rig.dim == 2 else (3, 3)))


def _locked(rig, c, rot):
    m = rig.masses
    com = np.einsum("bnd,n->bd", c, m) / m.sum()
    r = c - com[:, None]
    if rig.dim == 2:
        return np.sum(r * r, -1) @ m + rig.inertias.sum()
    r2 = np.sum(r * r, -1)
    orbital = (np.einsum("bn,n->b", r2, m)[:, None, None] * np.eye(3)
               - np.einsum("bni,bnj,n->bij", r, r, m))
    spin = np.einsum("bnij,njk,bnlk->bil", rot, rig.inertias, rot)
    return orbital + spin


def root_rate_for_momentum(
    rig: Any,
    angular_momentum: Any,
    angles: Any,
    root_position: Any = None,
    root_rotation: Any = None,
    angle_rates: Any = None,
    root_velocity: Any = None,
) -> np.ndarray:
    """The root's angular velocity that gives the body a wanted angular momentum about its CoM.

    L is linear in the root's angular velocity ω: ``L = A(q) ω + B(q, q̇)`` with ``A`` the
    locked inertia (:func:`locked_inertia`) and ``B`` the momentum of the joint rates with
    the root not turning, so ``ω = (L − B) / A`` in 2D and ``ω = A⁻¹ (L − B)`` in 3D. In
    flight L is constant: integrating this ω is the "falling cat" (the legs swing, the trunk
    answers). The root's linear velocity does not change L about the CoM.

    Parameters
    ----------
    rig : Rig
    angular_momentum : array_like, shape (...,) in 2D, (..., 3) in 3D
        The wanted L about the CoM, kg m²/s (world axes).
    angles, root_position, root_rotation, angle_rates, root_velocity
        As for :func:`segment_kinematics` (``angle_rates`` default 0).

    Returns
    -------
    ndarray, shape (...,) in 2D (dφ/dt about +z), (..., 3) in 3D (world ω, rad/s; the rotation
    vector's rate is :func:`rotvec_rate_from_angular_velocity`)

    Raises
    ------
    JumpLabError
        If the locked inertia is singular (all the mass on one point, or on one line in 3D).

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> q = np.zeros(rig.n_dof); qd = np.zeros(rig.n_dof)
    >>> qd[rig.dof_index("hip_l")] = 3.0          # the leg swings forward in the air ...
    >>> w = root_rate_for_momentum(rig, 0.0, q, None, None, qd)
    >>> bool(w < 0)                               # ... and the trunk turns back
    True
    >>> abs(float(angular_momentum(rig, q, None, None, qd, root_rotation_rate=w))) < 1e-12
    True
    """
    lw = np.asarray(angular_momentum, dtype=float)
    if rig.dim == 3:
        _check_shape(lw, 3, "angular_momentum")
    elif not np.all(np.isfinite(lw)):
        raise JumpLabError("angular_momentum must be finite, got NaN or inf")
    lshape = () if rig.dim == 2 else (3,)
    q0 = np.asarray(np.zeros(rig.n_dof) if angles is None else angles, dtype=float)
    if q0.ndim == 0 or q0.shape[-1] != rig.n_dof:
        raise JumpLabError(f"angles must have shape (..., {rig.n_dof}), got {q0.shape}")
    try:
        wide = np.broadcast_shapes(q0.shape[:-1], lw.shape[: lw.ndim - len(lshape)])
    except ValueError as exc:
        raise JumpLabError(
            f"angular_momentum {lw.shape} does not broadcast with angles {q0.shape}"
        ) from exc
    q0 = np.broadcast_to(q0, wide + (rig.n_dof,))
    batch, q, rp, rr, qd, vr, wr = _prepare(rig, q0, root_position, root_rotation,
                                            angle_rates, root_velocity, None, None)
    c, dc, rot, om, _, _ = _flat_kinematics(rig, q, rp, rr, qd, vr, wr)
    _, _, _, b = _momenta(rig, c, dc, rot, om)
    a = _locked(rig, c, rot)
    n = q.shape[0]
    lf = np.broadcast_to(lw, batch + lshape).reshape((n,) + lshape)
    if rig.dim == 2:
        scale = np.maximum(np.abs(a).max(initial=0.0), 1e-300)
        if np.any(a <= 1e-12 * scale) or not np.any(a > 0):
            raise JumpLabError(
                f"the locked inertia about the CoM is {float(a.min()):.3g} kg m^2 (limit > 0): "
                "a single point mass cannot be turned by its root"
            )
        return ((lf - b) / a).reshape(batch)
    eig = np.linalg.eigvalsh(a)
    if np.any(eig[:, 0] <= 1e-12 * np.maximum(eig[:, -1], 1e-300)):
        raise JumpLabError(
            f"the locked inertia about the CoM is singular (smallest eigenvalue "
            f"{float(eig[:, 0].min()):.3g} kg m^2, limit > 0): point masses on one line"
        )
    return np.linalg.solve(a, (lf - b)[..., None])[..., 0].reshape(batch + (3,))


# ---------------------------------------------------------------------- motions


def _derivative(values: np.ndarray, dt: float) -> np.ndarray:
    return np.gradient(values, dt, axis=0, edge_order=2)


def motion_velocities(motion: Any) -> MotionVelocities:
    """Velocities of a :class:`~jumplab.motion.Motion` by central differences of its frames.

    Angles and root position: ``np.gradient`` (central inside, second-order one-sided at the
    ends). 2D root rotation: the same on the unwrapped angle. 3D root: the world angular
    velocity from neighbouring frames' relative rotations, ``log(R_{i+1} R_{i-1}ᵀ) / (2 dt)``
    (one-sided ``(4 log(R_1 R_0ᵀ) − log(R_2 R_0ᵀ)) / (2 dt)`` at the ends).

    Parameters
    ----------
    motion : Motion
        At least 3 frames.

    Returns
    -------
    MotionVelocities
        ``angle_rates (n, n_dof)``, ``root_velocity (n, dim)``, ``root_angular_velocity``
        ``(n,)`` (2D) or ``(n, 3)``.
    """
    n = _frames(motion)
    dt = 1.0 / motion.fps
    qd = _derivative(np.asarray(motion.angles, dtype=float), dt)
    vr = _derivative(np.asarray(motion.root_position, dtype=float), dt)
    rr = np.asarray(motion.root_rotation, dtype=float)
    if motion.rig.dim == 2:
        wr = _derivative(np.unwrap(rr), dt)
    else:
        rm = rotvec_to_matrix(rr)
        rel = np.einsum("nij,nkj->nik", rm[2:], rm[:-2])     # R_{i+1} R_{i-1}ᵀ
        wr = np.empty((n, 3))
        wr[1:-1] = _rotation_log(rel) / (2 * dt)
        ends = np.stack([
            np.einsum("ij,kj->ik", rm[1], rm[0]), np.einsum("ij,kj->ik", rm[2], rm[0]),
            np.einsum("ij,kj->ik", rm[-2], rm[-1]), np.einsum("ij,kj->ik", rm[-3], rm[-1]),
        ])
        lg = _rotation_log(ends)
        wr[0] = (4 * lg[0] - lg[1]) / (2 * dt)
        wr[-1] = -(4 * lg[2] - lg[3]) / (2 * dt)
    return MotionVelocities(qd, vr, wr)


def _frames(motion: Any) -> int:
    from ..motion import Motion

    if not isinstance(motion, Motion):
        raise JumpLabError(f"expected a jumplab.motion.Motion, got {type(motion).__name__}")
    n = motion.n_frames
    if n < 3:
        raise JumpLabError(
            f"a motion needs at least 3 frames for central differences, got {n}"
        )
    return n


def motion_momentum(motion: Any) -> Momentum:
    """Momenta of every frame of a :class:`~jumplab.motion.Motion`, with velocities from
    :func:`motion_velocities` (exact given those rates: the momenta are linear in them).

    Returns
    -------
    Momentum
        ``com``, ``com_velocity``, ``linear`` ``(n, dim)``; ``angular`` ``(n,)`` in 2D,
        ``(n, 3)`` in 3D.

    >>> import jumplab as jl
    >>> from jumplab.motion import Motion
    >>> from jumplab.stages import Stage
    >>> rig = jl.humanoid_2d()
    >>> t = np.arange(5) / 60
    >>> q, rp, _ = rig.rest_pose()
    >>> mo = Motion.from_angles(rig, t, [Stage.IN_AIR] * 5, np.tile(q, (5, 1)),
    ...                         np.tile(rp, (5, 1)), 1.5 * t)      # spinning at 1.5 rad/s
    >>> bool(np.allclose(motion_momentum(mo).angular, 1.5 * locked_inertia(rig)))
    True
    """
    vel = motion_velocities(motion)
    rig = motion.rig
    # the Motion's arrays are validated (shapes, finite): go straight to the flat kernels
    c, dc, rot, om, _, _ = _flat_kinematics(
        rig, np.asarray(motion.angles, dtype=float),
        np.asarray(motion.root_position, dtype=float),
        np.asarray(motion.root_rotation, dtype=float), vel.angle_rates, vel.root_velocity,
        vel.root_angular_velocity)
    return Momentum(*_momenta(rig, c, dc, rot, om))


def motion_midpoint_momentum(motion: Any, stride: int = 1) -> Momentum:
    """Momenta halfway between neighbouring frames, ``t_{i+½} = (t_i + t_{i+1}) / 2``.

    The pose at ``i+½`` is the mean of the two frames' (angles, root position; the 2D root
    angle unwrapped; the 3D root rotation ``exp(½ log(R_{i+1} R_iᵀ)) R_i``) and the velocities
    are their differences over ``dt`` (3D root: ``log(R_{i+1} R_iᵀ) / dt``). Differencing
    these, ``(L_{i+½} − L_{i−½}) / dt``, gives dL/dt at frame ``i`` from frames ``i−1, i, i+1``
    only, the same frames as the CoM's second difference ``(c_{i+1} − 2 c_i + c_{i−1}) / dt²``:
    the stencils of the ground force and of its moment agree, also across an impact.

    Parameters
    ----------
    motion : Motion
        At least 3 frames.
    stride : int
        Pair frames ``i`` and ``i + stride`` instead (>= 1, default 1): the momenta at
        ``(t_i + t_{i+stride}) / 2`` with velocities over ``stride · dt``, ``n − stride``
        rows (:func:`jumplab.check_physics` compares stride 2 with stride 1 to estimate the
        differences' truncation error).

    Returns
    -------
    Momentum
        ``com``, ``com_velocity``, ``linear`` ``(n − stride, dim)``; ``angular``
        ``(n − stride,)`` in 2D, ``(n − stride, 3)`` in 3D.

    >>> import jumplab as jl
    >>> from jumplab.motion import Motion
    >>> from jumplab.stages import Stage
    >>> rig = jl.humanoid_3d()
    >>> t = np.arange(4) / 60
    >>> q, rp, _ = rig.rest_pose()
    >>> w = np.array([0.0, 2.0, 0.0])
    >>> mo = Motion.from_angles(rig, t, [Stage.IN_AIR] * 4, np.tile(q, (4, 1)),
    ...                         np.tile(rp, (4, 1)), np.outer(t, w))    # turning about y
    >>> m = motion_midpoint_momentum(mo)
    >>> m.angular.shape, bool(np.allclose(m.angular[:, 1], 2.0 * locked_inertia(rig)[1, 1]))
    ((3, 3), True)
    """
    _frames(motion)
    if isinstance(stride, bool) or not isinstance(stride, (int, np.integer)) or stride < 1 \
            or stride >= motion.n_frames:
        raise JumpLabError(f"stride must be an integer from 1 to {motion.n_frames - 1} (the "
                           f"motion's frames less one), got {stride!r}")
    rig = motion.rig
    k = int(stride)
    dt = k / motion.fps
    q = np.asarray(motion.angles, dtype=float)
    rp = np.asarray(motion.root_position, dtype=float)
    rr = np.asarray(motion.root_rotation, dtype=float)
    qm, qd = 0.5 * (q[k:] + q[:-k]), (q[k:] - q[:-k]) / dt
    rpm, vr = 0.5 * (rp[k:] + rp[:-k]), (rp[k:] - rp[:-k]) / dt
    if rig.dim == 2:
        a = np.unwrap(rr)
        rrm, wr = 0.5 * (a[k:] + a[:-k]), (a[k:] - a[:-k]) / dt
    else:
        rm = rotvec_to_matrix(rr)
        step = _rotation_log(np.einsum("nij,nkj->nik", rm[k:], rm[:-k]))   # world frame
        wr = step / dt
        rrm = np.einsum("nij,njk->nik", rotvec_to_matrix(0.5 * step), rm[:-k])
    c, dc, rot, om, _, _ = _flat_kinematics(rig, qm, rpm, rrm, qd, vr, wr)
    return Momentum(*_momenta(rig, c, dc, rot, om))
